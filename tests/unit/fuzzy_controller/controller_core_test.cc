// One control step end to end without DDS: fusion, engine, safety, turn hold.
#include "services/fuzzy_controller/controller_core.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

using testing::clear_scan;
using testing::kNow;
using testing::scan;
using testing::stereo;

ControllerCore make_core(ControllerConfig config = {}) {
  return ControllerCore(FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES), config);
}

TEST(ControllerCore, ClearSonarOnlyCruisesInDegradedMode) {
  ControllerCore core = make_core();
  const Decision d = core.step(clear_scan(), std::nullopt, kNow);
  EXPECT_EQ(d.mode, Mode::Degraded);
  EXPECT_NEAR(d.left_mps, 0.35, 0.001);
  EXPECT_NEAR(d.right_mps, 0.35, 0.001);
  EXPECT_EQ(d.sonar_seq, 7u);
  EXPECT_EQ(d.rules.size(), 27u);
  EXPECT_GE(d.inference_time_s, 0.0);
  EXPECT_EQ(d.inputs.front.source, Source::Sonar);
}

TEST(ControllerCore, FreshStereoMakesItNormal) {
  ControllerCore core = make_core();
  const Decision d = core.step(clear_scan(), stereo(2.5), kNow);
  EXPECT_EQ(d.mode, Mode::Normal);
  EXPECT_EQ(d.stereo_seq, 42u);
  EXPECT_EQ(d.inputs.front.source, Source::Stereo);
}

TEST(ControllerCore, StereoObstacleAheadSlowsItDown) {
  ControllerCore core = make_core();
  const Decision d = core.step(clear_scan(), stereo(1.0), kNow);
  EXPECT_LT(d.left_mps + d.right_mps, 0.5);
}

TEST(ControllerCore, AllStaleStops) {
  ControllerCore core = make_core();
  const Decision d = core.step(scan({1, 1, 1, 1, 1, 1, 1, 1}, 5.0), std::nullopt, kNow);
  EXPECT_EQ(d.mode, Mode::Stopped);
  EXPECT_EQ(d.left_mps, 0.0);
  EXPECT_EQ(d.right_mps, 0.0);
  EXPECT_NE(d.reason.find("all inputs stale"), std::string::npos) << d.reason;
  EXPECT_TRUE(d.rules.empty());
}

TEST(ControllerCore, RejectedScanStopsAndSaysWhich) {
  ControllerCore core = make_core();
  SonarSnapshot s = clear_scan();
  s.readings[6].range_m = NAN;
  const Decision d = core.step(s, std::nullopt, kNow);
  EXPECT_EQ(d.mode, Mode::Stopped);
  EXPECT_EQ(d.left_mps, 0.0);
  EXPECT_EQ(d.right_mps, 0.0);
  EXPECT_NE(d.reason.find("sonar 6"), std::string::npos) << d.reason;
}

TEST(ControllerCore, EmergencyStopOverridesTheFuzzyOutput) {
  ControllerCore core = make_core();
  const Decision d = core.step(scan({5, 5, 5, 0.2, 5, 5, 5, 5}), std::nullopt, kNow);
  EXPECT_EQ(d.mode, Mode::Emergency);
  EXPECT_EQ(d.left_mps, 0.0);
  EXPECT_EQ(d.right_mps, 0.0);
  EXPECT_NE(d.fuzzy_left_mps, 0.0);  // the engine wanted to turn in place
  EXPECT_NE(d.reason.find("sonar 3"), std::string::npos) << d.reason;
}

TEST(ControllerCore, EmergencyStopAlsoWhenStereoFeedsTheFront) {
  ControllerCore core = make_core();
  const Decision d = core.step(scan({5, 5, 0.22, 5, 5, 5, 5, 5}), stereo(2.0), kNow);
  EXPECT_EQ(d.mode, Mode::Emergency);
  EXPECT_EQ(d.left_mps, 0.0);
}

