#include "services/arcos/packet_parser.h"

#include <algorithm>

#include "services/arcos/packet.h"

namespace pmesh::arcos {

namespace {

// Smallest byte count N: a type byte and the two checksum bytes.
constexpr std::size_t kMinCount = 3;

// Checksum over buffer[first, last), the same arithmetic as checksum() without copying.
uint16_t checksum_of(const std::deque<uint8_t>& buffer, std::size_t first, std::size_t last) {
  uint32_t sum = 0;
  std::size_t i = first;
  for (; i + 1 < last; i += 2) {
    sum = (sum + ((uint32_t{buffer[i]} << 8) | buffer[i + 1])) & 0xFFFFu;
  }
  if (i < last) sum ^= buffer[i];
  return static_cast<uint16_t>(sum);
}

// Position of the first 0xFA 0xFB starting in [from, limit); buffer.size() when there is none.
// With `partial`, a lone 0xFA as the very last byte counts too, since its 0xFB may be on the way.
std::size_t find_header(const std::deque<uint8_t>& buffer, std::size_t from, std::size_t limit,
                        bool partial) {
  for (std::size_t i = from; i < limit; ++i) {
    if (buffer[i] != kHeader0) continue;
    if (i + 1 < buffer.size() ? buffer[i + 1] == kHeader1 : partial) return i;
  }
  return buffer.size();
}

}  // namespace

void PacketParser::feed(std::span<const uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

std::optional<std::vector<uint8_t>> PacketParser::next() {
  for (;;) {
    // Skip to a header.
    const std::size_t start = find_header(buffer_, 0, buffer_.size(), true);
    if (start > 0) {
      stats_.garbage_bytes += start;
      buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start));
    }
    if (buffer_.size() < 3) return std::nullopt;
    const std::size_t count = buffer_[2];
    if (count < kMinCount) {
      // Cannot be a packet; drop the header and look again from the count byte on.
      ++stats_.bad_lengths;
      buffer_.erase(buffer_.begin(), buffer_.begin() + 2);
      continue;
    }
    const std::size_t total = 3 + count;
    if (buffer_.size() < total) return std::nullopt;  // wait for the rest
    const std::size_t payload_end = total - 2;
    const uint16_t wanted =
        static_cast<uint16_t>((buffer_[payload_end] << 8) | buffer_[payload_end + 1]);
    if (checksum_of(buffer_, 3, payload_end) == wanted) {
      std::vector<uint8_t> payload(buffer_.begin() + 3,
                                   buffer_.begin() + static_cast<std::ptrdiff_t>(payload_end));
      buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(total));
      ++stats_.packets;
      return payload;
    }
    // A bad packet. If another header starts inside it, the packet was most likely cut short by
    // the next one: resume there so that the next packet is not lost with it.
    const std::size_t inner = find_header(buffer_, 1, total, false);
    if (inner < total) {
      ++stats_.truncated;
      buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(inner));
    } else {
      ++stats_.bad_checksums;
      buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(total));
    }
  }
}

void PacketParser::reset() {
  if (!buffer_.empty()) {
    if (buffer_.front() == kHeader0) {
      ++stats_.truncated;
    } else {
      stats_.garbage_bytes += buffer_.size();
    }
  }
  buffer_.clear();
}

}  // namespace pmesh::arcos
