// Which sensor feeds which input, and the values it gives.
#include "services/fuzzy_controller/input_fusion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

using testing::clear_scan;
using testing::kNow;
using testing::scan;
using testing::stereo;

TEST(InputFusion, SidesAreTheMinimumOfTheirSonarPairs) {
  const FusedInputs in =
      InputFusion().fuse(scan({1.2, 0.8, 5, 5, 5, 5, 2.5, 1.9}), std::nullopt, kNow);
  EXPECT_DOUBLE_EQ(in.left_front.value_m, 0.8);   // sonars 0, 1: y > 0, the left
  EXPECT_DOUBLE_EQ(in.right_front.value_m, 1.9);  // sonars 6, 7
  EXPECT_EQ(in.left_front.source, Source::Sonar);
  EXPECT_EQ(in.right_front.source, Source::Sonar);
}

TEST(InputFusion, GroupingIsASetting) {
  FusionConfig config;
  config.left_sonars = {6, 7};  // the published text's naming
  config.right_sonars = {0, 1};
  const FusedInputs in =
      InputFusion(config).fuse(scan({1.2, 0.8, 5, 5, 5, 5, 2.5, 1.9}), std::nullopt, kNow);
  EXPECT_DOUBLE_EQ(in.left_front.value_m, 1.9);
  EXPECT_DOUBLE_EQ(in.right_front.value_m, 0.8);
}

TEST(InputFusion, WithoutStereoTheFrontIsTheNearestForwardSonar) {
  const FusedInputs in =
      InputFusion().fuse(scan({0.3, 0.3, 2.0, 1.4, 1.7, 2.2, 0.3, 0.3}), std::nullopt, kNow);
  EXPECT_DOUBLE_EQ(in.front.value_m, 1.4);
  EXPECT_EQ(in.front.source, Source::Sonar);
  EXPECT_EQ(in.stereo_seq, 0u);
}

TEST(InputFusion, NoEchoIsMaxRangeClampedToTheUniverse) {
  const FusedInputs in = InputFusion().fuse(clear_scan(), std::nullopt, kNow);
  EXPECT_DOUBLE_EQ(in.left_front.value_m, 3.0);
  EXPECT_DOUBLE_EQ(in.right_front.value_m, 3.0);
  EXPECT_DOUBLE_EQ(in.front.value_m, 3.0);
}

TEST(InputFusion, FreshStereoFeedsTheFront) {
  const FusedInputs in = InputFusion().fuse(clear_scan(), stereo(1.3), kNow);
  EXPECT_DOUBLE_EQ(in.front.value_m, 1.3);
  EXPECT_EQ(in.front.source, Source::Stereo);
  EXPECT_EQ(in.stereo_seq, 42u);
  EXPECT_TRUE(in.note.empty());
}

TEST(InputFusion, StaleStereoFallsBackToSonar) {
  const FusedInputs in =
      InputFusion().fuse(scan({5, 5, 5, 2.1, 5, 5, 5, 5}), stereo(1.3, 0.8), kNow);
  EXPECT_DOUBLE_EQ(in.front.value_m, 2.1);
  EXPECT_EQ(in.front.source, Source::Sonar);
  EXPECT_EQ(in.stereo_seq, 0u);
  EXPECT_NE(in.note.find("stale"), std::string::npos) << in.note;
}

TEST(InputFusion, StereoSeeingNothingFallsBackToSonar) {
  const FusedInputs in =
      InputFusion().fuse(scan({5, 5, 5, 2.1, 5, 5, 5, 5}), stereo(0, 0.05, false), kNow);
  EXPECT_EQ(in.front.source, Source::Sonar);
  EXPECT_DOUBLE_EQ(in.front.value_m, 2.1);
}

TEST(InputFusion, StereoInsideItsBlindZoneFallsBackToSonar) {
  const FusedInputs in = InputFusion().fuse(scan({5, 5, 5, 0.35, 5, 5, 5, 5}), stereo(0.3), kNow);
  EXPECT_EQ(in.front.source, Source::Sonar);
  EXPECT_DOUBLE_EQ(in.front.value_m, 0.35);
  EXPECT_NE(in.note.find("blind zone"), std::string::npos) << in.note;
}

TEST(InputFusion, SonarInsideTheCameraBlindZoneOverridesStereo) {
  // Stereo sees a wall 2 m away; something low and close is hidden from the camera.
  const FusedInputs in = InputFusion().fuse(scan({5, 5, 0.3, 5, 5, 5, 5, 5}), stereo(2.0), kNow);
  EXPECT_EQ(in.front.source, Source::Sonar);
  EXPECT_DOUBLE_EQ(in.front.value_m, 0.3);
}

TEST(InputFusion, StereoOutOfRangeOrInvalidFallsBackToSonar) {
  for (double bad : {3.5, double(NAN), double(INFINITY)}) {
    const FusedInputs in = InputFusion().fuse(scan({5, 5, 5, 1.0, 5, 5, 5, 5}), stereo(bad), kNow);
    EXPECT_EQ(in.front.source, Source::Sonar) << bad;
    EXPECT_DOUBLE_EQ(in.front.value_m, 1.0) << bad;
  }
}

