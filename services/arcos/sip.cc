#include "services/arcos/sip.h"

#include <stdexcept>

namespace pmesh::arcos {

namespace {

void put_u8(std::vector<uint8_t>& out, uint8_t v) {
  out.push_back(v);
}
void put_u16(std::vector<uint8_t>& out, uint16_t v) {
  out.push_back(static_cast<uint8_t>(v & 0xFF));
  out.push_back(static_cast<uint8_t>(v >> 8));
}
void put_i16(std::vector<uint8_t>& out, int16_t v) {
  put_u16(out, static_cast<uint16_t>(v));
}

// Reads little-endian fields off a payload, remembering how far it got.
class Reader {
 public:
  explicit Reader(std::span<const uint8_t> bytes) : bytes_(bytes) {}
  std::size_t remaining() const { return bytes_.size() - pos_; }
  bool u8(uint8_t& v) {
    if (remaining() < 1) return false;
    v = bytes_[pos_++];
    return true;
  }
  bool u16(uint16_t& v) {
    if (remaining() < 2) return false;
    v = static_cast<uint16_t>(bytes_[pos_] | (bytes_[pos_ + 1] << 8));
    pos_ += 2;
    return true;
  }
  bool i16(int16_t& v) {
    uint16_t u = 0;
    if (!u16(u)) return false;
    v = static_cast<int16_t>(u);
    return true;
  }
  // Optional trailing fields: each is read only when all its bytes remain, and once one is
  // missing the later ones are too (they are positional).
  template <typename T>
  void optional_u8(std::optional<T>& field) {
    uint8_t v = 0;
    if (!ended_ && u8(v))
      field = v;
    else
      ended_ = true;
  }
  void optional_u16(std::optional<uint16_t>& field) {
    uint16_t v = 0;
    if (!ended_ && u16(v))
      field = v;
    else
      ended_ = true;
  }
  void optional_i16(std::optional<int16_t>& field) {
    int16_t v = 0;
    if (!ended_ && i16(v))
      field = v;
    else
      ended_ = true;
  }

