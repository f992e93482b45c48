// The ARCOS server over real loopback TCP (and a pty) with a fake robot and the test's own
// client. Simulated time is the test's: it only moves when the test says so.
#include "sim_ode/arcos_server/arcos_server.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <random>
#include <stdexcept>
#include <thread>

#include "fake_robot_port.h"
#include "services/arcos/command.h"
#include "services/arcos/packet.h"
#include "services/arcos/sip.h"
#include "test_client.h"

namespace pmesh::sim {
namespace {

using namespace std::chrono_literals;
using arcos::Cmd;
using arcos::command_payload;
using testing::FakeRobotPort;
using testing::TestClient;
using Bytes = std::vector<uint8_t>;

bool is_sip(const Bytes& p) {
  return !p.empty() && (p[0] == 0x32 || p[0] == 0x33);
}

class ArcosServerTest : public ::testing::Test {
 protected:
  ArcosServerTest() { config_.port = 0; }

  void start() { server_ = std::make_unique<ArcosServer>(config_, robot_); }

  // Polls the server (simulated time fixed) and the clients until `done`; a wall-clock guard
  // only against hanging, never a pass criterion.
  bool until(const std::function<bool()>& done, std::vector<TestClient*> clients = {}) {
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (std::chrono::steady_clock::now() < deadline) {
      server_->poll(now_);
      for (TestClient* c : clients)
        c->pump();
      if (done()) return true;
      std::this_thread::sleep_for(1ms);
    }
    return false;
  }

  // Advances simulated time in steps, polling at each.
  void advance(std::chrono::nanoseconds by, std::chrono::nanoseconds step = 10ms) {
    const auto end = now_ + by;
    while (now_ < end) {
      now_ += step;
      server_->poll(now_);
    }
  }

  // Waits for the next payload after index `from` that satisfies `pred`.
  std::optional<Bytes> reply(TestClient& c, std::size_t from,
                             const std::function<bool(const Bytes&)>& pred) {
    std::optional<Bytes> found;
    until(
        [&] {
          for (std::size_t i = from; i < c.received.size(); ++i) {
            if (pred(c.received[i])) {
              found = c.received[i];
              return true;
            }
          }
          return false;
        },
        {&c});
    return found;
  }

  // SYNC0, SYNC1, SYNC2, checking each answer, then OPEN and the first SIP.
  void handshake(TestClient& c) {
    std::size_t from = c.received.size();
    c.send(command_payload(arcos::kSync0));
    auto r0 = reply(c, from, [](const Bytes& p) { return !is_sip(p); });
    ASSERT_TRUE(r0);
    EXPECT_EQ(*r0, Bytes{0x00});
    from = c.received.size();
    c.send(command_payload(arcos::kSync1));
    auto r1 = reply(c, from, [](const Bytes& p) { return !is_sip(p); });
    ASSERT_TRUE(r1);
    EXPECT_EQ(*r1, Bytes{0x01});
    from = c.received.size();
    c.send(command_payload(arcos::kSync2));
    auto r2 = reply(c, from, [](const Bytes& p) { return !is_sip(p); });
    ASSERT_TRUE(r2);
    auto id = arcos::parse_sync2_reply(*r2);
    ASSERT_TRUE(id);
    EXPECT_EQ(id->name, config_.robot_name);
    EXPECT_EQ(id->type, "Pioneer");
    EXPECT_EQ(id->subtype, "p3at");
    from = c.received.size();
    c.send(command_payload(Cmd::Open, 1));  // as ARIA sends it: comInt(OPEN, 1)
    ASSERT_TRUE(reply(c, from, is_sip));
    EXPECT_TRUE(server_->client_open());
  }

  std::size_t sip_count(const TestClient& c) const {
    return static_cast<std::size_t>(std::count_if(c.received.begin(), c.received.end(), is_sip));
  }

