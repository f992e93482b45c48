// ScanWatchdog: the controller's stale-sonar rule. When no SonarScan arrived for scan_timeout_s
// (counting from start() until the first one), the robot must be stopped, and the stop is said
// again every repeat_s while the silence lasts, so that a bridge or dashboard that joins late
// sees it. Plain clock values (ns), no DDS: the adapter calls it when its loop wakes at
// deadline_ns() and ControllerCore notes every scan.
#pragma once

#include <cstdint>
#include <optional>

namespace pmesh::fuzzy {

struct ScanWatchdogConfig {
  double scan_timeout_s = 0.5;  // no SonarScan for longer than this: stop
  double repeat_s = 0.1;        // the stop is repeated this often (the nominal control rate)
};

struct StaleScan {
  double silent_s = 0;  // since the last scan (or start)
  bool first = false;   // the first stop of this silence (the adapter logs it once)
};

class ScanWatchdog {
 public:
  explicit ScanWatchdog(ScanWatchdogConfig config = {}) : config_(config) {}

  // The silence starts now (before the first scan nothing is known).
  void start(int64_t now_ns);
  // A scan arrived: the silence, if any, is over.
  void on_scan(int64_t now_ns);
  // Called while no scan arrives: a stop is due when the last scan is older than scan_timeout_s
  // and the previous stop is at least repeat_s old.
  std::optional<StaleScan> check(int64_t now_ns);
  // The earliest time check() can say something new.
  int64_t deadline_ns() const;

  const ScanWatchdogConfig& config() const { return config_; }

 private:
  ScanWatchdogConfig config_;
  int64_t last_scan_ns_ = 0;
  int64_t last_stop_ns_ = 0;
  bool reported_ = false;  // a stop was issued since the last scan
};

}  // namespace pmesh::fuzzy
