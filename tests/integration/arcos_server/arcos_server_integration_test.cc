// pioneer-sim as an ARCOS robot: start the real simulator, connect with the test's own client,
// sync, drive with VEL and watch the SIPs. Simulated time runs at twice real time, so the 2 s
// watchdog is 1 s of wall time and the client keeps it fed without effort.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "services/arcos/command.h"
#include "services/arcos/packet.h"
#include "services/arcos/sip.h"
#include "test_client.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh::sim {
namespace {

using namespace std::chrono_literals;
using arcos::Cmd;
using arcos::command_payload;
using pmesh::testing::ChildProcess;
using testing::TestClient;
using Bytes = std::vector<uint8_t>;

bool is_sip(const Bytes& p) {
  return !p.empty() && (p[0] == 0x32 || p[0] == 0x33);
}

class PioneerSimArcos : public ::testing::Test {
 protected:
  // Starts the simulator on a free port (it prints the one it took) in the empty room.
  void start(const std::string& robot, std::vector<std::string> extra = {}) {
    std::vector<std::string> argv{pmesh::testing::program("pioneer-sim"),
                                  "--headless",
                                  "--speed",
                                  "2",
                                  "--port",
                                  "0",
                                  "--world",
                                  std::string(PMESH_SOURCE_DIR) + "/sim_ode/worlds/empty_room.yaml",
                                  "--domain",
                                  std::to_string(pmesh::testing::test_domain()),
                                  "--robot",
                                  robot};
    argv.insert(argv.end(), extra.begin(), extra.end());
    sim_ = std::make_unique<ChildProcess>(argv);
    const std::string ready = "pioneer-sim ready: arcos 127.0.0.1:";
    ASSERT_TRUE(sim_->wait_for_output(ready, 60s)) << "stdout:\n"
                                                   << sim_->stdout_text() << "\nstderr:\n"
                                                   << sim_->stderr_text();
    const std::string out = sim_->stdout_text();
    port_ = static_cast<uint16_t>(std::stoi(out.substr(out.find(ready) + ready.size())));
    ASSERT_NE(port_, 0);
  }

  // Reads from the client until `done` (or a generous wall-clock guard runs out); `tick` runs
  // every 100 ms of wall time, e.g. to keep sending a command.
  bool until(TestClient& c, const std::function<bool()>& done,
             const std::function<void()>& tick = nullptr, std::chrono::seconds guard = 60s) {
    const auto deadline = std::chrono::steady_clock::now() + guard;
    auto next_tick = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() < deadline) {
      if (tick && std::chrono::steady_clock::now() >= next_tick) {
        tick();
        next_tick += 100ms;
      }
      c.pump();
      if (done()) return true;
      if (c.eof) return false;
      std::this_thread::sleep_for(5ms);
    }
    return false;
  }

  std::optional<Bytes> await(TestClient& c, const std::function<bool(const Bytes&)>& pred) {
    std::optional<Bytes> found;
    std::size_t seen = c.received.size();
    until(c, [&] {
      for (; seen < c.received.size(); ++seen) {
        if (pred(c.received[seen])) {
          found = c.received[seen];
          return true;
        }
      }
      return false;
    });
    return found;
  }

  void handshake(TestClient& c, const std::string& robot) {
    c.send(command_payload(arcos::kSync0));
    auto r0 = await(c, [](const Bytes& p) { return p == Bytes{0x00}; });
    ASSERT_TRUE(r0) << "no SYNC0 echo";
    c.send(command_payload(arcos::kSync1));
    ASSERT_TRUE(await(c, [](const Bytes& p) { return p == Bytes{0x01}; })) << "no SYNC1 echo";
    c.send(command_payload(arcos::kSync2));
    auto r2 = await(c, [](const Bytes& p) { return !p.empty() && p[0] == 0x02; });
    ASSERT_TRUE(r2) << "no SYNC2 reply";
    auto id = arcos::parse_sync2_reply(*r2);
    ASSERT_TRUE(id);
    EXPECT_EQ(id->name, robot);
    EXPECT_EQ(id->type, "Pioneer");
    EXPECT_EQ(id->subtype, "p3at");
    c.send(command_payload(Cmd::Open, 1));
    ASSERT_TRUE(await(c, is_sip)) << "no SIP after OPEN";
    c.send(command_payload(Cmd::Enable, 1));
    c.send(command_payload(Cmd::Sonar, 1));
  }

