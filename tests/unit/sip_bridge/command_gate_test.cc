// CommandGate: validation, staleness against the lifespan, and the watchdog, on a fake clock.
#include "services/sip_bridge/command_gate.h"

#include <gtest/gtest.h>

#include <limits>

namespace pmesh::sip_bridge {
namespace {

using std::chrono::milliseconds;
using Verdict = CommandDecision::Verdict;

class CommandGateTest : public ::testing::Test {
 protected:
  CommandGateTest() : gate_(CommandGateConfig{}, RobotParameters{}) { gate_.start(t0_); }
  WheelRequest at(double l, double r, int64_t age_ms) const {
    return {l, r, wall_ - age_ms * 1000000};
  }

  CommandGate gate_;
  CommandGate::Clock::time_point t0_ = CommandGate::Clock::time_point{} + std::chrono::hours(3);
  int64_t wall_ = 1'800'000'000'000'000'000;
};

TEST_F(CommandGateTest, ForwardsPackedCommands) {
  const CommandDecision d = gate_.accept(at(0.2, -0.1, 10), t0_, wall_);
  EXPECT_EQ(d.verdict, Verdict::Forward);
  EXPECT_EQ(d.vel2.left_units, 10);
  EXPECT_EQ(d.vel2.right_units, -5);
  EXPECT_EQ(gate_.counters().forwarded, 1u);
  EXPECT_DOUBLE_EQ(gate_.last_sent().left_mps, 0.2);
}

TEST_F(CommandGateTest, RejectsNanInfinityAndAbsurdSpeedsWithAStop) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  gate_.accept(at(0.3, 0.3, 0), t0_, wall_);
  for (const auto& r :
       {at(nan, 0, 0), at(0, inf, 0), at(-inf, 0, 0), at(10.01, 0, 0), at(0, -11, 0)}) {
    const CommandDecision d = gate_.accept(r, t0_, wall_);
    EXPECT_EQ(d.verdict, Verdict::Rejected);
    EXPECT_TRUE(d.send());
    EXPECT_EQ(d.vel2.argument(), 0);
    EXPECT_FALSE(d.reason.empty());
  }
  EXPECT_EQ(gate_.counters().rejected, 5u);
  EXPECT_EQ(gate_.last_sent().left_units, 0);
  // 10 m/s itself is not absurd, only beyond the robot: clamped.
  const CommandDecision d = gate_.accept(at(10.0, 0, 0), t0_, wall_);
  EXPECT_EQ(d.verdict, Verdict::Forward);
  EXPECT_TRUE(d.vel2.clamped);
  EXPECT_EQ(gate_.counters().clamped, 1u);
}

TEST_F(CommandGateTest, IgnoresCommandsBeyondTheirLifespan) {
  EXPECT_EQ(gate_.accept(at(0.1, 0.1, 499), t0_, wall_).verdict, Verdict::Forward);
  const CommandDecision old = gate_.accept(at(0.1, 0.1, 501), t0_, wall_);
  EXPECT_EQ(old.verdict, Verdict::Stale);
  EXPECT_FALSE(old.send());
  EXPECT_NE(old.reason.find("lifespan"), std::string::npos);
  EXPECT_EQ(gate_.accept(at(0.1, 0.1, -501), t0_, wall_).verdict, Verdict::Stale);
  EXPECT_EQ(gate_.counters().stale, 2u);
}

TEST_F(CommandGateTest, WatchdogFiresOnceAfterTheTimeoutAndFreshCommandsClearIt) {
  gate_.accept(at(0.3, 0.3, 0), t0_, wall_);
  EXPECT_FALSE(gate_.watchdog_expired(t0_ + milliseconds(499)));
  EXPECT_FALSE(gate_.timed_out());
  EXPECT_TRUE(gate_.watchdog_expired(t0_ + milliseconds(500)));
  EXPECT_TRUE(gate_.timed_out());
  EXPECT_EQ(gate_.last_sent().left_units, 0);
  EXPECT_FALSE(gate_.watchdog_expired(t0_ + milliseconds(900)));  // once per episode
  // Stale and rejected commands do not feed the watchdog.
  gate_.accept(at(0.3, 0.3, 800), t0_ + milliseconds(1000), wall_);
  gate_.accept(at(std::numeric_limits<double>::quiet_NaN(), 0, 0), t0_ + milliseconds(1000), wall_);
  EXPECT_TRUE(gate_.timed_out());
  gate_.accept(at(0.3, 0.3, 0), t0_ + milliseconds(1000), wall_);
  EXPECT_FALSE(gate_.timed_out());
  EXPECT_FALSE(gate_.watchdog_expired(t0_ + milliseconds(1400)));
  EXPECT_TRUE(gate_.watchdog_expired(t0_ + milliseconds(1500)));
  EXPECT_EQ(gate_.counters().timeouts, 2u);
}

TEST_F(CommandGateTest, TimeoutIsConfigurable) {
  CommandGate gate(CommandGateConfig{.timeout = milliseconds(200)}, RobotParameters{});
  gate.start(t0_);
  EXPECT_FALSE(gate.watchdog_expired(t0_ + milliseconds(199)));
  EXPECT_TRUE(gate.watchdog_expired(t0_ + milliseconds(200)));
}

}  // namespace
}  // namespace pmesh::sip_bridge
