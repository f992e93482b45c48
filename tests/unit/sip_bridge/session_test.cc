// Session: the sync handshake, left-open recovery, sync retries and link-setting fallback, PULSE,
// drop detection and reconnection with back-off, and bad input counting, with a fake robot link
// and a fake clock.
#include "services/sip_bridge/session.h"

#include <gtest/gtest.h>

#include "fake_robot_link.h"

namespace pmesh::sip_bridge {
namespace {

using std::chrono::milliseconds;
using testing::FakeRobotLink;
using Clock = Session::Clock;

class SessionTest : public ::testing::Test {
 protected:
  SessionTest() {
    listener_.connected = [this](const arcos::RobotIdentity& id, Clock::time_point) {
      ++connected_;
      identity_ = id;
    };
    listener_.sip = [this](const arcos::StandardSip& sip, Clock::time_point) {
      sips_.push_back(sip);
    };
    listener_.link_lost = [this](const std::string& reason, Clock::time_point) {
      lost_.push_back(reason);
    };
    listener_.log = [this](const std::string& line) { logs_.push_back(line); };
  }

  Session make() { return Session(link_, config_, listener_); }

  // Advances the fake clock in `step`s, ticking the session each time, for `total`.
  void run(Session& s, milliseconds total, milliseconds step = milliseconds(10),
           bool sips = false) {
    for (milliseconds t{0}; t < total; t += step) {
      now_ += step;
      if (sips && link_.robot_open && (now_ - last_sip_) >= milliseconds(100)) {
        link_.push_sip(arcos::StandardSip{});
        last_sip_ = now_;
      }
      s.tick(now_);
    }
  }

