// RobotFrame: points between the robot's frame at a pose (x forward, y left, from the centre of
// rotation) and the odometry frame the pose is given in, with the pose's cosine and sine taken
// once for a scan's worth of points. No DDS.
#pragma once

#include <cmath>
#include <optional>

#include "services/fuzzy_controller/goal_tracker.h"

namespace pmesh::fuzzy {

struct FramePoint {
  double x_m = 0, y_m = 0;
};

class RobotFrame {
 public:
  explicit RobotFrame(const OdometrySnapshot& pose)
      : x_m_(pose.x_m),
        y_m_(pose.y_m),
        c_(std::cos(pose.theta_rad)),
        s_(std::sin(pose.theta_rad)) {}

  // A point seen from the robot, placed in the odometry frame.
  FramePoint to_odometry(double x_m, double y_m) const {
    return {x_m_ + c_ * x_m - s_ * y_m, y_m_ + s_ * x_m + c_ * y_m};
  }
  // A point of the odometry frame, as the robot sees it.
  FramePoint to_robot(double x_m, double y_m) const {
    const double dx = x_m - x_m_, dy = y_m - y_m_;
    return {c_ * dx + s_ * dy, -s_ * dx + c_ * dy};
  }

 private:
  double x_m_, y_m_, c_, s_;
};

// The robot's speed along its heading at `to`, from the pose `from` before it; nullopt unless `to`
// is the newer.
inline std::optional<double> forward_speed_mps(const OdometrySnapshot& from,
                                               const OdometrySnapshot& to) {
  if (to.stamp_ns <= from.stamp_ns) return std::nullopt;
  const double dt = static_cast<double>(to.stamp_ns - from.stamp_ns) * 1e-9;
  return (std::cos(to.theta_rad) * (to.x_m - from.x_m) +
          std::sin(to.theta_rad) * (to.y_m - from.y_m)) /
         dt;
}

}  // namespace pmesh::fuzzy
