#include "sim_ode/truth_monitor.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pmesh::sim {

TruthMonitor::TruthMonitor(const WorldSpec& spec, TruthConfig config) : config_(config) {
  for (const BoxSpec& b : spec.boxes) {
    rects_.push_back({b.x, b.y, b.size_x / 2, b.size_y / 2, b.yaw});
    rect_names_.push_back(b.name);
  }
  for (const CylinderSpec& c : spec.cylinders) {
    circles_.push_back({c.x, c.y, c.radius});
    circle_names_.push_back(c.name);
  }
}

void TruthMonitor::on_contacts(double sim_time_s, const std::vector<BodyContact>& contacts,
                               const std::vector<std::string>& obstacle_names) {
  if (last_touch_.size() < obstacle_names.size()) last_touch_.resize(obstacle_names.size(), -1.0);
  current_.clear();
  for (const BodyContact& c : contacts) {
    if (c.obstacle < 0 || c.obstacle >= static_cast<int>(obstacle_names.size())) continue;
    current_.push_back({c.x, c.y, obstacle_names[c.obstacle]});
    double& last = last_touch_[c.obstacle];
    if (last < 0 || sim_time_s - last > config_.episode_debounce_s) {
      collisions_.push_back({sim_time_s, c.x, c.y, obstacle_names[c.obstacle]});
    }
    last = sim_time_s;
  }
}

double TruthMonitor::clearance_at(const Pose2D& pose, std::string* nearest) const {
  const OrientedRect body{pose.x, pose.y, config_.footprint_length / 2, config_.footprint_width / 2,
                          pose.theta};
  double best = std::numeric_limits<double>::infinity();
  const std::string* name = nullptr;
  for (size_t i = 0; i < rects_.size(); ++i) {
    const double d = distance(body, rects_[i]);
    if (d < best) {
      best = d;
      name = &rect_names_[i];
    }
  }
  for (size_t i = 0; i < circles_.size(); ++i) {
    const double d = distance(body, circles_[i]);
    if (d < best) {
      best = d;
      name = &circle_names_[i];
    }
  }
  if (nearest) *nearest = name ? *name : std::string();
  return std::min(best, kNoObstacleClearance);
}

void TruthMonitor::on_pose(const Pose2D& pose) {
  if (have_pose_) distance_ += std::hypot(pose.x - last_pose_.x, pose.y - last_pose_.y);
  have_pose_ = true;
  last_pose_ = pose;
  clearance_ = clearance_at(pose, &nearest_);
  min_clearance_ = std::min(min_clearance_, clearance_);
}

}  // namespace pmesh::sim
