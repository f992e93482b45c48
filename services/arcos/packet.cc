#include "services/arcos/packet.h"

#include <stdexcept>
#include <string>

namespace pmesh::arcos {

uint16_t checksum(std::span<const uint8_t> payload) {
  uint32_t sum = 0;
  std::size_t i = 0;
  for (; i + 1 < payload.size(); i += 2) {
    sum = (sum + ((uint32_t{payload[i]} << 8) | payload[i + 1])) & 0xFFFFu;
  }
  if (i < payload.size()) sum ^= payload[i];
  return static_cast<uint16_t>(sum);
}

std::vector<uint8_t> frame_packet(std::span<const uint8_t> payload) {
  if (payload.size() > kMaxPayload) {
    throw std::length_error("ARCOS payload of " + std::to_string(payload.size()) +
                            " bytes exceeds the maximum of " + std::to_string(kMaxPayload));
  }
  std::vector<uint8_t> out;
  out.reserve(payload.size() + 5);
  out.push_back(kHeader0);
  out.push_back(kHeader1);
  out.push_back(static_cast<uint8_t>(payload.size() + 2));
  out.insert(out.end(), payload.begin(), payload.end());
  const uint16_t sum = checksum(payload);
  out.push_back(static_cast<uint8_t>(sum >> 8));
  out.push_back(static_cast<uint8_t>(sum & 0xFF));
  return out;
}

}  // namespace pmesh::arcos