  ArcosServerConfig config_;
  FakeRobotPort robot_;
  std::unique_ptr<ArcosServer> server_;
  std::chrono::nanoseconds now_{1s};
};

TEST_F(ArcosServerTest, BindsAnEphemeralPortOnLoopback) {
  start();
  EXPECT_NE(server_->port(), 0);
  EXPECT_TRUE(server_->pty_path().empty());
  EXPECT_FALSE(server_->client_open());
}

TEST_F(ArcosServerTest, BindFailureNamesTheAddress) {
  start();
  ArcosServerConfig taken = config_;
  taken.port = server_->port();
  try {
    ArcosServer second(taken, robot_);
    FAIL() << "a second server bound the same port";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(taken.port)),
              std::string::npos)
        << e.what();
  }
  ArcosServerConfig bad = config_;
  bad.bind_address = "not-an-address";
  EXPECT_THROW(ArcosServer(bad, robot_), std::runtime_error);
  ArcosServerConfig no_period = config_;
  no_period.sip_period = std::chrono::nanoseconds(0);
  EXPECT_THROW(ArcosServer(no_period, robot_), std::invalid_argument);
}

TEST_F(ArcosServerTest, Handshake) {
  config_.robot_name = "handshake-robot";
  start();
  TestClient c = TestClient::tcp(server_->port());
  handshake(c);
  EXPECT_EQ(server_->stats().connections, 1u);
  EXPECT_EQ(
      server_->stats().bad_checksums + server_->stats().truncated + server_->stats().bad_lengths,
      0u);
}

TEST_F(ArcosServerTest, OutOfOrderSyncStartsAgain) {
  start();
  TestClient c = TestClient::tcp(server_->port());
  // SYNC1 and SYNC2 without SYNC0 get no answer.
  c.send(command_payload(arcos::kSync2));
  c.send(command_payload(arcos::kSync1));
  until([&] { return server_->stats().commands == 2; }, {&c});
  server_->poll(now_);
  c.pump();
  EXPECT_TRUE(c.received.empty());
  handshake(c);
}

TEST_F(ArcosServerTest, CommandsReachTheRobotWithTheirValues) {
  start();
  TestClient c = TestClient::tcp(server_->port());
  handshake(c);
  c.send(command_payload(Cmd::Enable, 1));
  c.send(command_payload(Cmd::Sonar, 1));
  c.send(command_payload(Cmd::SetO));
  c.send(command_payload(Cmd::Vel, 300));
  c.send(command_payload(Cmd::RVel, -15));
  c.send(command_payload(Cmd::Vel2, arcos::vel2_argument(15, -10)));  // 300 and -200 mm/s
  c.send(command_payload(Cmd::SetA, 300));
  c.send(command_payload(Cmd::SetA, -500));
  c.send(command_payload(Cmd::SetV, 700));
  c.send(command_payload(Cmd::SetRv, 100));
  c.send(command_payload(Cmd::SetRa, 50));
  c.send(command_payload(Cmd::Stop));
  ASSERT_TRUE(until([&] { return robot_.has("stop"); }, {&c}));
  EXPECT_TRUE(robot_.motors);
  EXPECT_TRUE(robot_.sonar);
  EXPECT_EQ(robot_.odometry_resets, 1);
  EXPECT_EQ(robot_.vel, 300);
  EXPECT_EQ(robot_.rvel, -15);
  EXPECT_EQ(robot_.left, 300);
  EXPECT_EQ(robot_.right, -200);
  EXPECT_EQ(robot_.trans_accel, (std::vector<double>{300, -500}));
  EXPECT_EQ(robot_.max_vel, 700);
  EXPECT_EQ(robot_.max_rvel, 100);
  EXPECT_EQ(robot_.rot_accel, 50);
  // A negative left wheel makes a negative VEL2 argument (ARIA's packing).
  c.send(command_payload(Cmd::Vel2, arcos::vel2_argument(-5, 7)));
  ASSERT_TRUE(until([&] { return robot_.left == -100; }, {&c}));
  EXPECT_EQ(robot_.right, 140);
  c.send(command_payload(Cmd::Enable, 0));
  ASSERT_TRUE(until([&] { return !robot_.motors; }, {&c}));
}

TEST_F(ArcosServerTest, PositionCommandsReachTheRobot) {
  start();
  TestClient c = TestClient::tcp(server_->port());
  handshake(c);
  c.send(command_payload(Cmd::Head, 90));
  c.send(command_payload(Cmd::DHead, -45));
  c.send(command_payload(Cmd::Move, -1200));
  c.send(command_payload(Cmd::EStop));
  c.send(command_payload(Cmd::Rotate, 12));  // ROTATE is RVEL's twin
  ASSERT_TRUE(until([&] { return robot_.rvel.has_value(); }, {&c}));
  EXPECT_EQ(robot_.heading, 90);
  EXPECT_EQ(robot_.turn, -45);
  EXPECT_EQ(robot_.move, -1200);
  EXPECT_EQ(robot_.rvel, 12);
  EXPECT_TRUE(robot_.has("estop"));
  EXPECT_EQ(server_->stats().unknown_commands, 0u);
}

