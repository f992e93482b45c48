#include "services/sip_bridge/odometry.h"

#include <cmath>
#include <numbers>

namespace pmesh::sip_bridge {
namespace {

constexpr int32_t kModulus = 1 << 15;
constexpr int32_t kHalf = 1 << 14;

int32_t signed15(uint16_t raw) {
  const int32_t v = raw & (kModulus - 1);
  return v >= kHalf ? v - kModulus : v;
}

}  // namespace

int32_t wrapped_delta15(uint16_t a, uint16_t b) {
  int32_t d =
      (static_cast<int32_t>(b & (kModulus - 1)) - static_cast<int32_t>(a & (kModulus - 1))) %
      kModulus;
  if (d >= kHalf) d -= kModulus;
  if (d < -kHalf) d += kModulus;
  return d;
}

double normalize_angle(double rad) {
  double a = std::remainder(rad, 2 * std::numbers::pi);  // [-pi, pi]
  if (a <= -std::numbers::pi) a += 2 * std::numbers::pi;
  return a;
}

Pose2 Odometry::update(uint16_t raw_x, uint16_t raw_y, int16_t raw_heading) {
  if (!last_) {
    x_ticks_ = signed15(raw_x);
    y_ticks_ = signed15(raw_y);
  } else {
    x_ticks_ += wrapped_delta15(last_->x, raw_x);
    y_ticks_ += wrapped_delta15(last_->y, raw_y);
  }
  last_ = Raw{raw_x, raw_y};
  pose_.x_m = static_cast<double>(x_ticks_) * params_.dist_conv_factor / 1000.0;
  pose_.y_m = static_cast<double>(y_ticks_) * params_.dist_conv_factor / 1000.0;
  pose_.theta_rad = normalize_angle(raw_heading * params_.angle_conv_factor);
  return pose_;
}

}  // namespace pmesh::sip_bridge
