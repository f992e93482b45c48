// A stereo result "too near to measure" makes the front near, never a far distance.
#include <gtest/gtest.h>

#include "services/fuzzy_controller/input_fusion.h"
#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

using testing::clear_scan;
using testing::kNow;
using testing::scan;
using testing::stereo;

StereoSnapshot too_near(double reported_m, double age_s = 0.05) {
  StereoSnapshot s = stereo(reported_m, age_s);
  s.too_near = true;
  return s;
}

TEST(InputFusionTooNear, TooNearIsTheBlindZoneEvenWithClearSonars) {
  // The distance field says 2.5 m (a stale upper bound, or garbage): it must not count.
  const FusedInputs in = InputFusion().fuse(clear_scan(), too_near(2.5), kNow);
  EXPECT_DOUBLE_EQ(in.front.value_m, FusionConfig{}.stereo_blind_zone_m);
  EXPECT_EQ(in.front.source, Source::Stereo);
  EXPECT_EQ(in.stereo_seq, 42u);
  EXPECT_NE(in.note.find("too near"), std::string::npos) << in.note;
}

TEST(InputFusionTooNear, ANearerSonarEchoWins) {
  const FusedInputs in = InputFusion().fuse(scan({5, 5, 5, 0.25, 5, 5, 5, 5}), too_near(0.4), kNow);
  EXPECT_DOUBLE_EQ(in.front.value_m, 0.25);
  EXPECT_EQ(in.front.source, Source::Sonar);
}

TEST(InputFusionTooNear, StaleTooNearFallsBackToSonar) {
  const FusedInputs in =
      InputFusion().fuse(scan({5, 5, 5, 2.1, 5, 5, 5, 5}), too_near(0.4, 0.8), kNow);
  EXPECT_DOUBLE_EQ(in.front.value_m, 2.1);
  EXPECT_EQ(in.front.source, Source::Sonar);
}

}  // namespace
}  // namespace pmesh::fuzzy
