#include "sim_ode/sonar_ring.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "services/arcos/p3at.h"

namespace pmesh::sim {

std::array<SonarPose, kSonarCount> p3at_sonar_poses() {
  static_assert(kSonarCount == arcos::p3at::kSonarCount);
  constexpr double kDeg = std::numbers::pi / 180.0;
  std::array<SonarPose, kSonarCount> poses;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const arcos::p3at::SonarMount m = arcos::p3at::sonar_mount(i);
    poses[i] = {m.x_mm / 1000.0, m.y_mm / 1000.0, m.heading_deg * kDeg};
  }
  return poses;
}

SonarRing::SonarRing(SonarConfig config)
    : config_(config), poses_(p3at_sonar_poses()), rng_(config.seed) {
  config_.rays_per_cone = std::max(1, config_.rays_per_cone);
}

double SonarRing::measure(World& world, const Pose2D& robot, int index) const {
  const SonarPose& p = poses_[index];
  const double c = std::cos(robot.theta), s = std::sin(robot.theta);
  const double origin[3] = {robot.x + c * p.x - s * p.y, robot.y + s * p.x + c * p.y,
                            config_.height_m};
  const double half = config_.beam_width_deg * std::numbers::pi / 180.0 / 2;
  const int n = config_.rays_per_cone;
  double best = config_.max_range_m;
  for (int k = 0; k < n; ++k) {
    const double offset = n == 1 ? 0.0 : -half + 2 * half * k / (n - 1);
    const double a = robot.theta + p.heading + offset;
    const double dir[3] = {std::cos(a), std::sin(a), 0};
    if (auto hit = world.cast_ray(origin, dir, config_.max_range_m)) best = std::min(best, *hit);
  }
  return best;
}

void SonarRing::update(World& world, const Pose2D& robot, double sim_time_s) {
  if (!enabled_) {
    next_fire_s_ = sim_time_s;  // resume in step with the clock, not with a burst of catch-up fires
    return;
  }
  while (next_fire_s_ <= sim_time_s) {
    for (const int index : {next_, next_ + kSonarsPerRing}) {
      double range = measure(world, robot, index);
      if (range < config_.max_range_m && config_.noise_stddev_m > 0)
        range += config_.noise_stddev_m * noise_(rng_);
      // Closer than the minimum the transducer still rings from its own ping and reports about
      // the minimum; a noisy reading is kept within the sensor's span.
      range = std::clamp(range, config_.min_range_m, config_.max_range_m);
      SonarReading reading{index, range, next_fire_s_};
      pending_.push_back(reading);
      latest_[index] = reading;
    }
    // Nobody taking (no client): keep the newest ring's worth, not an ever-growing list.
    while (pending_.size() > 2 * kSonarCount)
      pending_.erase(pending_.begin());
    next_ = (next_ + 1) % kSonarsPerRing;
    next_fire_s_ += config_.fire_interval_s;
  }
}

std::vector<SonarReading> SonarRing::take_readings() {
  std::vector<SonarReading> out;
  out.swap(pending_);
  return out;
}

}  // namespace pmesh::sim
