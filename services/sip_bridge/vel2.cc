#include "services/sip_bridge/vel2.h"

#include <algorithm>
#include <cmath>

#include "services/arcos/command.h"

namespace pmesh::sip_bridge {
namespace {

struct WheelUnits {
  int8_t units;
  bool clamped;
};

WheelUnits to_units(double mps, const RobotParameters& params) {
  // The limit in whole units, so that a clamped speed never exceeds the robot's top speed.
  const double limit_units = std::min(
      127.0, std::floor(params.max_wheel_speed_mps * 1000.0 / params.vel2_divisor_mm_s + 1e-9));
  const double min_units = std::max(-128.0, -limit_units);
  const double units = std::round(mps * 1000.0 / params.vel2_divisor_mm_s);
  if (units > limit_units) return {static_cast<int8_t>(limit_units), true};
  if (units < min_units) return {static_cast<int8_t>(min_units), true};
  return {static_cast<int8_t>(units), false};
}

}  // namespace

int Vel2::argument() const {
  return arcos::vel2_argument(left_units, right_units);
}

Vel2 pack_vel2(double left_mps, double right_mps, const RobotParameters& params) {
  const WheelUnits l = to_units(left_mps, params);
  const WheelUnits r = to_units(right_mps, params);
  Vel2 v;
  v.left_units = l.units;
  v.right_units = r.units;
  v.clamped = l.clamped || r.clamped;
  v.left_mps = l.units * params.vel2_divisor_mm_s / 1000.0;
  v.right_mps = r.units * params.vel2_divisor_mm_s / 1000.0;
  return v;
}

}  // namespace pmesh::sip_bridge