TEST(ControllerCore, TurnHoldMakesABlendedDeadEndDecisive) {
  // Both sides equal and half open: the rules nearly cancel; the hold turns left (the preferred
  // way).
  ControllerCore core = make_core();
  const Decision d =
      core.step(scan({0.85, 0.85, 0.3, 0.3, 0.3, 0.3, 0.85, 0.85}), std::nullopt, kNow);
  EXPECT_LT(std::abs(d.fuzzy_right_mps - d.fuzzy_left_mps) / 2,
            core.config().turn_hold.min_turn_mps);
  EXPECT_DOUBLE_EQ(d.left_mps, -0.2);
  EXPECT_DOUBLE_EQ(d.right_mps, 0.2);
  EXPECT_NE(d.reason.find("holding the left turn"), std::string::npos) << d.reason;
}

TEST(ControllerCore, TurnHoldKeepsTheLastDecisiveDirection) {
  ControllerCore core = make_core();
  // A decisive right turn in place: the left is blocked.
  Decision d = core.step(scan({0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 3, 3}), std::nullopt, kNow);
  ASSERT_GT(d.left_mps, d.right_mps);
  // Then the undecided dead end: it keeps turning right instead of flipping to the preferred left.
  for (int i = 0; i < 5; ++i) {
    d = core.step(scan({0.85, 0.85, 0.3, 0.3, 0.3, 0.3, 0.85, 0.85}), std::nullopt, kNow);
    EXPECT_DOUBLE_EQ(d.left_mps, 0.2);
    EXPECT_DOUBLE_EQ(d.right_mps, -0.2);
  }
}

TEST(ControllerCore, TurnHoldIgnoresADecisiveTurnTowardsTheNearerSide) {
  ControllerCore core = make_core();
  Decision d = core.step(scan({0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 3, 3}), std::nullopt, kNow);
  ASSERT_GT(d.left_mps, d.right_mps);  // right, away from the near left
  // Blended rules (the left tie-break) turn left, towards the nearer left side: mirrored.
  d = core.step(scan({0.44, 0.44, 0.44, 0.44, 0.44, 0.44, 0.64, 0.64}), std::nullopt, kNow);
  ASSERT_GT(d.fuzzy_right_mps - d.fuzzy_left_mps, 2 * core.config().turn_hold.min_turn_mps);
  EXPECT_DOUBLE_EQ(d.left_mps, d.fuzzy_right_mps);
  EXPECT_DOUBLE_EQ(d.right_mps, d.fuzzy_left_mps);
  EXPECT_NE(d.reason.find("keeping the right turn"), std::string::npos) << d.reason;
}

TEST(ControllerCore, TurnHoldCanBeDisabledAndNeverActsWhenTheFrontIsOpen) {
  ControllerConfig config;
  config.turn_hold.enabled = false;
  ControllerCore off = make_core(config);
  Decision d = off.step(scan({0.85, 0.85, 0.3, 0.3, 0.3, 0.3, 0.85, 0.85}), std::nullopt, kNow);
  EXPECT_DOUBLE_EQ(d.left_mps, d.fuzzy_left_mps);
  ControllerCore on = make_core();
  d = on.step(scan({0.86, 0.86, 3, 3, 3, 3, 0.86, 0.86}), std::nullopt, kNow);
  EXPECT_DOUBLE_EQ(d.left_mps, d.fuzzy_left_mps);
  EXPECT_DOUBLE_EQ(d.right_mps, d.fuzzy_right_mps);
}

TEST(ControllerCore, StopHasZeroWheelsAndTheReason) {
  const Decision d = ControllerCore::stop("shutting down");
  EXPECT_EQ(d.mode, Mode::Stopped);
  EXPECT_EQ(d.left_mps, 0.0);
  EXPECT_EQ(d.right_mps, 0.0);
  EXPECT_EQ(d.reason, "shutting down");
}

}  // namespace
}  // namespace pmesh::fuzzy

