// GoalTracker: the goal-seeking mode's view of the goal. It keeps the latest odometry pose (the
// robot's own, from RobotState, in the odometry frame: the start pose is the origin facing +x)
// and says where the goal lies from it: the bearing (radians from the heading, left positive,
// the goal-seeking rule base's fourth input), the distance, and whether the robot is within the
// reach radius (the run's end: the robot stops there). No DDS; the adapter feeds it.
#pragma once

#include <cstdint>
#include <optional>

namespace pmesh::fuzzy {

struct OdometrySnapshot {
  int64_t stamp_ns = 0;
  double x_m = 0, y_m = 0, theta_rad = 0;
};

struct GoalConfig {
  double x_m = 0, y_m = 0;      // in the odometry frame
  double reach_m = 0.3;         // within this distance the goal is reached
  double max_pose_age_s = 1.0;  // an older pose is stale: the robot stops
};

struct GoalView {
  double bearing_rad = 0;  // [-pi, pi], counter-clockwise positive
  double distance_m = 0;
  bool reached = false;
};

class GoalTracker {
 public:
  explicit GoalTracker(GoalConfig config) : config_(config) {}

  void on_odometry(const OdometrySnapshot& pose) { pose_ = pose; }
  // nullopt while no pose came, or the latest is older than max_pose_age_s at now_ns.
  std::optional<GoalView> view(int64_t now_ns) const;
  // Once reached, the goal stays reached (the run is over even if the robot drifts out).
  bool reached() const { return reached_; }
  void mark_reached() { reached_ = true; }
  const GoalConfig& config() const { return config_; }
  const std::optional<OdometrySnapshot>& pose() const { return pose_; }

 private:
  GoalConfig config_;
  std::optional<OdometrySnapshot> pose_;
  bool reached_ = false;
};

}  // namespace pmesh::fuzzy
