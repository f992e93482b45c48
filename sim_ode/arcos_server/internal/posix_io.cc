#include "sim_ode/arcos_server/internal/posix_io.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace pmesh::sim::internal {

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what + ": " + std::strerror(errno));
}

void set_nonblocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL, 0);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0) fail("fcntl(O_NONBLOCK)");
}

}  // namespace

void UniqueFd::reset(int fd) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
}

UniqueFd open_listener(const std::string& address, uint16_t port) {
  const std::string where = "ARCOS server on " + address + ":" + std::to_string(port);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(port);
  if (::inet_pton(AF_INET, address.c_str(), &sa.sin_addr) != 1) {
    throw std::runtime_error(where + ": not an IPv4 address");
  }
  UniqueFd fd(::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (!fd.valid()) fail(where + ": socket");
  const int one = 1;
  if (::setsockopt(fd.get(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) < 0) {
    fail(where + ": SO_REUSEADDR");
  }
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&sa), sizeof sa) < 0)
    fail(where + ": bind");
  if (::listen(fd.get(), 4) < 0) fail(where + ": listen");
  return fd;
}

uint16_t bound_port(int fd) {
  sockaddr_in sa{};
  socklen_t len = sizeof sa;
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len) < 0) return 0;
  return ntohs(sa.sin_port);
}

UniqueFd accept_client(int listener) {
  const int fd = ::accept4(listener, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
  if (fd < 0) return UniqueFd();
  const int one = 1;
  // Small packets every 100 ms: send them now rather than coalescing.
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return UniqueFd(fd);
}

std::string peer_name(int fd) {
  sockaddr_in addr{};
  socklen_t len = sizeof addr;
  if (::getpeername(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0 ||
      addr.sin_family != AF_INET)
    return "?";
  char host[INET_ADDRSTRLEN] = "?";
  ::inet_ntop(AF_INET, &addr.sin_addr, host, sizeof host);
  return std::string(host) + ":" + std::to_string(ntohs(addr.sin_port));
}

Pty open_pty(const std::string& link) {
  Pty pty;
  pty.master = UniqueFd(::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC));
  if (!pty.master.valid()) fail("ARCOS server pty: posix_openpt");
  if (::grantpt(pty.master.get()) < 0) fail("ARCOS server pty: grantpt");
  if (::unlockpt(pty.master.get()) < 0) fail("ARCOS server pty: unlockpt");
  char name[128];
  if (::ptsname_r(pty.master.get(), name, sizeof name) != 0) fail("ARCOS server pty: ptsname");
  pty.slave_path = name;
  // Raw on the line discipline both ends share: no echo, no line editing, no CR/LF mangling.
  termios tio{};
  if (::tcgetattr(pty.master.get(), &tio) < 0) fail("ARCOS server pty: tcgetattr");
  ::cfmakeraw(&tio);
  if (::tcsetattr(pty.master.get(), TCSANOW, &tio) < 0) fail("ARCOS server pty: tcsetattr");
  set_nonblocking(pty.master.get());
  if (!link.empty()) {
    ::unlink(link.c_str());  // a stale link from an earlier run
    if (::symlink(name, link.c_str()) < 0)
      fail("ARCOS server pty: symlink " + link + " -> " + name);
  }
  return pty;
}

IoStatus read_some(int fd, std::vector<uint8_t>& out, std::size_t max) {
  uint8_t buf[4096];
  const ssize_t n = ::read(fd, buf, std::min(max, sizeof buf));
  if (n > 0) {
    out.insert(out.end(), buf, buf + n);
    return IoStatus::Ok;
  }
  if (n == 0) return IoStatus::HungUp;
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return IoStatus::WouldBlock;
  return IoStatus::HungUp;  // ECONNRESET on a socket, EIO on a pty master whose peer closed
}

IoStatus write_some(int fd, std::span<const uint8_t> bytes, std::size_t& written, bool socket) {
  written = 0;
  if (bytes.empty()) return IoStatus::Ok;
  const ssize_t n = socket ? ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL)
                           : ::write(fd, bytes.data(), bytes.size());
  if (n >= 0) {
    written = static_cast<std::size_t>(n);
    return IoStatus::Ok;
  }
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return IoStatus::WouldBlock;
  return IoStatus::HungUp;
}

}  // namespace pmesh::sim::internal
