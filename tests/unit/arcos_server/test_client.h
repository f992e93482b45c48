// A small ARCOS client for the server's tests (not the bridge): a non-blocking TCP connection
// or a pty slave, framing what it sends, parsing what comes back.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "services/arcos/packet_parser.h"

namespace pmesh::sim::testing {

class TestClient {
 public:
  static TestClient tcp(uint16_t port);               // connects to 127.0.0.1:port
  static TestClient serial(const std::string& path);  // opens a pty slave, raw
  TestClient(TestClient&& o) noexcept;
  TestClient& operator=(TestClient&&) = delete;
  ~TestClient();

  void send(const std::vector<uint8_t>& payload);  // frames it
  void send_raw(const std::vector<uint8_t>& bytes);
  // Reads what has arrived; false once the server closed the connection.
  bool pump();
  void close();

  std::vector<std::vector<uint8_t>> received;  // payloads, in order
  bool eof = false;

 private:
  explicit TestClient(int fd) : fd_(fd) {}
  int fd_ = -1;
  arcos::PacketParser parser_;
};

}  // namespace pmesh::sim::testing