TEST_F(ArcosServerTest, OtherCommandsAreAcceptedIgnoredCountedAndNamedOnce) {
  std::vector<std::string> logged;
  config_.log = [&](const std::string& line) { logged.push_back(line); };
  start();
  TestClient c = TestClient::tcp(server_->port());
  handshake(c);
  c.send(command_payload(Cmd::IoRequest, 2));
  c.send(command_payload(Cmd::IoRequest, 2));
  c.send(command_payload(uint8_t{44}, 1));  // BUMPSTALL
  c.send(command_payload(uint8_t{94}, std::string_view("hello")));
  c.send(command_payload(Cmd::Vel));  // VEL without its argument: malformed
  c.send(Bytes{static_cast<uint8_t>(Cmd::Vel), 0x77, 0x01, 0x00});  // unknown argument type
  c.send(command_payload(Cmd::Vel, 123));
  ASSERT_TRUE(until([&] { return robot_.vel == 123; }, {&c}));
  EXPECT_EQ(server_->stats().unknown_commands, 4u);
  EXPECT_EQ(server_->stats().ignored.at(40), 2u);
  EXPECT_EQ(server_->stats().ignored.at(44), 1u);
  EXPECT_EQ(server_->stats().ignored.at(94), 1u);
  EXPECT_EQ(server_->stats().malformed_commands, 2u);
  ASSERT_EQ(logged.size(), 3u);  // once per command, by name
  EXPECT_NE(logged[0].find("IOREQUEST (40)"), std::string::npos) << logged[0];
  EXPECT_NE(logged[1].find("BUMPSTALL (44)"), std::string::npos) << logged[1];
  EXPECT_NE(logged[2].find("#94"), std::string::npos) << logged[2];
  EXPECT_TRUE(server_->client_open());
  EXPECT_FALSE(robot_.has("rvel"));
}

TEST_F(ArcosServerTest, EveryConfigIsAnsweredWithTheCurrentLimits) {
  start();
  TestClient c = TestClient::tcp(server_->port());
  handshake(c);
  const auto is_config = [](const Bytes& p) { return !p.empty() && p[0] == 0x20; };
  std::size_t from = c.received.size();
  c.send(command_payload(Cmd::Config, 1));  // as ARIA sends it
  auto first = reply(c, from, is_config);
  ASSERT_TRUE(first);
  robot_.settings.trans_vel_max = 450;
  from = c.received.size();
  c.send(command_payload(Cmd::Config));
  auto second = reply(c, from, is_config);
  ASSERT_TRUE(second);
  EXPECT_NE(*first, *second);  // the new SETV value is in it
  EXPECT_EQ(server_->stats().config_packets, 2u);
  EXPECT_EQ(server_->stats().unknown_commands, 0u);
}

TEST_F(ArcosServerTest, NothingMovesBeforeOpen) {
  start();
  TestClient c = TestClient::tcp(server_->port());
  c.send(command_payload(Cmd::Vel, 300));
  c.send(command_payload(Cmd::Enable, 1));
  ASSERT_TRUE(until([&] { return server_->stats().commands == 2; }, {&c}));
  EXPECT_FALSE(robot_.vel);
  EXPECT_FALSE(robot_.motors);
  EXPECT_EQ(robot_.telemetry_taken, 0);
}

