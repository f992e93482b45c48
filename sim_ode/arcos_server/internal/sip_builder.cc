#include "sim_ode/arcos_server/internal/sip_builder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace pmesh::sim::internal {

namespace {

// A finite value rounded and clamped into [lo, hi]; NaN becomes 0 so that a broken model never
// produces undefined conversions.
long clamp_round(double v, long lo, long hi) {
  if (!std::isfinite(v)) return v > 0 ? hi : (v < 0 ? lo : 0);
  return std::clamp(std::lround(std::clamp(v, -1e12, 1e12)), lo, hi);
}

// Position counts keep their low 15 bits: the wire field wraps like the real robot's.
uint16_t wrap15(double mm, double conv) {
  if (!std::isfinite(mm) || conv <= 0) return 0;
  const long long counts = std::llround(std::fmod(mm / conv, 32768.0 * 1024.0));
  return static_cast<uint16_t>(counts & 0x7FFF);
}

}  // namespace

arcos::StandardSip build_sip(const RobotTelemetry& t, const SipUnits& units) {
  arcos::StandardSip sip;
  sip.moving = t.moving;
  sip.x = wrap15(t.odom_x_mm, units.dist_conv_factor);
  sip.y = wrap15(t.odom_y_mm, units.dist_conv_factor);
  double turns = std::isfinite(t.odom_theta_rad) ? t.odom_theta_rad / (2 * std::numbers::pi) : 0;
  turns -= std::floor(turns);  // [0, 1)
  sip.heading = static_cast<int16_t>(clamp_round(turns * 4096.0, 0, 4096) % 4096);
  sip.left_vel = static_cast<int16_t>(clamp_round(t.left_mm_s, -32768, 32767));
  sip.right_vel = static_cast<int16_t>(clamp_round(t.right_mm_s, -32768, 32767));
  sip.battery = static_cast<uint8_t>(clamp_round(t.battery_v * 10.0, 0, 255));
  // Bump ring segment i is bit i + 1 of its byte (bit 0 is the stall): front in the high byte.
  sip.stall_bumpers =
      static_cast<uint16_t>((t.left_stalled ? 0x0001 : 0) | (t.right_stalled ? 0x0100 : 0) |
                            ((t.rear_bumpers & 0x7F) << 1) | ((t.front_bumpers & 0x7F) << 9));
  // The control heading is the heading goal being held, else the heading itself.
  sip.control = static_cast<uint16_t>(sip.heading);
  if (t.heading_goal_rad && std::isfinite(*t.heading_goal_rad)) {
    double goal = *t.heading_goal_rad / (2 * std::numbers::pi);
    goal -= std::floor(goal);
    sip.control = static_cast<uint16_t>(clamp_round(goal * 4096.0, 0, 4096) % 4096);
  }
  // Sonar status: bit 1 the front array, bit 2 the rear one, both fitted and fired together.
  sip.flags =
      static_cast<uint16_t>((t.motors_enabled ? 0x0001 : 0) | (t.sonar_enabled ? 0x0006 : 0));
  sip.compass = static_cast<uint8_t>(clamp_round(turns * 180.0, 0, 180) % 180);  // 2-degree units

  // The latest range of each sonar that fired; room for them all in one packet.
  std::array<long, 256> latest;
  latest.fill(-1);
  std::array<uint8_t, 256> order{};
  std::size_t n = 0;
  for (const auto& f : t.sonars_fired) {
    if (latest[f.index] < 0) order[n++] = f.index;
    latest[f.index] = clamp_round(f.range_mm, 0, 65535);
  }
  constexpr std::size_t kMaxReadings = (arcos::kMaxPayload - arcos::kSipMandatoryBytes - 12) / 3;
  for (std::size_t i = 0; i < n && i < kMaxReadings; ++i) {
    sip.sonars.push_back({order[i], static_cast<uint16_t>(latest[order[i]])});
  }

  // Optional fields up to rot_vel. ARIA reads battery_x10 as the real battery voltage when it is
  // present, so it must carry the voltage, not zero; charge state 0 is "not charging".
  sip.grip_state = 0;
  sip.anport = 0;
  sip.analog = 0;
  sip.digin = 0;
  sip.digout = 0;
  sip.battery_x10 = static_cast<uint16_t>(clamp_round(t.battery_v * 10.0, 0, 65535));
  sip.charge_state = 0;
  sip.rot_vel = static_cast<int16_t>(clamp_round(t.rot_vel_deg_s * 10.0, -32768, 32767));
  return sip;
}

}  // namespace pmesh::sim::internal
