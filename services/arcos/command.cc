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

std::string command_name(uint8_t number) {
  // The client commands of the Pioneer's firmware and of MobileSim, by number.
  switch (number) {
    case 0:
      return "PULSE";
    case 1:
      return "OPEN";
    case 2:
      return "CLOSE";
    case 3:
      return "POLLING";
    case 4:
      return "ENABLE";
    case 5:
      return "SETA";
    case 6:
      return "SETV";
    case 7:
      return "SETO";
    case 8:
      return "MOVE";
    case 9:
      return "ROTATE";
    case 10:
      return "SETRV";
    case 11:
      return "VEL";
    case 12:
      return "HEAD";
    case 13:
      return "DHEAD";
    case 15:
      return "SAY";
    case 17:
      return "JOYINFO";
    case 18:
      return "CONFIG";
    case 19:
      return "ENCODER";
    case 20:
      return "SETRVDIR";
    case 21:
      return "RVEL";
    case 22:
      return "DCHEAD";
    case 23:
      return "SETRA";
    case 26:
      return "IMUREQUEST";
    case 28:
      return "SONAR";
    case 29:
      return "STOP";
    case 30:
      return "DIGOUT";
    case 32:
      return "VEL2";
    case 33:
      return "GRIPPER";
    case 35:
      return "ADSEL";
    case 36:
      return "GRIPPERVAL";
    case 37:
      return "GRIPPERPACREQUEST";
    case 40:
      return "IOREQUEST";
    case 41:
      return "PTUPOS";
    case 42:
      return "TTY2";
    case 43:
      return "GETAUX";
    case 44:
      return "BUMPSTALL";
    case 45:
      return "TCM2";
    case 47:
      return "JOYDRIVE";
    case 48:
      return "SONAR_CYCLE";
    case 49:
      return "MOVINGBLINK";
    case 50:
      return "HOSTBAUD";
    case 51:
      return "AUX1BAUD";
    case 52:
      return "AUX2BAUD";
    case 55:
      return "ESTOP";
    case 56:
      return "ESTALL";
    case 58:
      return "GYRO";
    case 60:
      return "TTY4";
    case 61:
      return "GETAUX3";
    case 62:
      return "BATTERYINFO";
    case 65:
      return "CALCOMP";
    case 66:
      return "TTY3";
    case 67:
      return "GETAUX2";
    case 110:
      return "LATVEL";
    case 113:
      return "LATACCEL";
    case 123:
      return "ACCELINFO";
    case 124:
      return "TORQUEINFO";
    case 149:
      return "HEADINGINFO";
    case 224:
      return "SIM_SET_POSE";
    case 225:
      return "SIM_RESET";
    case 226:
      return "SIM_MODEL_CONFIG";
    case 230:
      return "SIM_LRF_ENABLE";
    case 236:
      return "SIM_CTRL";
    case 237:
      return "SIM_STAT";
    case 238:
      return "SIM_MESSAGE";
    case 239:
      return "SIM_EXIT";
    default:
      break;
  }
  std::string unnamed = "#";
  unnamed += std::to_string(number);
  return unnamed;
}

}  // namespace pmesh::arcos