  FakeRobotLink link_;
  SessionConfig config_;
  Session::Listener listener_;
  Clock::time_point now_ = Clock::time_point{} + std::chrono::hours(1);
  Clock::time_point last_sip_{};
  int connected_ = 0;
  arcos::RobotIdentity identity_;
  std::vector<arcos::StandardSip> sips_;
  std::vector<std::string> lost_;
  std::vector<std::string> logs_;
};

uint8_t number(arcos::Cmd c) {
  return static_cast<uint8_t>(c);
}

TEST_F(SessionTest, SyncsOpensEnablesAndConnectsOnTheFirstSip) {
  Session s = make();
  EXPECT_EQ(s.link_status(), LinkStatus::Connecting);
  s.tick(now_);  // opens the link, sends SYNC0
  run(s, milliseconds(50));
  ASSERT_EQ(s.state(), SessionState::Opening);
  // SYNC0, SYNC1, SYNC2, OPEN, ENABLE 1, SONAR 1, in that order.
  ASSERT_GE(link_.commands.size(), 6u);
  EXPECT_EQ(link_.commands[0].number, 0);
  EXPECT_EQ(link_.commands[1].number, 1);
  EXPECT_EQ(link_.commands[2].number, 2);
  EXPECT_EQ(link_.commands[3].number, number(arcos::Cmd::Open));
  EXPECT_EQ(link_.commands[4].number, number(arcos::Cmd::Enable));
  EXPECT_EQ(link_.commands[4].value, 1);
  EXPECT_EQ(link_.commands[5].number, number(arcos::Cmd::Sonar));
  EXPECT_EQ(link_.commands[5].value, 1);
  EXPECT_TRUE(link_.robot_open);
  ASSERT_TRUE(s.identity().has_value());
  EXPECT_EQ(s.identity()->name, "fake-robot");
  EXPECT_EQ(s.identity()->subtype, "p3at");
  EXPECT_EQ(s.link_status(), LinkStatus::Connecting);

  arcos::StandardSip sip;
  sip.x = 123;
  link_.push_sip(sip);
  s.tick(now_);
  EXPECT_EQ(s.state(), SessionState::Connected);
  EXPECT_EQ(s.link_status(), LinkStatus::Connected);
  EXPECT_EQ(connected_, 1);
  EXPECT_EQ(identity_.type, "Pioneer");
  ASSERT_EQ(sips_.size(), 1u);
  EXPECT_EQ(sips_[0].x, 123);
  EXPECT_EQ(s.stats().reconnects, 0u);
}

TEST_F(SessionTest, RobotLeftOpenIsClosedAndSyncedAgain) {
  link_.left_open = true;
  Session s = make();
  run(s, milliseconds(100), milliseconds(10), true);
  EXPECT_EQ(s.state(), SessionState::Connected);
  EXPECT_GE(s.stats().left_open_recoveries, 1u);
  // The CLOSE went out before the handshake that succeeded.
  ASSERT_FALSE(link_.commands.empty());
  EXPECT_EQ(link_.commands[0].number, 0);  // SYNC0, answered with a SIP
  EXPECT_EQ(link_.commands[1].number, number(arcos::Cmd::Close));
  EXPECT_EQ(connected_, 1);
}

TEST_F(SessionTest, SilentRobotGetsRetriesThenTheNextSettingThenBackOff) {
  link_.answers_sync = false;
  link_.settings = 3;
  config_.sync_attempts = 3;
  Session s = make();
  s.tick(now_);
  EXPECT_EQ(s.state(), SessionState::Syncing);
  // Three attempts of 300 ms at each of the three settings, then back-off.
  run(s, milliseconds(3 * 3 * 300 + 50));
  EXPECT_EQ(s.state(), SessionState::Backoff);
  EXPECT_EQ(s.stats().sync_failures, 3u);
  EXPECT_EQ(link_.received(static_cast<arcos::Cmd>(0)).size(), 9u);  // SYNC0 x 3 x 3
  EXPECT_EQ(link_.closes, 1);
  EXPECT_TRUE(lost_.empty());  // never connected: not a lost link
}

TEST_F(SessionTest, RobotAnsweringAtAnotherRateIsFoundByTheFallback) {
  link_.settings = 5;
  link_.answering_setting = 2;  // e.g. the third usual baud rate
  config_.sync_attempts = 2;
  Session s = make();
  run(s, milliseconds(2 * 2 * 300 + 100), milliseconds(10), true);
  EXPECT_EQ(s.state(), SessionState::Connected);
  EXPECT_EQ(link_.setting, 2);
  EXPECT_EQ(s.stats().sync_failures, 2u);
}

TEST_F(SessionTest, SendsPulseEverySecondWhileConnected) {
  Session s = make();
  run(s, milliseconds(200), milliseconds(10), true);
  ASSERT_EQ(s.state(), SessionState::Connected);
  const auto pulses_before = link_.received(arcos::Cmd::Pulse).size();  // SYNC0 shares number 0
  run(s, milliseconds(5000), milliseconds(10), true);
  const auto pulses = link_.received(arcos::Cmd::Pulse).size() - pulses_before;
  EXPECT_GE(pulses, 4u);
  EXPECT_LE(pulses, 5u);
  EXPECT_EQ(s.state(), SessionState::Connected);
  EXPECT_GE(sips_.size(), 45u);
}

TEST_F(SessionTest, SilenceDropsTheLinkAndBackOffDoublesToItsCap) {
  Session s = make();
  run(s, milliseconds(200), milliseconds(10), true);
  ASSERT_EQ(s.state(), SessionState::Connected);
  // The robot goes quiet: after sip_timeout the link is dropped.
  run(s, milliseconds(900), milliseconds(10), false);
  EXPECT_EQ(s.state(), SessionState::Connected);
  run(s, milliseconds(200), milliseconds(10), false);
  EXPECT_EQ(s.state(), SessionState::Backoff);
  EXPECT_EQ(s.link_status(), LinkStatus::Reconnecting);
  ASSERT_EQ(lost_.size(), 1u);
  EXPECT_NE(lost_[0].find("no SIP"), std::string::npos);

  // The robot is gone: every reconnection attempt fails, and the wait doubles to 4 s.
  link_.open_fails = true;
  const int opens_before = link_.opens;
  logs_.clear();
  run(s, milliseconds(20000));
  EXPECT_EQ(link_.opens, opens_before);
  std::vector<int> waits;
  for (const std::string& line : logs_) {
    const auto at = line.find("retrying in ");
    if (at != std::string::npos) waits.push_back(std::stoi(line.substr(at + 12)));
  }
  ASSERT_GE(waits.size(), 6u);
  EXPECT_EQ(std::vector<int>(waits.begin(), waits.begin() + 6),
            (std::vector<int>{500, 1000, 2000, 4000, 4000, 4000}));

  // The robot comes back: the session reconnects by itself and resets the back-off.
  link_.open_fails = false;
  run(s, milliseconds(4500), milliseconds(10), true);
  EXPECT_EQ(s.state(), SessionState::Connected);
  EXPECT_EQ(s.link_status(), LinkStatus::Connected);
  EXPECT_EQ(s.stats().reconnects, 1u);
  EXPECT_EQ(connected_, 2);
  EXPECT_EQ(s.current_backoff(), config_.backoff_initial);
}

TEST_F(SessionTest, ReadErrorDropsTheLinkAtOnce) {
  Session s = make();
  run(s, milliseconds(200), milliseconds(10), true);
  ASSERT_EQ(s.state(), SessionState::Connected);
  link_.read_fails = true;
  s.tick(now_);
  EXPECT_EQ(s.state(), SessionState::Backoff);
  ASSERT_EQ(lost_.size(), 1u);
  EXPECT_NE(lost_[0].find("connection reset"), std::string::npos);
  run(s, milliseconds(600), milliseconds(10), true);
  EXPECT_EQ(s.state(), SessionState::Connected);
}

TEST_F(SessionTest, WriteErrorDropsTheLink) {
  Session s = make();
  run(s, milliseconds(200), milliseconds(10), true);
  ASSERT_EQ(s.state(), SessionState::Connected);
  link_.write_fails = true;
  const uint8_t pulse[] = {0};
  EXPECT_FALSE(s.send(pulse, now_));
  EXPECT_EQ(s.state(), SessionState::Backoff);
  EXPECT_EQ(s.stats().write_errors, 1u);
  EXPECT_FALSE(s.send(pulse, now_));  // not open: refused without writing
}

TEST_F(SessionTest, GarbageBadChecksumsAndTruncatedPacketsAreCountedAndSkipped) {
  Session s = make();
  run(s, milliseconds(200), milliseconds(10), true);
  ASSERT_EQ(s.state(), SessionState::Connected);
  const std::size_t before = sips_.size();

  arcos::StandardSip sip;
  sip.x = 77;
  auto good = arcos::frame_packet(arcos::encode_sip(sip));
  auto bad_sum = good;
  bad_sum.back() ^= 0x55;
  auto truncated = std::vector<uint8_t>(good.begin(), good.begin() + 8);
  // A well-framed packet of SIP type too short to be a SIP.
  auto short_sip = arcos::frame_packet(std::vector<uint8_t>{arcos::kSipStopped, 1, 2});
  link_.push_bytes({0x00, 0x13, 0xFA, 0x42, 0x99});  // garbage
  link_.push_bytes(bad_sum);
  link_.push_bytes(truncated);
  link_.push_bytes(good);
  link_.push_bytes(short_sip);
  link_.push_bytes(good);
  s.tick(now_);

  ASSERT_EQ(sips_.size(), before + 2);
  EXPECT_EQ(sips_.back().x, 77);
  EXPECT_EQ(s.parser_stats().bad_checksums, 1u);
  EXPECT_GE(s.parser_stats().truncated, 1u);
  EXPECT_GT(s.parser_stats().garbage_bytes, 0u);
  EXPECT_EQ(s.stats().bad_sips, 1u);
  EXPECT_GE(s.bad_packets(), 3u);
  EXPECT_EQ(s.state(), SessionState::Connected);
}

TEST_F(SessionTest, CloseSendsCloseAndStopsTicking) {
  Session s = make();
  run(s, milliseconds(200), milliseconds(10), true);
  ASSERT_TRUE(link_.robot_open);
  s.close();
  EXPECT_FALSE(link_.robot_open);
  EXPECT_EQ(link_.commands.back().number, number(arcos::Cmd::Close));
  EXPECT_EQ(s.link_status(), LinkStatus::Disconnected);
  EXPECT_FALSE(link_.is_open());
  const auto n = link_.commands.size();
  run(s, milliseconds(2000));
  EXPECT_EQ(link_.commands.size(), n);
}

}  // namespace
}  // namespace pmesh::sip_bridge
