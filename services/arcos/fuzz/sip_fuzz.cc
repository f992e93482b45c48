// libFuzzer target: arbitrary bytes as a SIP payload (and as a command and a SYNC2 reply).
// decode_sip must never crash or read past the end; what it accepts must survive
// encode -> decode unchanged in every field it reports.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>

#include "services/arcos/command.h"
#include "services/arcos/sip.h"

using namespace pmesh::arcos;

namespace {

bool same(const StandardSip& a, const StandardSip& b) {
  if (a.moving != b.moving || a.x != b.x || a.y != b.y || a.heading != b.heading ||
      a.left_vel != b.left_vel || a.right_vel != b.right_vel || a.battery != b.battery ||
      a.stall_bumpers != b.stall_bumpers || a.control != b.control || a.flags != b.flags ||
      a.compass != b.compass || a.sonars.size() != b.sonars.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.sonars.size(); ++i) {
    if (a.sonars[i].index != b.sonars[i].index || a.sonars[i].range != b.sonars[i].range)
      return false;
  }
  return a.grip_state == b.grip_state && a.anport == b.anport && a.analog == b.analog &&
         a.digin == b.digin && a.digout == b.digout && a.battery_x10 == b.battery_x10 &&
         a.charge_state == b.charge_state && a.rot_vel == b.rot_vel &&
         a.fault_flags == b.fault_flags;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::span<const uint8_t> payload(data, size);
  std::string error;
  const auto sip = decode_sip(payload, &error);
  if (sip) {
    if (sip->sonars.size() * 3 + kSipMandatoryBytes > size) std::abort();  // read past the end?
    const auto again = decode_sip(encode_sip(*sip));
    if (!again || !same(*sip, *again)) std::abort();
  } else if (error.empty()) {
    std::abort();
  }
  if (auto cmd = parse_command(payload)) {
    if (cmd->arg == Command::Arg::Int && (cmd->value < -65535 || cmd->value > 65535)) std::abort();
    if (cmd->arg == Command::Arg::String && cmd->text.size() + 3 > size) std::abort();
  }
  (void)parse_sync2_reply(payload);
  return 0;
}
