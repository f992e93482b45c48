// ARCOS client commands: payload = command number, then an optional argument. An integer
// argument is a type byte (0x3B non-negative, 0x1B negative) and a 16-bit little-endian
// magnitude; a string argument is 0x2B, a length byte, the characters.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace pmesh::arcos {

// Command numbers used by the mesh, and those ARIA-based clients send besides (ARCOS.md).
enum class Cmd : uint8_t {
  Pulse = 0, Open = 1, Close = 2, Enable = 4, SetA = 5, SetV = 6, SetO = 7, Move = 8,
  SetRv = 10, Vel = 11, Head = 12, DHead = 13, Config = 18, Encoder = 19, RVel = 21,
  SetRa = 23, Sonar = 28, Stop = 29, Vel2 = 32, IoRequest = 40
};

inline constexpr uint8_t kArgPositive = 0x3B;
inline constexpr uint8_t kArgNegative = 0x1B;
inline constexpr uint8_t kArgString = 0x2B;

// The sync packets are the bare command numbers 0, 1, 2 (SYNC0..SYNC2) before OPEN.
inline constexpr uint8_t kSync0 = 0, kSync1 = 1, kSync2 = 2;

struct Command {
  uint8_t number = 0;
  enum class Arg { None, Int, String } arg = Arg::None;
  int value = 0;       // for Arg::Int: the signed value (magnitude 0..65535)
  std::string text;    // for Arg::String
};

// Payloads (not framed) for a command with no, an integer or a string argument. Integers are
// clamped to -65535..65535 (the wire's magnitude is 16 bits); never wrapped.
std::vector<uint8_t> command_payload(uint8_t number);
std::vector<uint8_t> command_payload(uint8_t number, int value);
std::vector<uint8_t> command_payload(uint8_t number, std::string_view text);
inline std::vector<uint8_t> command_payload(Cmd c) { return command_payload(static_cast<uint8_t>(c)); }
inline std::vector<uint8_t> command_payload(Cmd c, int v) { return command_payload(static_cast<uint8_t>(c), v); }

// Decodes a command payload; nullopt when it is malformed (unknown argument type, argument
// cut short). Trailing bytes after a complete argument are ignored.
std::optional<Command> parse_command(std::span<const uint8_t> payload);

}  // namespace pmesh::arcos
