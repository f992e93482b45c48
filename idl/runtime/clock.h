// The mesh's notion of time: source timestamps are nanoseconds since the Unix epoch
// (CLOCK_REALTIME), as DDS stamps samples, so that hosts with synchronised clocks agree.
#pragma once

#include <chrono>
#include <cstdint>

namespace pmesh {

// Now, in nanoseconds since the Unix epoch.
int64_t now_ns();

// Seconds from `stamp_ns` to now (negative when the stamp is in the future).
double age_seconds(int64_t stamp_ns);

inline constexpr int64_t to_ns(std::chrono::nanoseconds d) {
  return d.count();
}
inline constexpr double to_seconds(std::chrono::nanoseconds d) {
  return d.count() * 1e-9;
}
inline constexpr std::chrono::nanoseconds from_seconds(double s) {
  return std::chrono::nanoseconds(static_cast<int64_t>(s * 1e9));
}

}  // namespace pmesh