 private:
  std::span<const uint8_t> bytes_;
  std::size_t pos_ = 0;
  bool ended_ = false;
};

std::optional<StandardSip> fail(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
  return std::nullopt;
}

}  // namespace

std::vector<uint8_t> encode_sip(const StandardSip& sip) {
  if (sip.sonars.size() > 255) {
    throw std::length_error("a SIP carries at most 255 sonar readings, not " +
                            std::to_string(sip.sonars.size()));
  }
  std::vector<uint8_t> out;
  out.reserve(kSipMandatoryBytes + 3 * sip.sonars.size() + 12);
  put_u8(out, sip.moving ? kSipMoving : kSipStopped);
  put_u16(out, sip.x);
  put_u16(out, sip.y);
  put_i16(out, sip.heading);
  put_i16(out, sip.left_vel);
  put_i16(out, sip.right_vel);
  put_u8(out, sip.battery);
  put_u16(out, sip.stall_bumpers);
  put_u16(out, sip.control);
  put_u16(out, sip.flags);
  put_u8(out, sip.compass);
  put_u8(out, static_cast<uint8_t>(sip.sonars.size()));
  for (const SonarRange& s : sip.sonars) {
    put_u8(out, s.index);
    put_u16(out, s.range);
  }
  // Optional fields: write up to the last one present, zeros for absent ones before it.
  int last = -1;
  const bool present[] = {
      sip.grip_state.has_value(),   sip.anport.has_value(),  sip.analog.has_value(),
      sip.digin.has_value(),        sip.digout.has_value(),  sip.battery_x10.has_value(),
      sip.charge_state.has_value(), sip.rot_vel.has_value(), sip.fault_flags.has_value()};
  for (int i = 0; i < 9; ++i) {
    if (present[i]) last = i;
  }
  if (last >= 0) put_u8(out, sip.grip_state.value_or(0));
  if (last >= 1) put_u8(out, sip.anport.value_or(0));
  if (last >= 2) put_u8(out, sip.analog.value_or(0));
  if (last >= 3) put_u8(out, sip.digin.value_or(0));
  if (last >= 4) put_u8(out, sip.digout.value_or(0));
  if (last >= 5) put_u16(out, sip.battery_x10.value_or(0));
  if (last >= 6) put_u8(out, sip.charge_state.value_or(0));
  if (last >= 7) put_i16(out, sip.rot_vel.value_or(0));
  if (last >= 8) put_u16(out, sip.fault_flags.value_or(0));
  return out;
}

std::optional<StandardSip> decode_sip(std::span<const uint8_t> payload, std::string* error) {
  if (payload.empty()) return fail(error, "SIP: empty payload");
  if (payload[0] != kSipStopped && payload[0] != kSipMoving) {
    return fail(error, "SIP: packet type " + std::to_string(payload[0]) +
                           " is not a standard SIP (0x32 or 0x33)");
  }
  StandardSip sip;
  sip.moving = payload[0] == kSipMoving;
  Reader r(payload.subspan(1));
  auto cut = [&](const char* field) {
    return fail(error, std::string("SIP cut short at field '") + field + "' (" +
                           std::to_string(payload.size()) + " payload bytes)");
  };
  if (!r.u16(sip.x)) return cut("x");
  if (!r.u16(sip.y)) return cut("y");
  if (!r.i16(sip.heading)) return cut("heading");
  if (!r.i16(sip.left_vel)) return cut("left_vel");
  if (!r.i16(sip.right_vel)) return cut("right_vel");
  if (!r.u8(sip.battery)) return cut("battery");
  if (!r.u16(sip.stall_bumpers)) return cut("stall_bumpers");
  if (!r.u16(sip.control)) return cut("control");
  if (!r.u16(sip.flags)) return cut("flags");
  if (!r.u8(sip.compass)) return cut("compass");
  uint8_t count = 0;
  if (!r.u8(count)) return cut("sonar_count");
  sip.sonars.reserve(count);
  for (unsigned i = 0; i < count; ++i) {
    SonarRange s;
    if (!r.u8(s.index) || !r.u16(s.range)) {
      return fail(error, "SIP cut short at sonar reading " + std::to_string(i + 1) + " of " +
                             std::to_string(count) + " (" + std::to_string(payload.size()) +
                             " payload bytes)");
    }
    sip.sonars.push_back(s);
  }
  r.optional_u8(sip.grip_state);
  r.optional_u8(sip.anport);
  r.optional_u8(sip.analog);
  r.optional_u8(sip.digin);
  r.optional_u8(sip.digout);
  r.optional_u16(sip.battery_x10);
  r.optional_u8(sip.charge_state);
  r.optional_i16(sip.rot_vel);
  r.optional_u16(sip.fault_flags);
  return sip;
}

std::vector<uint8_t> sync2_reply_payload(const std::string& name, const std::string& type,
                                         const std::string& subtype) {
  std::vector<uint8_t> out{2};
  for (const std::string* s : {&name, &type, &subtype}) {
    out.insert(out.end(), s->begin(), s->end());
    out.push_back(0);
  }
  return out;
}

std::optional<RobotIdentity> parse_sync2_reply(std::span<const uint8_t> payload) {
  if (payload.size() < 2 || payload[0] != 2) return std::nullopt;
  RobotIdentity id;
  std::string* fields[] = {&id.name, &id.type, &id.subtype};
  std::size_t pos = 1;
  for (std::string* field : fields) {
    while (pos < payload.size() && payload[pos] != 0)
      field->push_back(static_cast<char>(payload[pos++]));
    if (pos < payload.size()) ++pos;  // the NUL
  }
  if (id.name.empty()) return std::nullopt;
  return id;
}

}  // namespace pmesh::arcos
