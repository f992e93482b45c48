#include "sim_ode/velocity_controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pmesh::sim {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Moves `current` toward `target`: speeding up (away from zero) at `accel`, slowing down at
// `decel`.
double ramp(double current, double target, double accel, double decel, double dt) {
  const double diff = target - current;
  if (diff == 0) return current;
  const bool speeding_up = (current >= 0 && diff > 0) || (current <= 0 && diff < 0);
  const double step = (speeding_up ? accel : decel) * dt;
  if (std::abs(diff) <= step) return target;
  return current + std::copysign(step, diff);
}
}  // namespace

VelocityController::VelocityController(double effective_track_mm, MotionLimits limits)
    : track_mm_(effective_track_mm), limits_(limits) {}

void VelocityController::set_velocity(double mm_s) {
  vel_set_ = std::clamp(mm_s, -limits_.trans_vel_max, limits_.trans_vel_max);
}

void VelocityController::set_rotational_velocity(double deg_s) {
  rot_set_ = std::clamp(deg_s, -limits_.rot_vel_max, limits_.rot_vel_max);
}

void VelocityController::set_wheel_velocities(double left_mm_s, double right_mm_s) {
  set_velocity((left_mm_s + right_mm_s) / 2);
  rot_set_ = (right_mm_s - left_mm_s) / track_mm_ / kRadPerDeg;  // VEL2 is not capped by RotVelMax
  rot_set_ = std::clamp(rot_set_, -limits_.rot_vel_top, limits_.rot_vel_top);
}

void VelocityController::set_translational_accel(double mm_s2) {
  if (mm_s2 > 0) limits_.trans_accel = mm_s2;
  if (mm_s2 < 0) limits_.trans_decel = -mm_s2;
}

void VelocityController::set_max_velocity(double mm_s) {
  limits_.trans_vel_max = std::clamp(std::abs(mm_s), 0.0, limits_.trans_vel_top);
  vel_set_ = std::clamp(vel_set_, -limits_.trans_vel_max, limits_.trans_vel_max);
}

void VelocityController::set_max_rotational_velocity(double deg_s) {
  limits_.rot_vel_max = std::clamp(std::abs(deg_s), 0.0, limits_.rot_vel_top);
  rot_set_ = std::clamp(rot_set_, -limits_.rot_vel_max, limits_.rot_vel_max);
}

void VelocityController::set_rotational_accel(double deg_s2) {
  // As SETA: ARIA sends the acceleration positive and the deceleration negative.
  if (deg_s2 > 0) limits_.rot_accel = deg_s2;
  if (deg_s2 < 0) limits_.rot_decel = -deg_s2;
}

void VelocityController::stop() {
  vel_set_ = 0;
  rot_set_ = 0;
}

void VelocityController::halt() {
  stop();
  vel_ = 0;
  rot_ = 0;
}

WheelTargets VelocityController::tick(double dt) {
  vel_ = ramp(vel_, vel_set_, limits_.trans_accel, limits_.trans_decel, dt);
  rot_ = ramp(rot_, rot_set_, limits_.rot_accel, limits_.rot_decel, dt);
  const double half_diff = rot_ * kRadPerDeg * track_mm_ / 2;
  return {vel_ - half_diff, vel_ + half_diff};
}

}  // namespace pmesh::sim
