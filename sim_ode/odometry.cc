#include "sim_ode/odometry.h"

#include <cmath>
#include <numbers>

namespace pmesh::sim {

Odometry::Odometry(double effective_track_mm, double x_mm, double y_mm, double theta_rad)
    : track_mm_(effective_track_mm) {
  reset(x_mm, y_mm, theta_rad);
}

void Odometry::integrate(double left_mm_s, double right_mm_s, double dt) {
  advance((left_mm_s + right_mm_s) / 2, (right_mm_s - left_mm_s) / track_mm_, dt);
}

void Odometry::integrate_with_gyro(double left_mm_s, double right_mm_s, double gyro_rad_s,
                                   double dt) {
  advance((left_mm_s + right_mm_s) / 2, gyro_rad_s, dt);
}

void Odometry::advance(double v, double w, double dt) {
  // Midpoint heading: exact for constant v and w over the step to second order.
  const double mid = theta_ + w * dt / 2;
  x_ += v * dt * std::cos(mid);
  y_ += v * dt * std::sin(mid);
  theta_ = std::remainder(theta_ + w * dt, 2 * std::numbers::pi);
  distance_ += std::abs(v) * dt;
}

void Odometry::follow(double x_mm, double y_mm, double theta_rad) {
  distance_ += std::hypot(x_mm - x_, y_mm - y_);
  reset(x_mm, y_mm, theta_rad);
}

void Odometry::reset(double x_mm, double y_mm, double theta_rad) {
  x_ = x_mm;
  y_ = y_mm;
  theta_ = std::remainder(theta_rad, 2 * std::numbers::pi);
}

}  // namespace pmesh::sim
