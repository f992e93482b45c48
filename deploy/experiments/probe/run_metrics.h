// RunMetrics: the figures of one experiment run, from the samples of the mesh's own topics: the
// simulator's ground truth (collisions, clearance, distance, speed), the controller's trace (time
// in each mode), the bridge's state (time with the robot stopped for want of fresh commands) and,
// per measured link, a LinkStats. Plain C++, no DDS.
//
// The measuring window opens when the robot first moves (the mesh is connected and driving) or,
// at the latest, `warmup_s` simulated seconds into the simulation, and closes `duration_s`
// simulated seconds later; only what happens inside it counts.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "deploy/experiments/probe/link_stats.h"

namespace pmesh::probe {

struct TruthSample {
  double sim_time_s = 0;
  double x_m = 0;
  double y_m = 0;
  double v_mps = 0;
  double clearance_m = 0;
  double distance_travelled_m = 0;
  uint32_t collision_count = 0;  // cumulative since the simulation started
  int64_t received_ns = 0;
};

enum class ControlMode { kNormal, kDegraded, kStopped, kEmergency };

struct TraceSample {
  ControlMode mode = ControlMode::kNormal;
  int64_t received_ns = 0;
};

struct BridgeSample {
  bool command_timeout = false;  // the bridge stopped the robot: no fresh command in time
  int64_t received_ns = 0;
};

struct RunConfig {
  double duration_s = 60;  // simulated seconds measured
  double warmup_s = 10;    // the window opens by then even if the robot never moved
  double moving_m = 0.01;  // distance travelled that counts as "the robot moves"
};

struct RunSummary {
  bool window_open = false;
  bool complete = false;          // the window ran its full duration
  double window_start_sim_s = 0;  // simulated time the window opened
  double measured_sim_s = 0;      // simulated seconds inside the window so far
  double measured_wall_s = 0;
  // robot (SimTruth)
  uint32_t collisions = 0;
  double min_clearance_m = 0;
  double distance_m = 0;
  double mean_speed_mps = 0;
  uint64_t truth_samples = 0;
  // controller (ControllerTrace) and bridge (RobotState): simulated seconds, each the share of
  // the window's wall time spent so, times its simulated length
  double time_normal_s = 0;
  double time_degraded_s = 0;         // stereo unavailable: the front from the sonar
  double time_stopped_s = 0;          // inputs stale: the controller holds the wheels at zero
  double time_emergency_s = 0;        // something inside the emergency-stop distance
  double time_command_timeout_s = 0;  // the bridge stopped the robot: no fresh WheelCommand
  uint64_t traces = 0;
  std::map<std::string, LinkSummary> links;
};

class RunMetrics {
 public:
  explicit RunMetrics(RunConfig config) : config_(config) {}

  void on_truth(const TruthSample& s);
  void on_trace(const TraceSample& s);
  void on_bridge(const BridgeSample& s);
  void on_link(const std::string& topic, const LinkSample& s);
  void on_deadline_count(const std::string& topic, uint64_t cumulative);
  // A topic reported even when nothing of it arrives.
  void expect_link(const std::string& topic) { links_[topic]; }

  bool window_open() const { return open_; }
  bool complete() const { return complete_; }
  RunSummary summary() const;

 private:
  // Time spent in a state, integrated over the wall clock between consecutive samples.
  struct Dwell {
    int64_t last_ns = 0;
    bool timed = false;  // last_ns holds a time
    int state = -1;
    std::map<int, int64_t> ns;
    void at(int64_t now_ns, int new_state, bool counting);
  };
  bool in_window(int64_t received_ns) const;
  double share_s(const Dwell& d, int state) const;

  RunConfig config_;
  bool open_ = false;
  bool complete_ = false;
  double open_sim_s_ = 0;
  int64_t open_ns_ = 0;
  int64_t close_ns_ = 0;
  double last_sim_s_ = 0;
  int64_t last_truth_ns_ = 0;
  uint32_t collisions_at_open_ = 0;
  uint32_t collisions_ = 0;
  double distance_at_open_ = 0;
  double distance_ = 0;
  double min_clearance_ = 0;
  uint64_t truth_samples_ = 0;
  uint64_t traces_ = 0;
  Dwell modes_;
  Dwell timeout_;
  std::map<std::string, LinkStats> links_;
};

}  // namespace pmesh::probe
