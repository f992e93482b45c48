#include "services/fuzzy_controller/scan_watchdog.h"

#include <algorithm>
#include <cmath>

namespace pmesh::fuzzy {
namespace {

int64_t to_ns(double s) {
  return static_cast<int64_t>(std::llround(s * 1e9));
}

}  // namespace

void ScanWatchdog::start(int64_t now_ns) {
  last_scan_ns_ = now_ns;
  reported_ = false;
}

void ScanWatchdog::on_scan(int64_t now_ns) {
  last_scan_ns_ = now_ns;
  reported_ = false;
}

std::optional<StaleScan> ScanWatchdog::check(int64_t now_ns) {
  // "Longer than" the timeout, and the repeat counted from the previous stop.
  if (now_ns - last_scan_ns_ <= to_ns(config_.scan_timeout_s)) return std::nullopt;
  if (reported_ && now_ns - last_stop_ns_ < to_ns(config_.repeat_s)) return std::nullopt;
  StaleScan s;
  s.silent_s = static_cast<double>(now_ns - last_scan_ns_) * 1e-9;
  s.first = !reported_;
  reported_ = true;
  last_stop_ns_ = now_ns;
  return s;
}

int64_t ScanWatchdog::deadline_ns() const {
  const int64_t stale_at = last_scan_ns_ + to_ns(config_.scan_timeout_s) + 1;
  if (!reported_) return stale_at;
  return std::max(stale_at, last_stop_ns_ + to_ns(config_.repeat_s));
}

}  // namespace pmesh::fuzzy
