#include "idl/runtime/clock.h"

#include <time.h>

namespace pmesh {

int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

double age_seconds(int64_t stamp_ns) {
  return (now_ns() - stamp_ns) * 1e-9;
}

}  // namespace pmesh
