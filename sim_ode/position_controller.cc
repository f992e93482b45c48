#include "sim_ode/position_controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pmesh::sim {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
double wrap(double rad) {
  return std::remainder(rad, 2 * std::numbers::pi);
}
}  // namespace

void PositionController::head(double heading_deg) {
  heading_goal_ = wrap(heading_deg * kRadPerDeg);
}

void PositionController::turn_by(double deg, const OdometryPose& now) {
  heading_goal_ = wrap(now.theta_rad + deg * kRadPerDeg);
}

void PositionController::move(double mm, const OdometryPose& now) {
  move_ = Move{now, mm};
}

double PositionController::move_remaining_mm(const OdometryPose& now) const {
  if (!move_) return 0;
  const double c = std::cos(move_->start.theta_rad), s = std::sin(move_->start.theta_rad);
  // Progress along the direction the robot faced when the MOVE came: a heading change on the way
  // (a HEAD during the MOVE) does not make it drive further.
  const double gone = (now.x_mm - move_->start.x_mm) * c + (now.y_mm - move_->start.y_mm) * s;
  return move_->distance_mm - gone;
}

double PositionController::profile(double error, double vmax, double decel, double gain,
                                   double band) const {
  const double e = std::abs(error);
  if (e <= band) return 0;
  const double braking = std::sqrt(2 * tuning_.decel_margin * decel * e);
  return std::copysign(std::min({vmax, braking, gain * e}), error);
}

PositionSetPoints PositionController::update(const OdometryPose& now, const MotionLimits& limits) {
  PositionSetPoints out;
  if (heading_goal_) {
    const double error_deg = wrap(*heading_goal_ - now.theta_rad) / kRadPerDeg;
    out.rot_deg_s = profile(error_deg, limits.rot_vel_max, limits.rot_decel, tuning_.rot_gain,
                            tuning_.heading_band_deg);
  }
  if (move_) {
    const double remaining = move_remaining_mm(now);
    // Past the goal (pushed, or lagging) counts as arrived: never drive back and forth.
    const bool arrived = std::abs(remaining) <= tuning_.distance_band_mm ||
                         (remaining > 0) != (move_->distance_mm > 0);
    if (arrived || move_->distance_mm == 0) {
      out.vel_mm_s = 0;
      move_.reset();
    } else {
      out.vel_mm_s = profile(remaining, limits.trans_vel_max, limits.trans_decel,
                             tuning_.trans_gain, tuning_.distance_band_mm);
    }
  }
  return out;
}

}  // namespace pmesh::sim
