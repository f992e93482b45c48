// The links: TcpLink against a local listening socket, SerialLink through a pseudo-terminal pair
// with a small robot emulator on the master side, the session's handshake over the pty, and the
// serial rate fallback order.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "services/arcos/command.h"
#include "services/arcos/packet.h"
#include "services/arcos/packet_parser.h"
#include "services/arcos/sip.h"
#include "services/sip_bridge/serial_link.h"
#include "services/sip_bridge/session.h"
#include "services/sip_bridge/tcp_link.h"

namespace pmesh::sip_bridge {
namespace {

using std::chrono::milliseconds;

// Reads from a link until `n` bytes arrived or ~5 s passed.
std::vector<uint8_t> read_n(ByteLink& link, std::size_t n) {
  std::vector<uint8_t> out;
  uint8_t buf[256];
  for (int i = 0; i < 500 && out.size() < n; ++i) {
    std::string error;
    const long got = link.read_some(buf, error);
    EXPECT_GE(got, 0) << error;
    if (got < 0) break;
    out.insert(out.end(), buf, buf + got);
    if (got == 0) std::this_thread::sleep_for(milliseconds(10));
  }
  return out;
}

TEST(TcpEndpoint, ParsesHostAndPort) {
  EXPECT_EQ(parse_tcp_endpoint("127.0.0.1:8101").port, 8101);
  EXPECT_EQ(parse_tcp_endpoint("localhost:9000").host, "localhost");
  EXPECT_EQ(parse_tcp_endpoint(":8102").host, "127.0.0.1");
  EXPECT_EQ(parse_tcp_endpoint("8103").port, 8103);
  EXPECT_THROW(parse_tcp_endpoint("127.0.0.1:"), std::invalid_argument);
  EXPECT_THROW(parse_tcp_endpoint("127.0.0.1:70000"), std::invalid_argument);
  EXPECT_THROW(parse_tcp_endpoint("host:80x"), std::invalid_argument);
}

class Listener {
 public:
  Listener() {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    EXPECT_EQ(::listen(fd_, 4), 0);
    socklen_t len = sizeof addr;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
  }
  ~Listener() { ::close(fd_); }
  uint16_t port() const { return port_; }
  int accept() { return ::accept(fd_, nullptr, nullptr); }

 private:
  int fd_ = -1;
  uint16_t port_ = 0;
};

TEST(TcpLink, ConnectsWritesReadsAndSeesThePeerClose) {
  Listener server;
  TcpLink link({"127.0.0.1", server.port()});
  std::string error;
  ASSERT_TRUE(link.open(milliseconds(2000), error)) << error;
  const int peer = server.accept();
  ASSERT_GE(peer, 0);
  const std::vector<uint8_t> hello = {0xFA, 0xFB, 3, 0, 0, 0};
  ASSERT_TRUE(link.write_all(hello, error)) << error;
  uint8_t got[6] = {};
  ASSERT_EQ(::recv(peer, got, sizeof got, MSG_WAITALL), 6);
  EXPECT_EQ(std::vector<uint8_t>(got, got + 6), hello);

  const uint8_t reply[] = {1, 2, 3};
  ASSERT_EQ(::send(peer, reply, 3, 0), 3);
  EXPECT_EQ(read_n(link, 3), std::vector<uint8_t>({1, 2, 3}));
  ::close(peer);
  uint8_t buf[16];
  long n = 0;
  for (int i = 0; i < 500 && n == 0; ++i) {
    n = link.read_some(buf, error);
    if (n == 0) std::this_thread::sleep_for(milliseconds(10));
  }
  EXPECT_EQ(n, -1);
  EXPECT_NE(error.find("closed by the other end"), std::string::npos) << error;
  EXPECT_NE(error.find("tcp 127.0.0.1:"), std::string::npos) << error;
}

TEST(TcpLink, RefusedConnectionIsAnErrorNamingTheAddress) {
  uint16_t port = 0;
  {
    Listener gone;  // a port that was just free
    port = gone.port();
  }
  TcpLink link({"127.0.0.1", port});
  std::string error;
  EXPECT_FALSE(link.open(milliseconds(1000), error));
  EXPECT_NE(error.find("127.0.0.1:" + std::to_string(port)), std::string::npos) << error;
  EXPECT_FALSE(link.is_open());
  EXPECT_FALSE(link.write_all(std::vector<uint8_t>{1}, error));
}

// A pseudo-terminal pair whose master side plays a robot: it answers the sync and, once open,
// sends a SIP every 20 ms until CLOSE. The client opens the slave like a serial port.
class PtyRobot {
 public:
  PtyRobot() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    EXPECT_GE(master_, 0);
    EXPECT_EQ(::grantpt(master_), 0);
    EXPECT_EQ(::unlockpt(master_), 0);
    slave_ = ::ptsname(master_);
    // Hold the slave open so that the master never sees a hang-up between client sessions.
    hold_ = ::open(slave_.c_str(), O_RDWR | O_NOCTTY);
    termios tio{};
    ::tcgetattr(hold_, &tio);
    ::cfmakeraw(&tio);
    ::tcsetattr(hold_, TCSANOW, &tio);
    thread_ = std::thread([this] { run(); });
  }
  ~PtyRobot() {
    stop_ = true;
    thread_.join();
    ::close(hold_);
    ::close(master_);
  }
  const std::string& slave() const { return slave_; }
  std::atomic<int> closes{0};
  std::atomic<int> vel2s{0};

