// BridgeCore: SIPs become sonar scans and robot states in SI units (the core's own types);
// WheelCommands become VEL2 after the gate; the watchdog stops the robot; shutdown stops it and
// closes the session. Fake robot link, fake clocks, a recording sink.
#include "services/sip_bridge/bridge_core.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fake_robot_link.h"

namespace pmesh::sip_bridge {
namespace {

using std::chrono::milliseconds;
using testing::FakeRobotLink;
using Clock = BridgeCore::Clock;

struct RecordingSink : BridgeSink {
  struct Scan {
    SonarScanData header;
    std::vector<SonarReadingData> readings;
  };
  std::vector<Scan> scans;
  std::vector<RobotStateData> states;
  void publish_sonar(const SonarScanData& scan) override { scans.push_back({scan, scan.readings}); }
  void publish_state(const RobotStateData& state) override { states.push_back(state); }
};

class BridgeCoreTest : public ::testing::Test {
 protected:
  BridgeCoreTest()
      : core_(link_, config_, sink_,
              [this](BridgeCore::LogLevel, const std::string& l) { logs_.push_back(l); }) {}

  void advance(milliseconds d, milliseconds step = milliseconds(10)) {
    for (milliseconds t{0}; t < d; t += step) {
      now_ += step;
      wall_ += step.count() * 1000000;
      if (robot_sends_sips_ && link_.robot_open && now_ - last_sip_ >= milliseconds(100)) {
        link_.push_sip(sip_);
        last_sip_ = now_;
      }
      core_.tick(now_, wall_);
    }
  }

  void connect() {
    advance(milliseconds(300));
    ASSERT_EQ(core_.session().state(), SessionState::Connected);
  }

  WheelRequest fresh(double l, double r) const { return WheelRequest{l, r, wall_ - 20 * 1000000}; }

  std::vector<int> vel2_arguments() const {
    std::vector<int> out;
    for (const auto& c : link_.received(arcos::Cmd::Vel2))
      out.push_back(c.value);
    return out;
  }