TEST_F(ArcosServerTest, SipsFollowSimulatedTimeAndCarryTheTelemetry) {
  start();
  robot_.telemetry.odom_x_mm = 1000;  // 2151 counts
  robot_.telemetry.left_mm_s = 300;
  robot_.telemetry.right_mm_s = 300;
  robot_.telemetry.moving = true;
  robot_.telemetry.motors_enabled = true;
  robot_.telemetry.rot_vel_deg_s = 1.5;
  robot_.telemetry.sonars_fired = {{3, 1000}, {4, 1010}};
  TestClient c = TestClient::tcp(server_->port());
  handshake(c);  // the first SIP goes out at OPEN
  ASSERT_EQ(server_->stats().sips_sent, 1u);
  // Polling without simulated time passing sends nothing more.
  for (int i = 0; i < 50; ++i)
    server_->poll(now_);
  EXPECT_EQ(server_->stats().sips_sent, 1u);
  // One second of simulated time in 10 ms steps: one SIP per 100 ms.
  advance(1s);
  EXPECT_EQ(server_->stats().sips_sent, 11u);
  ASSERT_TRUE(until([&] { return sip_count(c) == 11; }, {&c}));
  // The first SIP carried the sonars; later ones have none left to report.
  std::vector<Bytes> sips;
  for (const Bytes& p : c.received) {
    if (is_sip(p)) sips.push_back(p);
  }
  auto first = arcos::decode_sip(sips.front());
  ASSERT_TRUE(first);
  EXPECT_TRUE(first->moving);
  EXPECT_EQ(first->x, 2151);
  EXPECT_EQ(first->left_vel, 300);
  EXPECT_EQ(first->flags & 1, 1);
  EXPECT_EQ(first->rot_vel, 15);
  ASSERT_EQ(first->sonars.size(), 2u);
  EXPECT_EQ(first->sonars[1].index, 4);
  EXPECT_EQ(first->sonars[1].range, 1010);
  auto last = arcos::decode_sip(sips.back());
  ASSERT_TRUE(last);
  EXPECT_TRUE(last->sonars.empty());
}

TEST_F(ArcosServerTest, SipPeriodIsConfigurable) {
  config_.sip_period = 50ms;
  start();
  TestClient c = TestClient::tcp(server_->port());
  handshake(c);
  advance(1s);
  EXPECT_EQ(server_->stats().sips_sent, 21u);
}

TEST_F(ArcosServerTest, CloseStopsSipsAndTheRobot) {
  start();
  TestClient c = TestClient::tcp(server_->port());
  handshake(c);
  c.send(command_payload(Cmd::Vel, 200));
  c.send(command_payload(Cmd::Close, 1));
  ASSERT_TRUE(until([&] { return !server_->client_open(); }, {&c}));
  EXPECT_GE(robot_.stops, 1);
  const auto sent = server_->stats().sips_sent;
  advance(1s);
  EXPECT_EQ(server_->stats().sips_sent, sent);
  // A new sync on the same connection works.
  handshake(c);
}

TEST_F(ArcosServerTest, WatchdogStopsTheRobotAfterTwoSimulatedSeconds) {
  start();
  TestClient c = TestClient::tcp(server_->port());
  handshake(c);
  c.send(command_payload(Cmd::Vel, 300));
  ASSERT_TRUE(until([&] { return robot_.vel == 300; }, {&c}));
  advance(1900ms);
  EXPECT_EQ(robot_.stops, 0);
  EXPECT_EQ(server_->stats().watchdog_stops, 0u);
  advance(200ms);
  EXPECT_EQ(robot_.stops, 1);
  EXPECT_EQ(server_->stats().watchdog_stops, 1u);
  advance(5s);  // once per silence
  EXPECT_EQ(server_->stats().watchdog_stops, 1u);
  EXPECT_TRUE(server_->client_open());  // the session itself goes on
  // Any command re-arms it.
  c.send(command_payload(Cmd::Pulse));
  const auto commands = server_->stats().commands;
  ASSERT_TRUE(until([&] { return server_->stats().commands > commands; }, {&c}));
  advance(2100ms);
  EXPECT_EQ(server_->stats().watchdog_stops, 2u);
}

TEST_F(ArcosServerTest, PulsesKeepTheWatchdogQuiet) {
  start();
  TestClient c = TestClient::tcp(server_->port());
  handshake(c);
  for (int i = 0; i < 5; ++i) {
    const auto commands = server_->stats().commands;
    c.send(command_payload(Cmd::Pulse));
    ASSERT_TRUE(until([&] { return server_->stats().commands > commands; }, {&c}));
    advance(1s);
  }
  EXPECT_EQ(server_->stats().watchdog_stops, 0u);
  EXPECT_EQ(robot_.stops, 0);
}

