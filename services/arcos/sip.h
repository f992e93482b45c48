// The standard SIP (server information packet), type 0x32 when stopped, 0x33 when moving, in
// robot units, exactly as on the wire (services/arcos/README.md, "The standard SIP"). Conversion to
// SI is the bridge's business, not the codec's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace pmesh::arcos {

inline constexpr uint8_t kSipStopped = 0x32;
inline constexpr uint8_t kSipMoving = 0x33;

struct SonarRange {
  uint8_t index = 0;
  uint16_t range = 0;  // robot units (mm on a P3-AT, RangeConvFactor 1.0)
};

struct StandardSip {
  bool moving = false;  // packet type 0x33 rather than 0x32
  uint16_t x = 0;       // 15 bits used, wraps; times DistConvFactor gives mm
  uint16_t y = 0;
  int16_t heading = 0;   // 4096ths of a turn
  int16_t left_vel = 0;  // mm/s (times VelConvFactor)
  int16_t right_vel = 0;
  uint8_t battery = 0;  // tenths of a volt
  uint16_t stall_bumpers =
      0;  // bit 0 left stall, bit 8 right stall (ARIA's convention), bumpers in the rest
  uint16_t control = 0;            // control heading
  uint16_t flags = 0;              // bit 0 motors enabled, bits 1-4 sonar array status
  uint8_t compass = 0;             // 2-degree units
  std::vector<SonarRange> sonars;  // the sonars that fired since the last SIP
  // Optional trailing fields, present only when the packet had the bytes for them.
  std::optional<uint8_t> grip_state, anport, analog, digin, digout;
  std::optional<uint16_t>
      battery_x10;  // real battery voltage, tenths of a volt (ARIA: "batteryX10")
  std::optional<uint8_t> charge_state;
  std::optional<int16_t> rot_vel;  // tenths of a degree per second
  std::optional<uint16_t> fault_flags;
};

// Wire order after the sonars (ARIA's ArRobot::processMotorPacket): grip_state, anport, analog,
// digin, digout (ARIA reads these five as one block), battery_x10, charge_state, rot_vel,
// fault_flags. Later fields (lateral velocity, temperature, state of charge, time stamp, flags3)
// are skipped by decode_sip and never written.
inline constexpr std::size_t kSipMandatoryBytes = 20;  // type byte to sonar count, no sonars

// Encodes a standard SIP payload (type byte first, not framed). Optional fields are written in
// order up to the last one present (absent ones before it are written as 0).
std::vector<uint8_t> encode_sip(const StandardSip& sip);

// Decodes a standard SIP payload. nullopt (and `error` says why, naming the field) when the type
// is not 0x32/0x33 or a mandatory field is cut short; optional fields are read only while bytes
// remain.
std::optional<StandardSip> decode_sip(std::span<const uint8_t> payload,
                                      std::string* error = nullptr);

// The answer to SYNC2, payload form: the type byte 2 (the SYNC2 echo, which ARIA checks), then
// three NUL-terminated strings (name, type, subtype). parse_sync2_reply wants the 2 and a name;
// a missing last NUL or missing trailing strings are tolerated (empty).
std::vector<uint8_t> sync2_reply_payload(const std::string& name, const std::string& type,
                                         const std::string& subtype);
struct RobotIdentity {
  std::string name, type, subtype;
};
std::optional<RobotIdentity> parse_sync2_reply(std::span<const uint8_t> payload);

}  // namespace pmesh::arcos