namespace pmesh::fuzzy {
namespace {

constexpr int64_t kMs = 1'000'000;

// The stale-sonar rule the service used to hold: no scan for longer than scan_timeout_s (from
// start until the first scan) stops the robot, the stop is repeated every repeat_s, the first of
// a silence is marked (logged once), and a scan ends the silence.
TEST(ControllerCore, NoScanForTooLongStopsTheRobotAndRepeatsTheStop) {
  ControllerCore core = make_core();
  const int64_t t0 = testing::kNow - 2000 * kMs;
  core.start(t0);
  EXPECT_FALSE(core.on_idle(t0 + 500 * kMs));  // not longer than the 0.5 s timeout yet
  EXPECT_EQ(core.idle_deadline_ns(), t0 + 500 * kMs + 1);

  const auto first = core.on_idle(t0 + 600 * kMs);
  ASSERT_TRUE(first);
  EXPECT_TRUE(first->first);
  EXPECT_EQ(first->decision.mode, Mode::Stopped);
  EXPECT_EQ(first->decision.left_mps, 0.0);
  EXPECT_EQ(first->decision.right_mps, 0.0);
  EXPECT_EQ(first->decision.reason, "no SonarScan for 0.6 s");

  EXPECT_FALSE(core.on_idle(t0 + 650 * kMs));  // repeated at 100 ms, not sooner
  EXPECT_EQ(core.idle_deadline_ns(), t0 + 700 * kMs);
  const auto again = core.on_idle(t0 + 700 * kMs);
  ASSERT_TRUE(again);
  EXPECT_FALSE(again->first);

  // A scan ends the silence; the next one starts from it and is "first" again.
  core.step(clear_scan(), std::nullopt, testing::kNow);
  EXPECT_FALSE(core.on_idle(testing::kNow + 400 * kMs));
  const auto later = core.on_idle(testing::kNow + 501 * kMs);
  ASSERT_TRUE(later);
  EXPECT_TRUE(later->first);
}

TEST(ControllerCore, ScanTimeoutIsConfigurable) {
  ControllerConfig config;
  config.watchdog.scan_timeout_s = 2.0;
  ControllerCore core = make_core(config);
  core.start(0);
  EXPECT_FALSE(core.on_idle(1500 * kMs));
  EXPECT_TRUE(core.on_idle(2100 * kMs));
}

}  // namespace
}  // namespace pmesh::fuzzy

namespace pmesh::fuzzy {
namespace {

// The rule base's view scaled (--side-scale, --front-scale): the engine answers for the scaled
// distances, the decision's inputs stay the measured ones.
ControllerCore scaled_core(double side, double front) {
  ControllerConfig config;
  config.side_scale = side;
  config.front_scale = front;
  return make_core(config);
}

TEST(ControllerCoreScaling, SideScaleMakesANearSideLookFarther) {
  const SonarSnapshot s = testing::scan({0.3, 0.3, 5, 5, 5, 5, 5, 5});  // the left side near
  ControllerCore plain = make_core();
  ControllerCore scaled = scaled_core(2.0, 1.0);
  const Decision a = plain.step(s, std::nullopt, testing::kNow);
  const Decision b = scaled.step(s, std::nullopt, testing::kNow);
  EXPECT_DOUBLE_EQ(a.inputs.left_front.value_m, b.inputs.left_front.value_m);  // measured
  const double turn_a = a.left_mps - a.right_mps, turn_b = b.left_mps - b.right_mps;
  EXPECT_GT(turn_a, 0);       // away from the near left side, to the right
  EXPECT_LT(turn_b, turn_a);  // at 0.6 m (as seen) less hard
  // The same as a plain core given the doubled distance.
  const Decision c =
      plain.step(testing::scan({0.6, 0.6, 5, 5, 5, 5, 5, 5}), std::nullopt, testing::kNow);
  EXPECT_NEAR(b.fuzzy_left_mps, c.fuzzy_left_mps, 1e-9);
  EXPECT_NEAR(b.fuzzy_right_mps, c.fuzzy_right_mps, 1e-9);
}

TEST(ControllerCoreScaling, FrontScaleSlowsLater) {
  const SonarSnapshot s = testing::scan({5, 5, 5, 1.0, 1.0, 5, 5, 5});  // something 1 m ahead
  ControllerCore plain = make_core();
  ControllerCore scaled = scaled_core(1.0, 1.5);
  const Decision a = plain.step(s, std::nullopt, testing::kNow);
  const Decision b = scaled.step(s, std::nullopt, testing::kNow);
  EXPECT_GT(b.fuzzy_left_mps + b.fuzzy_right_mps, a.fuzzy_left_mps + a.fuzzy_right_mps);
}

}  // namespace
}  // namespace pmesh::fuzzy
