// PacketParser: turns a byte stream from a link into ARCOS packet payloads. Garbage between
// packets, bad checksums and truncated or impossible packets are counted and skipped; the parser
// resynchronises on the next 0xFA 0xFB. It never throws on input.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <vector>

namespace pmesh::arcos {

struct ParserStats {
  uint64_t packets = 0;        // good packets delivered
  uint64_t garbage_bytes = 0;  // bytes skipped while looking for a header
  uint64_t bad_checksums = 0;  // complete packets whose checksum was wrong
  uint64_t bad_lengths = 0;    // byte counts that cannot be a packet (N < 3: no type byte)
  uint64_t truncated = 0;      // packets cut short by a new header, or pending at reset()
  uint64_t dropped() const { return bad_checksums + bad_lengths + truncated; }
};

class PacketParser {
 public:
  // Appends bytes received from the link.
  void feed(std::span<const uint8_t> bytes);

  // The next complete, valid payload (command number or packet type first), if any.
  std::optional<std::vector<uint8_t>> next();

  // Discards buffered bytes (after a reconnect). Counts what was pending as truncated.
  void reset();

  const ParserStats& stats() const { return stats_; }

 private:
  std::deque<uint8_t> buffer_;
  ParserStats stats_;
};

}  // namespace pmesh::arcos
