// TcpLink: the ARCOS link over TCP, as to pioneer-sim or MobileSim (default 127.0.0.1:8101).
#pragma once

#include <cstdint>
#include <string>

#include "idl/posix/unique_fd.h"
#include "services/sip_bridge/byte_link.h"

namespace pmesh::sip_bridge {

struct TcpEndpoint {
  std::string host = "127.0.0.1";
  uint16_t port = 8101;
};

// Parses "host:port" (or ":port", or "port"); throws std::invalid_argument naming the text.
TcpEndpoint parse_tcp_endpoint(const std::string& text);

class TcpLink : public ByteLink {
 public:
  explicit TcpLink(TcpEndpoint endpoint);
  ~TcpLink() override;

  bool open(std::chrono::milliseconds timeout, std::string& error) override;
  void close() override;
  bool is_open() const override { return fd_.valid(); }
  long read_some(std::span<uint8_t> buffer, std::string& error) override;
  bool write_all(std::span<const uint8_t> bytes, std::string& error) override;
  int fd() const override { return fd_.get(); }
  std::string describe() const override;

 private:
  TcpEndpoint endpoint_;
  posix::UniqueFd fd_;
};

}  // namespace pmesh::sip_bridge
