#include "services/sip_bridge/tcp_link.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

#include "services/sip_bridge/internal/fd_io.h"

namespace pmesh::sip_bridge {

TcpEndpoint parse_tcp_endpoint(const std::string& text) {
  TcpEndpoint e;
  std::string port_text = text;
  const auto colon = text.rfind(':');
  if (colon != std::string::npos) {
    if (colon > 0) e.host = text.substr(0, colon);
    port_text = text.substr(colon + 1);
  }
  unsigned port = 0;
  auto [end, ec] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (ec != std::errc() || end != port_text.data() + port_text.size() || port == 0 ||
      port > 65535) {
    throw std::invalid_argument("--tcp '" + text + "': expected host:port with a port in 1..65535");
  }
  e.port = static_cast<uint16_t>(port);
  return e;
}

TcpLink::TcpLink(TcpEndpoint endpoint) : endpoint_(std::move(endpoint)) {}

TcpLink::~TcpLink() {
  close();
}

std::string TcpLink::describe() const {
  return "tcp " + endpoint_.host + ":" + std::to_string(endpoint_.port);
}

bool TcpLink::open(std::chrono::milliseconds timeout, std::string& error) {
  close();
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(endpoint_.host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr) {
    error = describe() + ": cannot resolve host: " + gai_strerror(rc);
    return false;
  }
  sockaddr_in addr = *reinterpret_cast<sockaddr_in*>(found->ai_addr);
  ::freeaddrinfo(found);
  addr.sin_port = htons(endpoint_.port);

  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    error = describe() + ": socket: " + std::strerror(errno);
    return false;
  }
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    if (errno != EINPROGRESS) {
      error = describe() + ": connect: " + std::strerror(errno);
      ::close(fd);
      return false;
    }
    pollfd p{fd, POLLOUT, 0};
    const int n = ::poll(&p, 1, static_cast<int>(timeout.count()));
    int so_error = 0;
    socklen_t len = sizeof so_error;
    if (n <= 0) {
      error = describe() + ": connect timed out after " + std::to_string(timeout.count()) + " ms";
      ::close(fd);
      return false;
    }
    ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &len);
    if (so_error != 0) {
      error = describe() + ": connect: " + std::strerror(so_error);
      ::close(fd);
      return false;
    }
  }
  // Commands are a few bytes each; Nagle would hold them back for an ACK.
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  fd_ = fd;
  return true;
}

void TcpLink::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

long TcpLink::read_some(std::span<uint8_t> buffer, std::string& error) {
  if (fd_ < 0) {
    error = describe() + ": not open";
    return -1;
  }
  return internal::read_available(fd_, buffer, true, describe(), error);
}

bool TcpLink::write_all(std::span<const uint8_t> bytes, std::string& error) {
  if (fd_ < 0) {
    error = describe() + ": not open";
    return false;
  }
  return internal::write_fully(fd_, bytes, 500, true, describe(), error);
}

}  // namespace pmesh::sip_bridge
