#include "services/arcos/command.h"

#include <algorithm>
#include <cstdlib>

namespace pmesh::arcos {

std::vector<uint8_t> command_payload(uint8_t number) {
  return {number};
}

std::vector<uint8_t> command_payload(uint8_t number, int value) {
  const int clamped = std::clamp(value, -65535, 65535);
  const unsigned magnitude = static_cast<unsigned>(std::abs(clamped));
  return {number, clamped < 0 ? kArgNegative : kArgPositive, static_cast<uint8_t>(magnitude & 0xFF),
          static_cast<uint8_t>(magnitude >> 8)};
}

std::vector<uint8_t> command_payload(uint8_t number, std::string_view text) {
  // The length is one byte; the rest of a longer string could not be described by it.
  const std::size_t length = std::min<std::size_t>(text.size(), kMaxStringArg);
  std::vector<uint8_t> out(3 + length);
  out[0] = number;
  out[1] = kArgString;
  out[2] = static_cast<uint8_t>(length);
  std::copy_n(text.data(), length, out.begin() + 3);
  return out;
}

std::optional<Command> parse_command(std::span<const uint8_t> payload) {
  if (payload.empty()) return std::nullopt;
  Command command;
  command.number = payload[0];
  if (payload.size() == 1) return command;
  const uint8_t type = payload[1];
  if (type == kArgPositive || type == kArgNegative) {
    if (payload.size() < 4) return std::nullopt;
    const int magnitude = payload[2] | (payload[3] << 8);
    command.arg = Command::Arg::Int;
    command.value = type == kArgNegative ? -magnitude : magnitude;
    return command;
  }
  if (type == kArgString) {
    if (payload.size() < 3) return std::nullopt;
    const std::size_t length = payload[2];
    if (payload.size() < 3 + length) return std::nullopt;
    command.arg = Command::Arg::String;
    command.text.assign(payload.begin() + 3,
                        payload.begin() + 3 + static_cast<std::ptrdiff_t>(length));
    return command;
  }
  return std::nullopt;
}

int vel2_argument(int8_t left, int8_t right) {
  // ARIA's com2Bytes: (high << 8) + low, squeezed into a signed 16-bit argument.
  const auto packed =
      static_cast<uint16_t>((static_cast<uint8_t>(left) << 8) | static_cast<uint8_t>(right));
  return static_cast<int16_t>(packed);
}

Vel2Wheels vel2_wheels(int argument) {
  const auto packed = static_cast<uint16_t>(argument & 0xFFFF);
  return {static_cast<int8_t>(packed >> 8), static_cast<int8_t>(packed & 0xFF)};
}

}  // namespace pmesh::arcos
