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
  first_mover_ = spec.boxes.size() + spec.cylinders.size();
  movers_ = spec.movers;
  for (const MoverSpec& m : movers_) {
    const MoverState s = MoverPath(m).at(0);
    mover_states_.push_back(s);
  }
}

void TruthMonitor::set_mover_states(const std::vector<MoverState>& states) {
  if (states.size() == mover_states_.size()) mover_states_ = states;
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
      const bool moving = static_cast<size_t>(c.obstacle) >= first_mover_;
      collisions_.push_back({sim_time_s, c.x, c.y, obstacle_names[c.obstacle], moving});
      if (moving) ++moving_collisions_;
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
  for (size_t i = 0; i < movers_.size(); ++i) {
    const MoverSpec& m = movers_[i];
    const MoverState& at = mover_states_[i];
    const double d =
        m.radius > 0 ? distance(body, Circle{at.x, at.y, m.radius})
                     : distance(body, OrientedRect{at.x, at.y, m.size_x / 2, m.size_y / 2, m.yaw});
    if (d < best) {
      best = d;
      name = &m.name;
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
