// Accuracy on Middlebury's Aloe pair scaled to 640 px wide, with its ground truth.
#include <gtest/gtest.h>

#include "services/stereo_depth/disparity_accuracy.h"
#include "services/stereo_depth/stereo_pipeline.h"
#include "tests/unit/stereo_depth/test_data.h"

namespace pmesh::stereo {
namespace {

AccuracyFigures run_aloe(bool zero_mean, bool subpixel, bool lr, bool c2f, double edge_slope) {
  const std::string l = testing::data_file("aloeL.jpg"), r = testing::data_file("aloeR.jpg"),
                    gt = testing::data_file("aloeGT.png");
  if (l.empty() || r.empty() || gt.empty()) ADD_FAILURE() << "opencv-doc Aloe images missing";
  const MiddleburyPair aloe = load_middlebury(l, r, gt, 640);
  PipelineOptions o;
  o.matcher.zero_mean = zero_mean;
  o.matcher.subpixel = subpixel;
  o.matcher.lr_check = lr;
  o.matcher.coarse_to_fine = c2f;
  o.contours.max_edge_slope = edge_slope;
  // Aloe is already rectified: identity rectification.
  StereoPipeline pipeline(StereoCalibration::rectified(aloe.left.size(), 500, 0.1, 320, 277), o);
  const StereoResult& res = pipeline.process(aloe.left, aloe.right);
  return evaluate_matches(res.matches, res.contour_pixels, aloe.truth);
}

TEST(AloeAccuracy, RawCosineMatchesNearlyEverythingButOftenWrongly) {
  const AccuracyFigures f = run_aloe(false, false, false, false, 0);
  EXPECT_GT(f.matched_share(), 0.9);
  EXPECT_LT(f.within_share(), 0.85);
}

TEST(AloeAccuracy, BestModeReachesTheGoal) {
  const AccuracyFigures f = run_aloe(true, true, true, true, 2.0);
  EXPECT_GE(f.within_share(), 0.95);
  EXPECT_GE(f.matched_share(), 0.5);
  EXPECT_LT(f.mean_abs_error, 1.0);
}

TEST(AloeAccuracy, ZeroMeanWindowsFixMostOfIt) {
  const AccuracyFigures raw = run_aloe(false, false, false, false, 0);
  const AccuracyFigures ncc = run_aloe(true, false, false, false, 0);
  EXPECT_GT(ncc.within_share(), raw.within_share() + 0.1);
  EXPECT_GE(ncc.matched_share(), 0.5);
}

}  // namespace
}  // namespace pmesh::stereo