TEST_F(ArcosServerTest, GarbageBadChecksumsAndTruncatedPacketsAreDroppedAndCounted) {
  start();
  TestClient c = TestClient::tcp(server_->port());
  handshake(c);
  c.send_raw({0x00, 0x13, 0x37, 0xFF});  // garbage
  Bytes bad = arcos::frame_packet(command_payload(Cmd::Vel, 999));
  bad.back() ^= 0x5A;
  c.send_raw(bad);  // bad checksum
  const Bytes vel = arcos::frame_packet(command_payload(Cmd::Vel, 777));
  c.send_raw(Bytes(vel.begin(), vel.begin() + 5));  // cut short by the next packet
  c.send_raw(vel);
  ASSERT_TRUE(until([&] { return robot_.vel == 777; }, {&c}));
  EXPECT_EQ(server_->stats().garbage_bytes, 4u);
  EXPECT_EQ(server_->stats().bad_checksums, 1u);
  EXPECT_EQ(server_->stats().truncated, 1u);
  EXPECT_TRUE(server_->client_open());
  // And the session goes on: SIPs keep coming.
  const std::size_t sips = sip_count(c);
  advance(300ms);
  ASSERT_TRUE(until([&] { return sip_count(c) >= sips + 3; }, {&c}));
}

TEST_F(ArcosServerTest, RandomFloodThenTheSessionStillWorks) {
  start();
  TestClient c = TestClient::tcp(server_->port());
  handshake(c);
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> byte(0, 255);
  Bytes flood(16 * 1024);  // fits the loopback socket buffers: the test polls the server only later
  for (uint8_t& b : flood)
    b = static_cast<uint8_t>(byte(rng));
  c.send_raw(flood);
  // A header-looking byte pair at the end of the flood may announce up to 255 bytes: the VEL
  // that follows is recovered once those bytes are in, hence the padding after it.
  for (int i = 0; i < 2; ++i) {
    c.send(command_payload(Cmd::Vel, 321));
    c.send_raw(Bytes(300, 0x00));
  }
  ASSERT_TRUE(until([&] { return robot_.vel == 321; }, {&c}))
      << "stats: garbage " << server_->stats().garbage_bytes;
  EXPECT_GT(server_->stats().garbage_bytes, 0u);
  EXPECT_TRUE(server_->client_open());
}

TEST_F(ArcosServerTest, DisconnectStopsTheRobotAndTheNextClientConnects) {
  start();
  {
    TestClient c = TestClient::tcp(server_->port());
    handshake(c);
    c.send(command_payload(Cmd::Vel, 300));
    ASSERT_TRUE(until([&] { return robot_.vel == 300; }, {&c}));
  }  // closed
  ASSERT_TRUE(until([&] { return server_->stats().disconnects == 1; }));
  EXPECT_EQ(robot_.stops, 1);
  EXPECT_FALSE(server_->client_open());
  advance(1s);  // no SIPs into the void, no watchdog either
  EXPECT_EQ(server_->stats().watchdog_stops, 0u);
  TestClient next = TestClient::tcp(server_->port());
  handshake(next);
  EXPECT_EQ(server_->stats().connections, 2u);
}

TEST_F(ArcosServerTest, SecondClientIsRefusedWhileOneIsConnected) {
  start();
  TestClient first = TestClient::tcp(server_->port());
  handshake(first);
  TestClient second = TestClient::tcp(server_->port());
  ASSERT_TRUE(until([&] { return second.eof; }, {&second}));
  EXPECT_EQ(server_->stats().refused_connections, 1u);
  EXPECT_EQ(server_->stats().connections, 1u);
  first.send(command_payload(Cmd::Vel, 250));
  ASSERT_TRUE(until([&] { return robot_.vel == 250; }, {&first}));
}

TEST_F(ArcosServerTest, PtySession) {
  const std::string link = ::testing::TempDir() + "arcos_pty_" + std::to_string(::getpid());
  config_.pty_link = link;
  start();
  ASSERT_FALSE(server_->pty_path().empty());
  ASSERT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(std::filesystem::read_symlink(link), server_->pty_path());
  {
    TestClient s = TestClient::serial(link);
    handshake(s);
    s.send(command_payload(Cmd::Vel2, arcos::vel2_argument(10, 10)));
    ASSERT_TRUE(until([&] { return robot_.left == 200; }, {&s}));
  }  // the peer hangs up: the robot stops, the session stays open like a real robot's
  ASSERT_TRUE(until([&] { return robot_.stops >= 1; }));
  EXPECT_TRUE(server_->client_open());
  TestClient again = TestClient::serial(link);
  advance(300ms);
  // A client that finds the robot open sees SIPs, sends CLOSE and syncs again.
  ASSERT_TRUE(until([&] { return sip_count(again) > 0; }, {&again}));
  again.send(command_payload(Cmd::Close, 1));
  ASSERT_TRUE(until([&] { return !server_->client_open(); }, {&again}));
  again.received.clear();
  handshake(again);
  std::filesystem::remove(link);
}

