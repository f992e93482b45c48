// The few POSIX pieces the ARCOS server needs: an owned file descriptor, a non-blocking TCP
// listener, a non-blocking raw pseudo-terminal, and reads and writes that report hang-ups.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace pmesh::sim::internal {

class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  ~UniqueFd() { reset(); }
  UniqueFd(UniqueFd&& o) noexcept : fd_(o.release()) {}
  UniqueFd& operator=(UniqueFd&& o) noexcept {
    if (this != &o) reset(o.release());
    return *this;
  }
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  void reset(int fd = -1);

 private:
  int fd_ = -1;
};

// Binds and listens (SO_REUSEADDR, non-blocking); throws std::runtime_error naming the address.
UniqueFd open_listener(const std::string& address, uint16_t port);
uint16_t bound_port(int fd);
// A pending connection, non-blocking, or an invalid fd when there is none.
UniqueFd accept_client(int listener);
// "127.0.0.1:50123" for a connected socket, "?" when unknown.
std::string peer_name(int fd);

struct Pty {
  UniqueFd master;
  std::string slave_path;
};
// A pty master (non-blocking, raw), its slave symlinked at `link` when not empty; throws
// std::runtime_error naming what failed.
Pty open_pty(const std::string& link);

enum class IoStatus { Ok, WouldBlock, HungUp };
// Appends what is available (at most `max` bytes) to `out`.
IoStatus read_some(int fd, std::vector<uint8_t>& out, std::size_t max = 4096);
// Writes as much of `bytes` as goes now; `written` says how much.
IoStatus write_some(int fd, std::span<const uint8_t> bytes, std::size_t& written, bool socket);

}  // namespace pmesh::sim::internal
