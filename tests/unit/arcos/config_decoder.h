// A configuration-packet (0x20) reader written for the tests from the packet description in
// services/arcos/README.md, independently of the codec's encoder: it walks the payload field
// by field, in the documented order and widths, and records each as name = value.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace pmesh::arcos::testing {

class ConfigDecoder {
 public:
  using Value = std::variant<long, std::string>;

  // False (and `error` says where) when the payload ends inside a field or is not type 0x20.
  bool decode(std::span<const uint8_t> payload) {
    bytes_ = payload;
    pos_ = 0;
    if (bytes_.empty() || bytes_[0] != 0x20) return fail("type");
    pos_ = 1;
    return str("type") && str("subtype") && str("serial") && u8("constant_4") &&
           u16("rot_vel_top") && u16("trans_vel_top") && u16("rot_accel_top") &&
           u16("trans_accel_top") && u16("pwm_max") && str("name") && u8("sip_cycle") &&
           u8("host_baud") && u8("aux1_baud") && u16("has_gripper") && u16("front_sonar") &&
           u8("rear_sonar") && u16("low_battery") && u16("rev_count") && u16("watchdog") &&
           u8("normal_motor_packets") && u16("stall_value") && u16("stall_count") &&
           u16("joy_vel") && u16("joy_rot_vel") && u16("rot_vel_max") && u16("trans_vel_max") &&
           u16("rot_accel") && u16("rot_decel") && u16("rot_kp") && u16("rot_kv") &&
           u16("rot_ki") && u16("trans_accel") && u16("trans_decel") && u16("trans_kp") &&
           u16("trans_kv") && u16("trans_ki") && u8("front_bumpers") && u8("rear_bumpers") &&
           u8("has_charger") && u8("sonar_cycle") && u8("reset_baud") && u8("gyro_type") &&
           s16("drift_factor") && u8("aux2_baud") && u8("aux3_baud") && u16("ticks_per_mm") &&
           u16("shutdown_voltage") && str("firmware_version") && u16("gyro_cw") &&
           u16("gyro_ccw") && u8("kinematics_delay");
  }
  std::size_t consumed() const { return pos_; }

  long num(const std::string& field) const { return std::get<long>(fields.at(field)); }
  std::string text(const std::string& field) const {
    return std::get<std::string>(fields.at(field));
  }

  std::map<std::string, Value> fields;
  std::vector<std::string> order;  // field names as read
  std::string error;

 private:
  bool fail(const std::string& field) {
    error = "payload ends in field " + field + " at byte " + std::to_string(pos_);
    return false;
  }
  void put(const std::string& field, Value v) {
    fields[field] = std::move(v);
    order.push_back(field);
  }
  bool u8(const std::string& field) {
    if (pos_ + 1 > bytes_.size()) return fail(field);
    put(field, static_cast<long>(bytes_[pos_++]));
    return true;
  }
  bool u16(const std::string& field) {
    if (pos_ + 2 > bytes_.size()) return fail(field);
    put(field, static_cast<long>(bytes_[pos_]) + 256L * bytes_[pos_ + 1]);  // little-endian
    pos_ += 2;
    return true;
  }
  bool s16(const std::string& field) {
    if (pos_ + 2 > bytes_.size()) return fail(field);
    long v = static_cast<long>(bytes_[pos_]) + 256L * bytes_[pos_ + 1];
    if (v >= 32768) v -= 65536;
    put(field, v);
    pos_ += 2;
    return true;
  }
  bool str(const std::string& field) {
    std::string s;
    while (pos_ < bytes_.size() && bytes_[pos_] != 0)
      s.push_back(static_cast<char>(bytes_[pos_++]));
    if (pos_ >= bytes_.size()) return fail(field);  // no terminating NUL
    ++pos_;
    put(field, s);
    return true;
  }

  std::span<const uint8_t> bytes_;
  std::size_t pos_ = 0;
};

}  // namespace pmesh::arcos::testing
