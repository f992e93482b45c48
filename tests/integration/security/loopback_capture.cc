#include "tests/integration/security/loopback_capture.h"

#include <arpa/inet.h>
#include <linux/if_ether.h>
#include <linux/if_packet.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

namespace pmesh::testing {

LoopbackCapture::LoopbackCapture(std::string marker) : marker_(std::move(marker)) {
  fd_ = ::socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
  if (fd_ < 0) {
    error_ = std::string("raw AF_PACKET socket: ") + std::strerror(errno) +
             " (capturing loopback traffic needs root or CAP_NET_RAW)";
    return;
  }
  const unsigned index = if_nametoindex("lo");
  sockaddr_ll addr{};
  addr.sll_family = AF_PACKET;
  addr.sll_protocol = htons(ETH_P_ALL);
  addr.sll_ifindex = static_cast<int>(index);
  if (index == 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    error_ = std::string("binding the capture socket to lo: ") + std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    return;
  }
  // A large buffer: camera frames of other tests may share the interface.
  const int size = 8 << 20;
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &size, sizeof size);
  thread_ = std::thread([this] { run(); });
}

LoopbackCapture::~LoopbackCapture() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (fd_ >= 0) ::close(fd_);
}

void LoopbackCapture::run() {
  std::vector<char> buffer(1 << 16);
  while (!stop_) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT);
    if (n <= 0) continue;
    ++packets_;
    const auto end = buffer.begin() + n;
    if (std::search(buffer.begin(), end, marker_.begin(), marker_.end()) != end) ++hits_;
  }
}

}  // namespace pmesh::testing