 private:
  void send(const std::vector<uint8_t>& payload) {
    const auto packet = arcos::frame_packet(payload);
    [[maybe_unused]] auto n = ::write(master_, packet.data(), packet.size());
  }
  void run() {
    arcos::PacketParser parser;
    bool open = false;
    auto last_sip = std::chrono::steady_clock::now();
    while (!stop_) {
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, 5) > 0 && (p.revents & POLLIN)) {
        uint8_t buf[256];
        const ssize_t n = ::read(master_, buf, sizeof buf);
        if (n > 0) parser.feed(std::span<const uint8_t>(buf, static_cast<std::size_t>(n)));
      }
      while (auto payload = parser.next()) {
        const auto cmd = arcos::parse_command(*payload);
        if (!cmd) continue;
        if (!open) {
          if (cmd->number == 0 || cmd->number == 1) send({cmd->number});
          if (cmd->number == 2) send(arcos::sync2_reply_payload("pty-robot", "Pioneer", "p3at"));
          if (cmd->number == 1 && sync2_done_) open = true;
          if (cmd->number == 2) sync2_done_ = true;
        } else if (cmd->number == static_cast<uint8_t>(arcos::Cmd::Close)) {
          open = false;
          sync2_done_ = false;
          ++closes;
        } else if (cmd->number == static_cast<uint8_t>(arcos::Cmd::Vel2)) {
          ++vel2s;
        }
      }
      const auto now = std::chrono::steady_clock::now();
      if (open && now - last_sip > milliseconds(20)) {
        arcos::StandardSip sip;
        sip.sonars = {{3, 1234}};
        send(arcos::encode_sip(sip));
        last_sip = now;
      }
    }
  }

  int master_ = -1;
  int hold_ = -1;
  std::string slave_;
  bool sync2_done_ = false;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

TEST(SerialLink, RejectsUnsupportedRatesAndCyclesThroughTheUsualOnes) {
  EXPECT_THROW(SerialLink("/dev/null", 4800), std::invalid_argument);
  SerialLink link("/dev/null", 38400);
  std::vector<int> rates = {link.baud()};
  while (link.try_next_setting())
    rates.push_back(link.baud());
  EXPECT_EQ(rates, (std::vector<int>{38400, 9600, 19200, 57600, 115200}));
  EXPECT_EQ(link.baud(), 38400);  // back to the configured rate for the next round
}

TEST(SerialLink, NotATerminalIsAnErrorNamingTheDevice) {
  SerialLink link("/dev/null", 9600);
  std::string error;
  EXPECT_FALSE(link.open(milliseconds(100), error));
  EXPECT_NE(error.find("/dev/null"), std::string::npos) << error;
  SerialLink missing("/nonexistent/ttyS9", 9600);
  EXPECT_FALSE(missing.open(milliseconds(100), error));
  EXPECT_NE(error.find("/nonexistent/ttyS9"), std::string::npos) << error;
}

TEST(SerialLink, SessionSyncsOverAPseudoTerminalAndClosesCleanly) {
  PtyRobot robot;
  SerialLink link(robot.slave(), 115200);
  int sips = 0;
  Session::Listener listener;
  listener.sip = [&](const arcos::StandardSip& sip, Session::Clock::time_point) {
    ++sips;
    EXPECT_EQ(sip.sonars.size(), 1u);
  };
  Session session(link, SessionConfig{}, listener);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (sips < 5 && std::chrono::steady_clock::now() < until) {
    session.tick(std::chrono::steady_clock::now());
    std::this_thread::sleep_for(milliseconds(2));
  }
  EXPECT_GE(sips, 5);
  EXPECT_EQ(session.state(), SessionState::Connected);
  ASSERT_TRUE(session.identity());
  EXPECT_EQ(session.identity()->name, "pty-robot");
  EXPECT_NE(link.describe().find("@ 115200"), std::string::npos);
  const auto stop = arcos::command_payload(arcos::Cmd::Vel2, 0);
  EXPECT_TRUE(session.send(stop, std::chrono::steady_clock::now()));
  session.close();
  for (int i = 0; i < 500 && robot.closes == 0; ++i)
    std::this_thread::sleep_for(milliseconds(10));
  EXPECT_EQ(robot.closes, 1);
  EXPECT_EQ(robot.vel2s, 1);
}

}  // namespace
}  // namespace pmesh::sip_bridge
