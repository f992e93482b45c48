#include "services/sip_bridge/internal/fd_io.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace pmesh::sip_bridge::internal {

long read_available(int fd, std::span<uint8_t> buffer, bool zero_is_eof, const std::string& what,
                    std::string& error) {
  for (;;) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n > 0) return static_cast<long>(n);
    if (n == 0 && !zero_is_eof) return 0;
    if (n == 0) {
      error = what + ": closed by the other end";
      return -1;
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return 0;
    error = what + ": read failed: " + std::strerror(errno);
    return -1;
  }
}

bool write_fully(int fd, std::span<const uint8_t> bytes, int timeout_ms, bool is_socket,
                 const std::string& what, std::string& error) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = is_socket ? ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL)
                                : ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
      error = what + ": write failed: " + std::strerror(errno);
      return false;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        until - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      error = what + ": write timed out (the other end is not reading)";
      return false;
    }
    pollfd p{fd, POLLOUT, 0};
    ::poll(&p, 1, static_cast<int>(left.count()));
  }
  return true;
}

}  // namespace pmesh::sip_bridge::internal