  // The mean wheel speed of the last `n` SIPs, once there are that many since `from`.
  static std::optional<double> mean_speed(const TestClient& c, std::size_t from, std::size_t n) {
    std::vector<arcos::StandardSip> sips;
    for (std::size_t i = from; i < c.received.size(); ++i) {
      if (!is_sip(c.received[i])) continue;
      if (auto s = arcos::decode_sip(c.received[i])) sips.push_back(*s);
    }
    if (sips.size() < n) return std::nullopt;
    double sum = 0;
    for (std::size_t i = sips.size() - n; i < sips.size(); ++i)
      sum += (sips[i].left_vel + sips[i].right_vel) / 2.0;
    return sum / static_cast<double>(n);
  }

  // Drives with VEL `mm_s` (sent every 100 ms wall) until the last five SIPs average within 5%.
  bool settles_at(TestClient& c, int mm_s) {
    const std::size_t from = c.received.size();
    return until(
        c,
        [&] {
          auto v = mean_speed(c, from, 5);
          return v && std::abs(*v - mm_s) <= 0.05 * mm_s;
        },
        [&] { c.send(command_payload(Cmd::Vel, mm_s)); });
  }

  std::unique_ptr<ChildProcess> sim_;
  uint16_t port_ = 0;
};

TEST_F(PioneerSimArcos, HandshakeVelocityAndWatchdog) {
  const std::string robot = "arcos-it-drive";
  ASSERT_NO_FATAL_FAILURE(start(robot));
  TestClient c = TestClient::tcp(port_);
  ASSERT_NO_FATAL_FAILURE(handshake(c, robot));

  const std::size_t before_drive = c.received.size();
  ASSERT_TRUE(settles_at(c, 300)) << "wheel speeds never settled near 300 mm/s; last: "
                                  << mean_speed(c, 0, 1).value_or(-1);
  // Odometry went forward: x grew (15-bit counts, so the difference is taken modulo 2^15).
  std::optional<arcos::StandardSip> first, latest;
  for (std::size_t i = before_drive; i < c.received.size(); ++i) {
    if (!is_sip(c.received[i])) continue;
    auto s = arcos::decode_sip(c.received[i]);
    ASSERT_TRUE(s);
    if (!first) first = s;
    latest = s;
  }
  ASSERT_TRUE(first && latest);
  const int forward = (latest->x - first->x) & 0x7FFF;
  EXPECT_GT(forward, 0);
  EXPECT_LT(forward, 0x4000);
  // Now silence: the watchdog (2 simulated seconds) must stop the robot while SIPs go on.
  const std::size_t from = c.received.size();
  ASSERT_TRUE(until(c, [&] {
    auto v = mean_speed(c, from, 3);
    return v && std::abs(*v) < 5.0;
  })) << "the robot did not stop after commands stopped";
  auto last = arcos::decode_sip(c.received.back());
  ASSERT_TRUE(last);
  EXPECT_FALSE(c.eof);
}

TEST_F(PioneerSimArcos, GarbageIsSurvivedAndTheNextClientConnects) {
  const std::string robot = "arcos-it-garbage";
  ASSERT_NO_FATAL_FAILURE(start(robot));
  {
    TestClient c = TestClient::tcp(port_);
    ASSERT_NO_FATAL_FAILURE(handshake(c, robot));
    c.send_raw({0x00, 0x13, 0x37, 0xFF, 0xFA, 0x00});  // garbage
    Bytes bad = arcos::frame_packet(command_payload(Cmd::Vel, 500));
    bad.back() ^= 0x5A;
    c.send_raw(bad);  // bad checksum: must not drive at 500
    const Bytes vel = arcos::frame_packet(command_payload(Cmd::Vel, 200));
    c.send_raw(Bytes(vel.begin(), vel.begin() + 5));  // cut short by the next packet
    ASSERT_TRUE(settles_at(c, 200)) << "the session did not recover from bad input";
  }  // disconnect: the simulator stops the robot and waits for the next client
  TestClient next = TestClient::tcp(port_);
  ASSERT_NO_FATAL_FAILURE(handshake(next, robot));
  const std::size_t from = next.received.size();
  ASSERT_TRUE(until(
      next,
      [&] {
        auto v = mean_speed(next, from, 3);
        return v && std::abs(*v) < 5.0;
      },
      [&] { next.send(command_payload(Cmd::Pulse)); }))
      << "the robot kept driving after its client left";
  EXPECT_TRUE(sim_->running());
}

TEST_F(PioneerSimArcos, SerialSessionOverAPty) {
  const std::string robot = "arcos-it-pty";
  const std::string link = pmesh::testing::temp_dir("arcos_it_pty") + "/robot.tty";
  ASSERT_NO_FATAL_FAILURE(start(robot, {"--pty", link}));
  TestClient s = TestClient::serial(link);
  ASSERT_NO_FATAL_FAILURE(handshake(s, robot));
  ASSERT_TRUE(settles_at(s, 250)) << "no drive over the pty";
  s.send(command_payload(Cmd::Close, 1));
}

}  // namespace
}  // namespace pmesh::sim
