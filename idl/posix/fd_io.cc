#include "idl/posix/fd_io.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace pmesh::posix {
namespace {

// `op` is "read" or "write", for the message.
IoResult from_errno(int error, const char* op) {
  if (error == EAGAIN || error == EWOULDBLOCK) return {IoStatus::WouldBlock, 0, {}};
  const std::string text = std::string(op) + " failed: " + std::strerror(error);
  // ECONNRESET and EPIPE on a socket, EIO on a pty master whose slave closed.
  if (error == ECONNRESET || error == EPIPE || error == EIO) return {IoStatus::HungUp, 0, text};
  return {IoStatus::Failed, 0, text};
}

}  // namespace

IoResult read_some(int fd, std::span<uint8_t> buffer, ZeroRead zero) {
  for (;;) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n > 0) return {IoStatus::Ok, static_cast<std::size_t>(n), {}};
    if (n == 0) {
      if (zero == ZeroRead::NothingYet || buffer.empty()) return {IoStatus::WouldBlock, 0, {}};
      return {IoStatus::HungUp, 0, "closed by the other end"};
    }
    if (errno == EINTR) continue;
    return from_errno(errno, "read");
  }
}

IoResult write_some(int fd, std::span<const uint8_t> bytes, Channel channel) {
  if (bytes.empty()) return {};
  for (;;) {
    const ssize_t n = channel == Channel::Socket
                          ? ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL)
                          : ::write(fd, bytes.data(), bytes.size());
    if (n >= 0) return {IoStatus::Ok, static_cast<std::size_t>(n), {}};
    if (errno == EINTR) continue;
    return from_errno(errno, "write");
  }
}

IoResult write_fully(int fd, std::span<const uint8_t> bytes, int timeout_ms, Channel channel) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  std::size_t done = 0;
  while (done < bytes.size()) {
    IoResult r = write_some(fd, bytes.subspan(done), channel);
    if (r.broken()) {
      r.bytes = done;
      return r;
    }
    if (r.status == IoStatus::Ok && r.bytes > 0) {
      done += r.bytes;
      continue;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        until - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      return {IoStatus::Failed, done, "write timed out (the other end is not reading)"};
    }
    pollfd p{fd, POLLOUT, 0};
    ::poll(&p, 1, static_cast<int>(left.count()));
  }
  return {IoStatus::Ok, done, {}};
}

}  // namespace pmesh::posix
