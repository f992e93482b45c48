// ARCOS/SIP framing: 0xFA 0xFB, a byte count N, then N bytes (payload, then a 2-byte checksum
// sent high byte first). N = payload length + 2. See services/arcos/README.md, "Framing".
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace pmesh::arcos {

inline constexpr uint8_t kHeader0 = 0xFA;
inline constexpr uint8_t kHeader1 = 0xFB;
// N is one byte and includes the 2 checksum bytes. (ARIA itself never sends more than about 200.)
inline constexpr std::size_t kMaxPayload = 253;

// The ARCOS checksum of a payload: big-endian 16-bit word sums, an odd last byte XORed into the
// low byte.
uint16_t checksum(std::span<const uint8_t> payload);

// A whole packet (header, count, payload, checksum) for `payload`; throws std::length_error when
// the payload is longer than kMaxPayload.
std::vector<uint8_t> frame_packet(std::span<const uint8_t> payload);

}  // namespace pmesh::arcos
