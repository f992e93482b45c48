#include "sim_ode/arcos_server/internal/config_builder.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "services/arcos/p3at.h"

namespace pmesh::sim::internal {
namespace {

uint16_t u16(double v) {
  if (!std::isfinite(v)) return 0;
  return static_cast<uint16_t>(std::clamp(std::lround(v), 0L, 65535L));
}
uint8_t u8(double v) {
  if (!std::isfinite(v)) return 0;
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

}  // namespace

arcos::ConfigPacket build_config(const ArcosServerConfig& server, const MotionSettings& m) {
  namespace p3at = arcos::p3at;
  using std::chrono::duration;
  arcos::ConfigPacket c;
  c.type = server.robot_type;
  c.subtype = server.robot_subtype;
  c.serial = server.serial_number;
  c.name = server.robot_name;
  c.rot_vel_top = u16(m.rot_vel_top);
  c.trans_vel_top = u16(m.trans_vel_top);
  c.rot_accel_top = p3at::kRotAccelTopDegS2;
  c.trans_accel_top = p3at::kTransAccelTopMmS2;
  c.pwm_max = p3at::kPwmMax;
  c.sip_cycle_ms = u8(duration<double, std::milli>(server.sip_period).count());
  c.host_baud = 0;  // 9600, the P3-AT's default; meaningless over TCP
  c.front_sonar = 1;
  c.rear_sonar = 1;
  c.low_battery_dv = p3at::kLowBatteryDv;
  c.watchdog_ms = u16(duration<double, std::milli>(server.watchdog).count());
  c.rot_vel_max = u16(m.rot_vel_max);
  c.trans_vel_max = u16(m.trans_vel_max);
  c.rot_accel = u16(m.rot_accel);
  c.rot_decel = u16(m.rot_decel);
  c.trans_accel = u16(m.trans_accel);
  c.trans_decel = u16(m.trans_decel);
  c.front_bumpers = p3at::kBumperSegments;
  c.rear_bumpers = p3at::kBumperSegments;
  c.sonar_cycle_ms = p3at::kSonarCycleMs;
  c.gyro_type = server.has_gyro ? 2 : 0;
  c.shutdown_voltage_dv = p3at::kShutdownVoltageDv;
  c.firmware_version = "pioneer-sim";
  return c;
}

}  // namespace pmesh::sim::internal
