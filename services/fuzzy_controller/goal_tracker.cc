#include "services/fuzzy_controller/goal_tracker.h"

#include <cmath>

namespace pmesh::fuzzy {

std::optional<GoalView> GoalTracker::view(int64_t now_ns) const {
  if (!pose_) return std::nullopt;
  const double age_s = static_cast<double>(now_ns - pose_->stamp_ns) * 1e-9;
  if (!(age_s <= config_.max_pose_age_s)) return std::nullopt;
  const double dx = config_.x_m - pose_->x_m, dy = config_.y_m - pose_->y_m;
  GoalView v;
  v.distance_m = std::hypot(dx, dy);
  v.bearing_rad = std::remainder(std::atan2(dy, dx) - pose_->theta_rad, 2 * M_PI);
  v.reached = reached_ || v.distance_m <= config_.reach_m;
  return v;
}

}  // namespace pmesh::fuzzy
