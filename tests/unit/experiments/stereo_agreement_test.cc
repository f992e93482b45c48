// StereoAgreement: results paired with the truth nearest their exposure, too-near and
// nothing-seen results counted apart, the error percentiles, the controller's stereo share.
#include "deploy/experiments/probe/stereo_agreement.h"

#include <gtest/gtest.h>

namespace pmesh::probe {
namespace {

constexpr int64_t kMs = 1'000'000;

TEST(StereoAgreement, PairsEachResultWithTheTruthNearestItsExposure) {
  StereoAgreement a;
  // Truth every 50 ms: the obstacle 2.0 m ahead at 0 ms, nearer by 1 cm a step.
  for (int i = 0; i <= 4; ++i)
    a.on_truth({i * 50 * kMs, true, 2.0 - 0.01 * i});
  a.on_result({.stamp_ns = 99 * kMs, .obstacle = true, .distance_m = 2.05});   // truth 1.98
  a.on_result({.stamp_ns = 151 * kMs, .obstacle = true, .distance_m = 1.90});  // truth 1.97
  // Not paired before truth has moved past the exposure; finish() pairs what waits.
  for (int i = 5; i <= 8; ++i)
    a.on_truth({i * 50 * kMs, true, 2.0 - 0.01 * i});
  a.finish();
  const StereoAgreementSummary s = a.summary();
  EXPECT_EQ(s.results, 2u);
  EXPECT_EQ(s.with_distance, 2u);
  EXPECT_EQ(s.paired, 2u);
  EXPECT_NEAR(s.error_median_m, 0.07, 1e-9);  // nearest rank of {0.07, 0.07}
  EXPECT_NEAR(s.error_p95_m, 0.07, 1e-9);
}

TEST(StereoAgreement, TooNearAndClearViewsAreCountedApartFromErrors) {
  StereoAgreement a;
  a.on_truth({0, false, 0});
  a.on_truth({50 * kMs, true, 0.45});
  a.on_result({.stamp_ns = 0, .obstacle = true, .distance_m = 3.0});  // truth saw nothing
  a.on_result({.stamp_ns = 50 * kMs, .obstacle = true, .too_near = true, .distance_m = 0.6});
  a.on_result({.stamp_ns = 50 * kMs, .obstacle = false});
  a.on_truth({200 * kMs, true, 0.45});
  a.finish();
  const StereoAgreementSummary s = a.summary();
  EXPECT_EQ(s.results, 3u);
  EXPECT_EQ(s.too_near, 1u);
  EXPECT_EQ(s.with_distance, 1u);
  EXPECT_EQ(s.truth_clear, 1u);
  EXPECT_EQ(s.paired, 0u);
  EXPECT_EQ(s.error_median_m, 0);  // nothing to compare: no error, not a made-up one
}

TEST(StereoAgreement, ResultsFarFromAnyTruthAreNotPaired) {
  StereoAgreement a;
  a.on_truth({0, true, 1.0});
  a.on_result({.stamp_ns = 2000 * kMs, .obstacle = true, .distance_m = 1.0});
  a.finish();
  EXPECT_EQ(a.summary().paired, 0u);
}

TEST(StereoAgreement, StereoStepShare) {
  StereoAgreement a;
  for (int i = 0; i < 10; ++i)
    a.on_step(i < 7);
  const StereoAgreementSummary s = a.summary();
  EXPECT_EQ(s.steps, 10u);
  EXPECT_EQ(s.stereo_steps, 7u);
  EXPECT_DOUBLE_EQ(s.stereo_step_share, 0.7);
}

}  // namespace
}  // namespace pmesh::probe
