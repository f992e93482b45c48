// ARCOS client commands: payload = command number, then an optional argument. An integer
// argument is a type byte (0x3B non-negative, 0x1B negative) and a 16-bit little-endian
// magnitude; a string argument is 0x2B, a length byte, the characters.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace pmesh::arcos {

// Command numbers used by the mesh, and those ARIA-based clients send besides
// (services/arcos/README.md).
enum class Cmd : uint8_t {
  Pulse = 0,
  Open = 1,
  Close = 2,
  Enable = 4,
  SetA = 5,
  SetV = 6,
  SetO = 7,
  Move = 8,
  Rotate = 9,  // the same as RVEL
  SetRv = 10,
  Vel = 11,
  Head = 12,
  DHead = 13,
  Config = 18,
  Encoder = 19,
  RVel = 21,
  SetRa = 23,
  Sonar = 28,
  Stop = 29,
  Vel2 = 32,
  IoRequest = 40,
  EStop = 55
};

inline constexpr uint8_t kArgPositive = 0x3B;
inline constexpr uint8_t kArgNegative = 0x1B;
inline constexpr uint8_t kArgString = 0x2B;
inline constexpr std::size_t kMaxStringArg = 199;  // ARIA refuses longer strings (200-byte packets)

// The sync packets are the bare command numbers 0, 1, 2 (SYNC0..SYNC2) before OPEN.
inline constexpr uint8_t kSync0 = 0, kSync1 = 1, kSync2 = 2;

struct Command {
  uint8_t number = 0;
  enum class Arg { None, Int, String } arg = Arg::None;
  int value = 0;     // for Arg::Int: the signed value (magnitude 0..65535)
  std::string text;  // for Arg::String
};

// Payloads (not framed) for a command with no, an integer or a string argument. Integers are
// clamped to -65535..65535 (the wire's magnitude is 16 bits); never wrapped. Strings longer than
// kMaxStringArg are cut there.
std::vector<uint8_t> command_payload(uint8_t number);
std::vector<uint8_t> command_payload(uint8_t number, int value);
std::vector<uint8_t> command_payload(uint8_t number, std::string_view text);
inline std::vector<uint8_t> command_payload(Cmd c) {
  return command_payload(static_cast<uint8_t>(c));
}
inline std::vector<uint8_t> command_payload(Cmd c, int v) {
  return command_payload(static_cast<uint8_t>(c), v);
}
inline std::vector<uint8_t> command_payload(Cmd c, std::string_view t) {
  return command_payload(static_cast<uint8_t>(c), t);
}

// Decodes a command payload; nullopt when it is malformed (empty, unknown argument type, argument
// cut short). Trailing bytes after a complete argument are ignored.
std::optional<Command> parse_command(std::span<const uint8_t> payload);

// The command's name as the Pioneer's manuals and ARIA spell it ("HEAD", "SONAR_CYCLE"), or
// "#N" for a number with no known name; for logs.
std::string command_name(uint8_t number);

// VEL2's integer argument, built as ARIA's com2Bytes does: the left byte high, the right byte
// low, the 16 bits read as a signed short (so a negative left wheel gives a negative argument,
// sent with kArgNegative). Each wheel is in Vel2Divisor units (20 mm/s on a P3-AT).
int vel2_argument(int8_t left, int8_t right);
struct Vel2Wheels {
  int8_t left = 0, right = 0;
};
// The inverse, for the robot's side: any argument's low 16 bits, split into the two bytes.
Vel2Wheels vel2_wheels(int argument);

}  // namespace pmesh::arcos
