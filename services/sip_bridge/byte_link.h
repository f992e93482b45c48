// ByteLink: a byte stream to the robot's microcontroller (a TCP socket to a simulator, a serial
// port to a real robot). Non-blocking once open: the session reads what is there and writes
// whole packets; the event loop waits on fd(). Implementations never throw on I/O errors; they
// report them, naming the link.
#pragma once

#include <chrono>
#include <cstdint>
#include <span>
#include <string>

namespace pmesh::sip_bridge {

class ByteLink {
 public:
  virtual ~ByteLink() = default;

  // Opens the link, waiting at most `timeout`; false with `error` set when it failed.
  virtual bool open(std::chrono::milliseconds timeout, std::string& error) = 0;
  virtual void close() = 0;
  virtual bool is_open() const = 0;

  // Reads what is available now into `buffer` without blocking. Returns the number of bytes
  // (0: nothing yet), or -1 when the link failed or was closed by the other end (`error` says).
  virtual long read_some(std::span<uint8_t> buffer, std::string& error) = 0;

  // Writes all of `bytes` (waiting briefly if the link is momentarily full); false on failure.
  virtual bool write_all(std::span<const uint8_t> bytes, std::string& error) = 0;

  // The descriptor to wait on for input, -1 when closed.
  virtual int fd() const = 0;

  // For log lines: "tcp 127.0.0.1:8101", "serial /dev/ttyS0 @ 9600".
  virtual std::string describe() const = 0;

  // A robot that did not answer the sync may be listening at another rate: a serial link moves
  // on to the next usual baud rate and returns true; false when there is nothing else to try
  // (then the next call starts again from the configured rate).
  virtual bool try_next_setting() { return false; }
};

}  // namespace pmesh::sip_bridge