TEST(InputFusion, StaleReadingsAreIgnored) {
  SonarSnapshot s = scan({0.5, 0.9, 5, 5, 5, 5, 5, 5});
  s.readings[1].age_s = 3.0;  // sonar 1 has not fired for a while
  FusedInputs in = InputFusion().fuse(s, std::nullopt, kNow);
  EXPECT_DOUBLE_EQ(in.left_front.value_m, 0.5);
  s.readings[0].age_s = 3.0;
  in = InputFusion().fuse(s, std::nullopt, kNow);
  EXPECT_EQ(in.left_front.source, Source::None);
  EXPECT_EQ(in.right_front.source, Source::Sonar);
}

TEST(InputFusion, ABrokenAgeCountsAsStaleAndClockJitterDoesNot) {
  // The safety policy refuses such a scan before fusion sees it; fusion alone must still not take
  // a reading stamped far in the future (or NaN) for the freshest one.
  SonarSnapshot s = scan({0.5, 0.9, 5, 5, 5, 5, 5, 5});
  s.readings[0].age_s = -0.7;
  s.readings[1].age_s = NAN;
  EXPECT_EQ(InputFusion().fuse(s, std::nullopt, kNow).left_front.source, Source::None);
  s.readings[0].age_s = -0.1;  // within the jitter the safety policy allows
  EXPECT_DOUBLE_EQ(InputFusion().fuse(s, std::nullopt, kNow).left_front.value_m, 0.5);
}

TEST(InputFusion, AllStaleMeansNoSources) {
  const FusedInputs in =
      InputFusion().fuse(scan({1, 1, 1, 1, 1, 1, 1, 1}, 5.0), std::nullopt, kNow);
  EXPECT_EQ(in.left_front.source, Source::None);
  EXPECT_EQ(in.right_front.source, Source::None);
  EXPECT_EQ(in.front.source, Source::None);
}

TEST(InputFusion, StaleForwardSonarsWithFreshStereoStillHaveAFront) {
  SonarSnapshot s = scan({1, 1, 1, 1, 1, 1, 1, 1});
  for (int i = 2; i <= 5; ++i)
    s.readings[i].age_s = 5.0;
  const FusedInputs in = InputFusion().fuse(s, stereo(1.7), kNow);
  EXPECT_EQ(in.front.source, Source::Stereo);
  EXPECT_DOUBLE_EQ(in.front.value_m, 1.7);
}

}  // namespace
}  // namespace pmesh::fuzzy

namespace pmesh::fuzzy {
namespace {

// The Pioneer 3-AT's front ring (services/arcos/README.md): x, y in metres, heading in degrees.
SonarSnapshot p3at_scan(std::array<double, 8> ranges) {
  constexpr double kPose[8][3] = {{0.147, 0.136, 90},   {0.193, 0.119, 50},   {0.227, 0.079, 30},
                                  {0.245, 0.027, 10},   {0.245, -0.027, -10}, {0.227, -0.079, -30},
                                  {0.193, -0.119, -50}, {0.147, -0.136, -90}};
  SonarSnapshot s = testing::scan(ranges);
  s.beam_width_rad = 30 * M_PI / 180;
  for (int i = 0; i < 8; ++i) {
    s.readings[i].x_m = kPose[i][0];
    s.readings[i].y_m = kPose[i][1];
    s.readings[i].heading_rad = kPose[i][2] * M_PI / 180;
  }
  return s;
}

TEST(InputFusion, CorridorWallsSeenByTheOuterForwardSonarsAreNotInFront) {
  // Centred in a 2 m corridor: sonars 2 and 5 see the walls at 1.3 m, 3 and 4 at 2.3 m.
  const FusedInputs in = InputFusion().fuse(p3at_scan({0.86, 0.97, 1.3, 2.3, 2.3, 1.3, 0.97, 0.86}),
                                            std::nullopt, testing::kNow);
  EXPECT_DOUBLE_EQ(in.front.value_m, 2.3);
  EXPECT_EQ(in.front.source, Source::Sonar);
  // Without the path filter it is the plain minimum.
  FusionConfig plain;
  plain.front_path_half_width_m = 0;
  EXPECT_DOUBLE_EQ(InputFusion(plain)
                       .fuse(p3at_scan({0.86, 0.97, 1.3, 2.3, 2.3, 1.3, 0.97, 0.86}), std::nullopt,
                             testing::kNow)
                       .front.value_m,
                   1.3);
}

TEST(InputFusion, AnOuterForwardSonarEchoInThePathIsTheFront) {
  const FusedInputs in =
      InputFusion().fuse(p3at_scan({5, 5, 0.4, 5, 5, 5, 5, 5}), std::nullopt, testing::kNow);
  EXPECT_DOUBLE_EQ(in.front.value_m, 0.4);
}

TEST(InputFusion, OnlyOffPathEchoesMeanTheFrontIsClear) {
  const FusedInputs in =
      InputFusion().fuse(p3at_scan({5, 5, 2.0, 5, 5, 2.0, 5, 5}), std::nullopt, testing::kNow);
  EXPECT_EQ(in.front.source, Source::Sonar);
  EXPECT_DOUBLE_EQ(in.front.value_m, 3.0);
}

}  // namespace
}  // namespace pmesh::fuzzy
