#include "services/arcos/config_packet.h"

namespace pmesh::arcos {
namespace {

class Writer {
 public:
  void u8(uint8_t v) { out.push_back(v); }
  void s8(int8_t v) { u8(static_cast<uint8_t>(v)); }
  void u16(uint16_t v) {
    out.push_back(static_cast<uint8_t>(v & 0xFF));
    out.push_back(static_cast<uint8_t>(v >> 8));
  }
  void s16(int16_t v) { u16(static_cast<uint16_t>(v)); }
  void u32(uint32_t v) {
    u16(static_cast<uint16_t>(v & 0xFFFF));
    u16(static_cast<uint16_t>(v >> 16));
  }
  void str(const std::string& s) {
    constexpr std::size_t kMaxChars = 40;
    for (std::size_t i = 0; i < s.size() && i < kMaxChars && s[i] != '\0'; ++i)
      out.push_back(static_cast<uint8_t>(s[i]));
    out.push_back(0);
  }
  std::vector<uint8_t> out;
};

}  // namespace

std::vector<uint8_t> encode_config_packet(const ConfigPacket& c) {
  Writer w;
  w.u8(kConfigPacket);
  w.str(c.type);
  w.str(c.subtype);
  w.str(c.serial);
  w.u8(4);  // a constant the firmware sends and clients skip
  w.u16(c.rot_vel_top);
  w.u16(c.trans_vel_top);
  w.u16(c.rot_accel_top);
  w.u16(c.trans_accel_top);
  w.u16(c.pwm_max);
  w.str(c.name);
  w.u8(c.sip_cycle_ms);
  w.u8(c.host_baud);
  w.u8(c.aux1_baud);
  w.u16(c.has_gripper);
  w.u16(c.front_sonar);
  w.u8(c.rear_sonar);
  w.u16(c.low_battery_dv);
  w.u16(c.rev_count);
  w.u16(c.watchdog_ms);
  w.u8(c.normal_motor_packets);
  w.u16(c.stall_value);
  w.u16(c.stall_count);
  w.u16(c.joy_vel);
  w.u16(c.joy_rot_vel);
  w.u16(c.rot_vel_max);
  w.u16(c.trans_vel_max);
  w.u16(c.rot_accel);
  w.u16(c.rot_decel);
  w.u16(c.rot_kp);
  w.u16(c.rot_kv);
  w.u16(c.rot_ki);
  w.u16(c.trans_accel);
  w.u16(c.trans_decel);
  w.u16(c.trans_kp);
  w.u16(c.trans_kv);
  w.u16(c.trans_ki);
  w.u8(c.front_bumpers);
  w.u8(c.rear_bumpers);
  w.u8(c.has_charger);
  w.u8(c.sonar_cycle_ms);
  w.u8(c.reset_baud);
  w.u8(c.gyro_type);
  w.s16(c.drift_factor);
  w.u8(c.aux2_baud);
  w.u8(c.aux3_baud);
  w.u16(c.ticks_per_mm);
  w.u16(c.shutdown_voltage_dv);
  w.str(c.firmware_version);
  w.u16(c.gyro_cw);
  w.u16(c.gyro_ccw);
  w.u8(c.kinematics_delay);
  w.u16(c.lat_vel_top);
  w.u16(c.lat_accel_top);
  w.u16(c.lat_vel_max);
  w.u16(c.lat_accel);
  w.u16(c.lat_decel);
  w.u16(c.charge_threshold);
  w.u8(c.pdb_port);
  w.u16(c.gyro_rate_limit);
  w.s8(c.high_temperature_shutdown);
  w.u16(c.power_bits);
  w.u8(c.battery_type);
  w.u16(c.state_of_charge_low);
  w.u16(c.state_of_charge_shutdown);
  w.str(c.bootloader_version);
  w.u32(c.config_flags);
  w.s16(c.gyro_firmware_version);
  return std::move(w.out);
}

}  // namespace pmesh::arcos
