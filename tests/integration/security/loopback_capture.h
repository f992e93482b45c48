// LoopbackCapture: watches every packet on the loopback interface (a raw AF_PACKET socket, which
// needs CAP_NET_RAW) for a marker string, to tell whether a sample crossed the wire in plain
// text. Only counts; keeps no packets.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <thread>

namespace pmesh::testing {

class LoopbackCapture {
 public:
  // Starts capturing; on failure (no permission, no lo) error() says why and nothing is seen.
  explicit LoopbackCapture(std::string marker);
  ~LoopbackCapture();
  LoopbackCapture(const LoopbackCapture&) = delete;
  LoopbackCapture& operator=(const LoopbackCapture&) = delete;

  const std::optional<std::string>& error() const { return error_; }
  // Packets seen so far, and how many of them held the marker.
  uint64_t packets() const { return packets_.load(); }
  uint64_t packets_with_marker() const { return hits_.load(); }

 private:
  void run();

  std::string marker_;
  std::optional<std::string> error_;
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> packets_{0};
  std::atomic<uint64_t> hits_{0};
  std::thread thread_;
};

}  // namespace pmesh::testing