// The session timeouts run on the wall clock; the test owns that clock too.
class ArcosSessionTimeoutTest : public ArcosServerTest {
 protected:
  ArcosSessionTimeoutTest() {
    config_.wall_clock = [this] { return wall_; };
  }
  void poll_once() { server_->poll(now_); }
  std::chrono::nanoseconds wall_{1s};
};

TEST_F(ArcosSessionTimeoutTest, AClientThatSendsNothingIsDroppedSoAnotherCanConnect) {
  start();
  TestClient quiet = TestClient::tcp(server_->port());
  ASSERT_TRUE(until([&] { return server_->stats().connections == 1; }));
  wall_ += 4900ms;
  poll_once();
  EXPECT_EQ(server_->stats().idle_drops, 0u);
  wall_ += 200ms;  // five seconds without a valid packet
  ASSERT_TRUE(until([&] { return quiet.eof; }, {&quiet}));
  EXPECT_EQ(server_->stats().idle_drops, 1u);
  TestClient real = TestClient::tcp(server_->port());
  handshake(real);
  EXPECT_EQ(server_->stats().connections, 2u);
  EXPECT_EQ(server_->stats().refused_connections, 0u);
}

TEST_F(ArcosSessionTimeoutTest, GarbageIsNotAValidPacket) {
  start();
  TestClient noisy = TestClient::tcp(server_->port());
  ASSERT_TRUE(until([&] { return server_->stats().connections == 1; }));
  for (int i = 0; i < 6; ++i) {
    noisy.send_raw({0x13, 0x37, 0x00, 0xFF});
    const auto garbage = server_->stats().garbage_bytes;
    ASSERT_TRUE(
        until([&] { return server_->stats().garbage_bytes > garbage || noisy.eof; }, {&noisy}));
    wall_ += 1s;
  }
  ASSERT_TRUE(until([&] { return noisy.eof; }, {&noisy}));
  EXPECT_EQ(server_->stats().idle_drops, 1u);
}

TEST_F(ArcosSessionTimeoutTest, AnOpenSessionThatGoesQuietIsDroppedAndTheRobotStopped) {
  start();
  TestClient c = TestClient::tcp(server_->port());
  handshake(c);
  c.send(command_payload(Cmd::Vel, 300));
  ASSERT_TRUE(until([&] { return robot_.vel == 300; }, {&c}));
  const int stops = robot_.stops;
  wall_ += 2100ms;  // the watchdog time without a command
  ASSERT_TRUE(until([&] { return c.eof; }, {&c}));
  EXPECT_EQ(server_->stats().idle_drops, 1u);
  EXPECT_GT(robot_.stops, stops);
  EXPECT_FALSE(server_->client_open());
  TestClient next = TestClient::tcp(server_->port());
  handshake(next);
}

TEST_F(ArcosSessionTimeoutTest, AClientThatPulsesKeepsItsSession) {
  start();
  TestClient c = TestClient::tcp(server_->port());
  handshake(c);
  for (int i = 0; i < 6; ++i) {
    wall_ += 1s;
    const auto commands = server_->stats().commands;
    c.send(command_payload(Cmd::Pulse));
    ASSERT_TRUE(until([&] { return server_->stats().commands > commands; }, {&c}));
  }
  EXPECT_EQ(server_->stats().idle_drops, 0u);
  EXPECT_TRUE(server_->client_open());
  EXPECT_FALSE(c.eof);
}

TEST_F(ArcosSessionTimeoutTest, ARefusedClientDoesNotDisturbTheSession) {
  start();
  TestClient first = TestClient::tcp(server_->port());
  handshake(first);
  TestClient second = TestClient::tcp(server_->port());
  ASSERT_TRUE(until([&] { return second.eof; }, {&second}));
  EXPECT_EQ(server_->stats().refused_connections, 1u);
  EXPECT_TRUE(server_->client_open());
}

}  // namespace
}  // namespace pmesh::sim
