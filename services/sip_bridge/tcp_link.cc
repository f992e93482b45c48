#include "services/sip_bridge/tcp_link.h"

#include <charconv>
#include <stdexcept>

#include "idl/posix/fd_io.h"
#include "idl/posix/tcp_socket.h"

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
  fd_ = posix::connect_tcp(endpoint_.host, endpoint_.port, timeout, describe(), error);
  return fd_.valid();
}

void TcpLink::close() {
  fd_.reset();
}

long TcpLink::read_some(std::span<uint8_t> buffer, std::string& error) {
  if (!fd_.valid()) {
    error = describe() + ": not open";
    return -1;
  }
  const posix::IoResult r = posix::read_some(fd_.get(), buffer, posix::ZeroRead::EndOfStream);
  if (r.broken()) {
    error = describe() + ": " + r.error;
    return -1;
  }
  return static_cast<long>(r.bytes);
}

bool TcpLink::write_all(std::span<const uint8_t> bytes, std::string& error) {
  if (!fd_.valid()) {
    error = describe() + ": not open";
    return false;
  }
  const posix::IoResult r = posix::write_fully(fd_.get(), bytes, 500, posix::Channel::Socket);
  if (!r.ok()) error = describe() + ": " + r.error;
  return r.ok();
}

}  // namespace pmesh::sip_bridge
