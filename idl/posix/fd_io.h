// Non-blocking reads and writes on a descriptor, with one result type for every caller: the
// bridge's TCP and serial links and the simulator's ARCOS server.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace pmesh::posix {

enum class IoStatus {
  Ok,          // bytes moved (possibly 0 for an empty write)
  WouldBlock,  // nothing now; try again when poll says so
  HungUp,      // the other end went away (EOF, ECONNRESET, EPIPE, EIO on a pty master)
  Failed,      // any other error
};

struct IoResult {
  IoStatus status = IoStatus::Ok;
  std::size_t bytes = 0;  // moved by this call
  std::string error;  // why, for HungUp and Failed: "closed by the other end", "read failed: ..."

  bool ok() const { return status == IoStatus::Ok; }
  bool broken() const { return status == IoStatus::HungUp || status == IoStatus::Failed; }
};

// What a read of 0 bytes means: end of stream on sockets and pty masters; "nothing yet" on a raw
// terminal opened with VMIN = 0, VTIME = 0.
enum class ZeroRead { EndOfStream, NothingYet };

// What to write with: send(MSG_NOSIGNAL) on sockets, so a peer that went away is an error and not
// a SIGPIPE; write() on anything else.
enum class Channel { Socket, Other };

// One read() into `buffer` (retried on EINTR).
IoResult read_some(int fd, std::span<uint8_t> buffer, ZeroRead zero);

// One write of as much of `bytes` as goes now.
IoResult write_some(int fd, std::span<const uint8_t> bytes, Channel channel);

// Writes everything, waiting for writability up to `timeout_ms` in all; Failed with "write
// timed out" when the other end is not reading.
IoResult write_fully(int fd, std::span<const uint8_t> bytes, int timeout_ms, Channel channel);

}  // namespace pmesh::posix
