#include "sim_ode/rate_gyro.h"

#include <cmath>
#include <numbers>

namespace pmesh::sim {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180;
}

RateGyro::RateGyro(RateGyroConfig config) : config_(config), random_(config.seed) {}

double RateGyro::measure(double true_rate_rad_s, double dt) {
  // White rate noise of density N (rad/s/sqrt(Hz)) averaged over dt has a deviation N/sqrt(dt);
  // integrated over dt it adds N*sqrt(dt) to the heading, so the walk after t is N*sqrt(t).
  const double noise = dt > 0 ? config_.noise_deg_per_sqrt_s * kRadPerDeg / std::sqrt(dt) : 0.0;
  return true_rate_rad_s * (1 + config_.scale_error) + config_.bias_deg_s * kRadPerDeg +
         noise * unit_(random_);
}

}  // namespace pmesh::sim