  FakeRobotLink link_;
  BridgeConfig config_;
  RecordingSink sink_;
  std::vector<std::string> logs_;
  BridgeCore core_;
  Clock::time_point now_ = Clock::time_point{} + std::chrono::hours(2);
  int64_t wall_ = 1'700'000'000'000'000'000;
  Clock::time_point last_sip_{};
  bool robot_sends_sips_ = true;
  arcos::StandardSip sip_;
};

TEST_F(BridgeCoreTest, SipBecomesSonarScanAndRobotStateInSiUnits) {
  sip_.x = 2150;                                 // 1.000 m at 0.465 mm per unit (2150.5)
  sip_.y = static_cast<uint16_t>(32768 - 1075);  // -0.5 m
  sip_.heading = 1024;
  sip_.left_vel = 200;
  sip_.right_vel = 300;
  sip_.battery = 125;
  sip_.stall_bumpers = 0x0100;
  sip_.flags = 0x0001 | 0x0002;
  sip_.rot_vel = 120;  // 12 deg/s
  sip_.sonars = {{3, 1000}, {4, 1010}, {0, 5000}, {11, 800}};
  connect();

  ASSERT_FALSE(sink_.scans.empty());
  const auto& scan = sink_.scans.back();
  ASSERT_EQ(scan.readings.size(), 16u);  // front and rear rings
  EXPECT_FLOAT_EQ(scan.header.max_range_m, 5.0f);
  EXPECT_GT(scan.header.stamp_ns, 0);
  EXPECT_EQ(scan.header.stamp_ns, sink_.states.back().stamp_ns);  // published together
  EXPECT_TRUE(scan.readings[3].echo);
  EXPECT_FLOAT_EQ(scan.readings[3].range_m, 1.0f);
  EXPECT_FLOAT_EQ(scan.readings[4].range_m, 1.01f);
  EXPECT_FALSE(scan.readings[0].echo);
  EXPECT_FLOAT_EQ(scan.readings[0].range_m, 5.0f);
  EXPECT_FALSE(scan.readings[5].echo);  // never fired
  EXPECT_FLOAT_EQ(scan.readings[2].x_m, 0.227f);
  EXPECT_FLOAT_EQ(scan.readings[7].y_m, -0.136f);
  EXPECT_NEAR(scan.readings[1].heading_rad, 50 * M_PI / 180, 1e-6);
  EXPECT_TRUE(scan.readings[11].echo);
  EXPECT_FLOAT_EQ(scan.readings[11].range_m, 0.8f);
  EXPECT_FLOAT_EQ(scan.readings[11].x_m, -0.241f);
  EXPECT_NEAR(scan.readings[11].heading_rad, -170 * M_PI / 180, 1e-6);
  EXPECT_FALSE(scan.readings[15].echo);

  const RobotStateData& st = sink_.states.back();
  EXPECT_EQ(st.link, LinkStatus::Connected);
  EXPECT_NEAR(st.x_m, 2150 * 0.465e-3, 1e-9);
  EXPECT_NEAR(st.y_m, -1075 * 0.465e-3, 1e-9);
  EXPECT_NEAR(st.theta_rad, M_PI / 2, 1e-9);
  EXPECT_FLOAT_EQ(st.v_left_mps, 0.2f);
  EXPECT_FLOAT_EQ(st.v_right_mps, 0.3f);
  EXPECT_FLOAT_EQ(st.v_mps, 0.25f);
  EXPECT_NEAR(st.omega_radps, 12 * M_PI / 180, 1e-6);
  EXPECT_FLOAT_EQ(st.battery_v, 12.5f);
  EXPECT_FALSE(st.stalled_left);
  EXPECT_TRUE(st.stalled_right);
  EXPECT_TRUE(st.motors_enabled);
  EXPECT_TRUE(st.sonar_enabled);
  EXPECT_GE(st.sips_received, 1u);
  EXPECT_EQ(sink_.scans.size(), st.sips_received);  // one scan per SIP
}

TEST_F(BridgeCoreTest, LinkStatusIsPublishedAsItChanges) {
  advance(milliseconds(10));
  ASSERT_FALSE(sink_.states.empty());
  EXPECT_EQ(sink_.states.front().link, LinkStatus::Connecting);
  connect();
  EXPECT_EQ(sink_.states.back().link, LinkStatus::Connected);
  robot_sends_sips_ = false;
  advance(milliseconds(1200));
  EXPECT_EQ(sink_.states.back().link, LinkStatus::Reconnecting);
  EXPECT_FLOAT_EQ(sink_.states.back().v_mps, 0.0f);
  robot_sends_sips_ = true;
  advance(milliseconds(1000));
  EXPECT_EQ(sink_.states.back().link, LinkStatus::Connected);
  EXPECT_EQ(sink_.states.back().reconnects, 1u);
}

TEST_F(BridgeCoreTest, WheelCommandGoesOutAsVel2AndClampingIsCounted) {
  connect();
  core_.command(fresh(0.1, 0.2), now_, wall_);
  core_.command(fresh(1.5, -0.3), now_, wall_);
  EXPECT_EQ(vel2_arguments(), (std::vector<int>{(5 << 8) | 10, arcos::vel2_argument(35, -15)}));
  advance(milliseconds(100));
  const RobotStateData& st = sink_.states.back();
  EXPECT_EQ(st.commands_clamped, 1u);
  EXPECT_FLOAT_EQ(st.commanded_left_mps, 0.7f);
  EXPECT_FLOAT_EQ(st.commanded_right_mps, -0.3f);
  EXPECT_FALSE(st.command_timeout);
}

TEST_F(BridgeCoreTest, NoFreshCommandStopsTheRobotOnceAndSaysSo) {
  config_.commands.timeout = milliseconds(500);
  connect();
  core_.command(fresh(0.3, 0.3), now_, wall_);
  link_.commands.clear();
  advance(milliseconds(450));
  EXPECT_TRUE(vel2_arguments().empty());
  EXPECT_FALSE(sink_.states.back().command_timeout);
  advance(milliseconds(100));
  EXPECT_EQ(vel2_arguments(), (std::vector<int>{0}));  // VEL2 0 0
  advance(milliseconds(100));
  EXPECT_TRUE(sink_.states.back().command_timeout);
  EXPECT_FLOAT_EQ(sink_.states.back().commanded_left_mps, 0.0f);
  advance(milliseconds(2000));
  EXPECT_EQ(vel2_arguments().size(), 1u);  // the stop went out once
  int timeout_lines = 0;
  for (const auto& l : logs_)
    timeout_lines += l.find("no fresh WheelCommand") != std::string::npos;
  EXPECT_EQ(timeout_lines, 1);
  // A fresh command drives again and clears the flag.
  core_.command(fresh(0.1, 0.1), now_, wall_);
  advance(milliseconds(100));
  EXPECT_FALSE(sink_.states.back().command_timeout);
  EXPECT_EQ(vel2_arguments().back(), (5 << 8) | 5);
}

// The adapter sleeps until next_deadline(): ticking only then must still stop the robot on time,
// and a deadline is never one that is already due (the loop would spin).
TEST_F(BridgeCoreTest, TickingOnlyAtTheNextDeadlineStopsTheRobotOnTime) {
  connect();
  EXPECT_GT(core_.next_deadline(), now_);
  core_.command(fresh(0.3, 0.3), now_, wall_);
  const Clock::time_point commanded = now_;
  link_.commands.clear();
  for (int i = 0; i < 20 && vel2_arguments().empty(); ++i) {
    const Clock::time_point next = core_.next_deadline();
    ASSERT_GT(next, now_);
    wall_ += std::chrono::duration_cast<std::chrono::nanoseconds>(next - now_).count();
    now_ = next;
    core_.tick(now_, wall_);
  }
  EXPECT_EQ(vel2_arguments(), (std::vector<int>{0}));
  EXPECT_EQ(now_, commanded + config_.commands.timeout);
  core_.shutdown(now_, wall_);
  EXPECT_EQ(core_.next_deadline(), Clock::time_point::max());
}

TEST_F(BridgeCoreTest, StaleCommandsAreIgnored) {
  connect();
  link_.commands.clear();
  core_.command(WheelRequest{0.3, 0.3, wall_ - 600 * 1000000}, now_, wall_);  // older than 500 ms
  core_.command(WheelRequest{0.3, 0.3, wall_ + 700 * 1000000}, now_, wall_);  // from the future
  EXPECT_TRUE(vel2_arguments().empty());
  EXPECT_EQ(core_.gate().counters().stale, 2u);
  core_.command(WheelRequest{0.3, 0.3, wall_ - 400 * 1000000}, now_, wall_);
  EXPECT_EQ(vel2_arguments().size(), 1u);
}

TEST_F(BridgeCoreTest, NanInfiniteAndAbsurdCommandsAreRejectedAndStopTheRobot) {
  connect();
  core_.command(fresh(0.3, 0.3), now_, wall_);
  link_.commands.clear();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  core_.command(fresh(nan, 0.1), now_, wall_);
  core_.command(fresh(0.1, -inf), now_, wall_);
  core_.command(fresh(10.5, 0.1), now_, wall_);
  EXPECT_EQ(vel2_arguments(), (std::vector<int>{0, 0, 0}));
  advance(milliseconds(100));
  EXPECT_EQ(sink_.states.back().commands_rejected, 3u);
  EXPECT_EQ(sink_.states.back().commands_clamped, 0u);
  ASSERT_FALSE(logs_.empty());
  bool logged = false;
  for (const auto& l : logs_)
    logged |= l.find("rejected WheelCommand") != std::string::npos;
  EXPECT_TRUE(logged);
}

TEST_F(BridgeCoreTest, BadPacketsAreCountedInRobotState) {
  connect();
  auto bad = arcos::frame_packet(arcos::encode_sip(sip_));
  bad[5] ^= 0xFF;
  link_.push_bytes(bad);
  link_.push_bytes({1, 2, 3});
  advance(milliseconds(200));
  EXPECT_GE(sink_.states.back().bad_packets, 1u);
  EXPECT_EQ(sink_.states.back().link, LinkStatus::Connected);
}

TEST_F(BridgeCoreTest, ShutdownStopsTheRobotThenCloses) {
  connect();
  core_.command(fresh(0.3, 0.3), now_, wall_);
  core_.shutdown(now_, wall_);
  ASSERT_GE(link_.commands.size(), 2u);
  const auto& last = link_.commands.back();
  const auto& before = link_.commands[link_.commands.size() - 2];
  EXPECT_EQ(before.number, static_cast<uint8_t>(arcos::Cmd::Vel2));
  EXPECT_EQ(before.value, 0);
  EXPECT_EQ(last.number, static_cast<uint8_t>(arcos::Cmd::Close));
  EXPECT_EQ(sink_.states.back().link, LinkStatus::Disconnected);
  EXPECT_FALSE(link_.is_open());
}

}  // namespace
}  // namespace pmesh::sip_bridge
