// The configuration packet (type 0x20), the robot's answer to CONFIG (18): its identity, its
// limits (the fixed tops and the current SETV/SETRV/SETA/SETRA values), its accessories and its
// FLASH settings, in the field order ARIA's config reader expects (services/arcos/README.md, "The
// configuration packet"). Robot units throughout; encoding only: clients read it, the simulator
// writes it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pmesh::arcos {

inline constexpr uint8_t kConfigPacket = 0x20;

struct ConfigPacket {
  std::string type = "Pioneer";
  std::string subtype = "p3at";
  std::string serial;            // "SIM" marks a simulator for ARIA
  uint16_t rot_vel_top = 0;      // deg/s, the ceiling of SETRV
  uint16_t trans_vel_top = 0;    // mm/s, the ceiling of SETV
  uint16_t rot_accel_top = 0;    // deg/s^2
  uint16_t trans_accel_top = 0;  // mm/s^2
  uint16_t pwm_max = 0;
  std::string name;
  uint8_t sip_cycle_ms = 100;
  uint8_t host_baud = 0;  // code: 0 9600, 1 19200, 2 38400, 3 57600, 4 115200
  uint8_t aux1_baud = 0;
  uint16_t has_gripper = 0;
  uint16_t front_sonar = 0;  // non-zero: a front ring is fitted
  uint8_t rear_sonar = 0;
  uint16_t low_battery_dv = 0;  // decivolts
  uint16_t rev_count = 0;
  uint16_t watchdog_ms = 0;
  uint8_t normal_motor_packets = 0;
  uint16_t stall_value = 0;
  uint16_t stall_count = 0;
  uint16_t joy_vel = 0;
  uint16_t joy_rot_vel = 0;
  uint16_t rot_vel_max = 0;    // current SETRV, deg/s
  uint16_t trans_vel_max = 0;  // current SETV, mm/s
  uint16_t rot_accel = 0;      // deg/s^2
  uint16_t rot_decel = 0;
  uint16_t rot_kp = 0, rot_kv = 0, rot_ki = 0;
  uint16_t trans_accel = 0;  // mm/s^2
  uint16_t trans_decel = 0;
  uint16_t trans_kp = 0, trans_kv = 0, trans_ki = 0;
  uint8_t front_bumpers = 0;  // segments
  uint8_t rear_bumpers = 0;
  uint8_t has_charger = 0;
  uint8_t sonar_cycle_ms = 40;
  uint8_t reset_baud = 0;  // 2: yes
  uint8_t gyro_type = 0;
  int16_t drift_factor = 0;
  uint8_t aux2_baud = 0;
  uint8_t aux3_baud = 0;
  uint16_t ticks_per_mm = 0;
  uint16_t shutdown_voltage_dv = 0;
  std::string firmware_version;
  uint16_t gyro_cw = 0, gyro_ccw = 0;
  uint8_t kinematics_delay = 0;
  // Fields newer firmware appends (ARIA reads them while bytes remain): lateral motion (none on a
  // P3-AT), power board, battery and version details.
  uint16_t lat_vel_top = 0, lat_accel_top = 0, lat_vel_max = 0, lat_accel = 0, lat_decel = 0;
  uint16_t charge_threshold = 0;
  uint8_t pdb_port = 0;
  uint16_t gyro_rate_limit = 0;
  int8_t high_temperature_shutdown = 0;
  uint16_t power_bits = 0;
  uint8_t battery_type = 0;
  uint16_t state_of_charge_low = 0;
  uint16_t state_of_charge_shutdown = 0;
  std::string bootloader_version;
  uint32_t config_flags = 0;
  int16_t gyro_firmware_version = 0;
};

// The payload (type byte 0x20 first, not framed). Strings are NUL-terminated and cut at 40
// characters so the packet always fits.
std::vector<uint8_t> encode_config_packet(const ConfigPacket& c);

}  // namespace pmesh::arcos
