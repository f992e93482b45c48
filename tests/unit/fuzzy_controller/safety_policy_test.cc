// When the robot must not move, whatever the rule base says.
#include "services/fuzzy_controller/safety_policy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

using testing::clear_scan;
using testing::kNow;
using testing::scan;

TEST(SafetyPolicy, AGoodFreshScanPasses) {
  EXPECT_FALSE(SafetyPolicy().check_scan(clear_scan(), kNow));
}

TEST(SafetyPolicy, NaNNegativeAndAbsurdRangesAreRejectedNamingTheSonar) {
  for (double bad : {double(NAN), -0.5, 1000.0, double(INFINITY)}) {
    SonarSnapshot s = clear_scan();
    s.readings[4].range_m = bad;
    const auto stop = SafetyPolicy().check_scan(s, kNow);
    ASSERT_TRUE(stop) << bad;
    EXPECT_EQ(stop->mode, Mode::Stopped);
    EXPECT_NE(stop->reason.find("sonar 4"), std::string::npos) << stop->reason;
  }
}

TEST(SafetyPolicy, BadAgesAndMaxRangeAreRejected) {
  SonarSnapshot s = clear_scan();
  s.readings[2].age_s = NAN;
  auto stop = SafetyPolicy().check_scan(s, kNow);
  ASSERT_TRUE(stop);
  EXPECT_NE(stop->reason.find("sonar 2 age"), std::string::npos) << stop->reason;
  s = clear_scan();
  s.max_range_m = NAN;
  stop = SafetyPolicy().check_scan(s, kNow);
  ASSERT_TRUE(stop);
  EXPECT_NE(stop->reason.find("max range"), std::string::npos) << stop->reason;
  s = clear_scan();
  s.readings.clear();
  EXPECT_TRUE(SafetyPolicy().check_scan(s, kNow));
}

TEST(SafetyPolicy, AnOldScanIsStale) {
  SonarSnapshot s = clear_scan();
  s.stamp_ns = kNow - 2'000'000'000;
  const auto stop = SafetyPolicy().check_scan(s, kNow);
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->mode, Mode::Stopped);
  EXPECT_NE(stop->reason.find("stale"), std::string::npos);
}

TEST(SafetyPolicy, MissingInputsStop) {
  FusedInputs in;
  auto stop = SafetyPolicy().check_inputs(in);
  ASSERT_TRUE(stop);
  EXPECT_NE(stop->reason.find("all inputs stale"), std::string::npos) << stop->reason;
  in.left_front = {1.0, Source::Sonar};
  in.right_front = {1.0, Source::Sonar};
  stop = SafetyPolicy().check_inputs(in);
  ASSERT_TRUE(stop);
  EXPECT_NE(stop->reason.find("front stale"), std::string::npos) << stop->reason;
  in.front = {1.0, Source::Stereo};
  EXPECT_FALSE(SafetyPolicy().check_inputs(in));
}

TEST(SafetyPolicy, EmergencyStopOnAnyForwardSonar) {
  for (int sonar = 2; sonar <= 5; ++sonar) {
    SonarSnapshot s = clear_scan();
    s.readings[sonar] = {sonar, 0.2, true, 0.05};
    const auto stop = SafetyPolicy().check_emergency(s, 1.0);
    ASSERT_TRUE(stop) << sonar;
    EXPECT_EQ(stop->mode, Mode::Emergency);
    EXPECT_NE(stop->reason.find("sonar " + std::to_string(sonar)), std::string::npos)
        << stop->reason;
  }
}

TEST(SafetyPolicy, EmergencyStopIgnoresSideSonarsStaleReadingsAndDistancesBeyondIt) {
  EXPECT_FALSE(SafetyPolicy().check_emergency(scan({0.2, 0.2, 5, 5, 5, 5, 0.2, 0.2}), 1.0));
  EXPECT_FALSE(SafetyPolicy().check_emergency(scan({5, 5, 0.26, 0.3, 5, 5, 5, 5}), 1.0));
  EXPECT_FALSE(SafetyPolicy().check_emergency(scan({5, 5, 0.1, 5, 5, 5, 5, 5}, 2.0), 1.0));
  SafetyConfig config;
  config.emergency_stop_m = 0.4;
  EXPECT_TRUE(SafetyPolicy(config).check_emergency(scan({5, 5, 5, 0.3, 5, 5, 5, 5}), 1.0));
}

TEST(SafetyPolicy, EngineOutputMustBeFiniteAndWithinTheRobotsSpeed) {
  const SafetyPolicy policy;
  EXPECT_FALSE(policy.check_output(0.35, -0.2));
  EXPECT_TRUE(policy.check_output(NAN, 0.1));
  EXPECT_TRUE(policy.check_output(0.1, 2.0));
}

}  // namespace
}  // namespace pmesh::fuzzy
