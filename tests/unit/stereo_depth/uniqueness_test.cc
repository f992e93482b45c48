// The matcher's uniqueness test and the repetitive-texture scenes it is judged on.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "services/stereo_depth/disparity_accuracy.h"
#include "services/stereo_depth/stereo_pipeline.h"
#include "services/stereo_depth/stereo_presets.h"
#include "services/stereo_depth/synthetic_scene.h"
#include "services/stereo_depth/window_matcher.h"

namespace pmesh::stereo {
namespace {

// Vertical stripes of `period` pixels (exactly periodic along every row).
cv::Mat stripes(cv::Size size, int period) {
  cv::Mat m(size, CV_8UC1);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x)
      m.at<uchar>(y, x) = cv::saturate_cast<uchar>(
          128 + 90 * std::clamp(3 * std::sin(2 * M_PI * x / period), -1.0, 1.0));
  }
  return m;
}

MatcherOptions best_options(bool coarse_to_fine, float uniqueness) {
  MatcherOptions o;
  o.max_disparity = 63;
  o.zero_mean = o.subpixel = o.lr_check = true;
  o.coarse_to_fine = coarse_to_fine;
  o.uniqueness = uniqueness;
  return o;
}

std::vector<cv::Point> row_pixels(int y, int from, int to) {
  std::vector<cv::Point> p;
  for (int x = from; x < to; x += 3)
    p.emplace_back(x, y);
  return p;
}

TEST(Uniqueness, ExactlyPeriodicRowsAreAmbiguousAtBothLevels) {
  const cv::Mat left = stripes({320, 120}, 14);
  const cv::Mat right = shifted(left, 9);
  for (const bool c2f : {false, true}) {
    // Without the left-right check, which rejects many of them too (its search back finds
    // another period), to see the test alone.
    MatcherOptions o = best_options(c2f, 0);
    o.lr_check = false;
    WindowMatcher without(o);
    without.set_images(left, right);
    o.uniqueness = kBestUniqueness;
    WindowMatcher with(o);
    with.set_images(left, right);
    const std::vector<cv::Point> pixels = row_pixels(60, 80, 300);
    std::vector<Match> m0, m1;
    MatchStats s0, s1;
    without.match(pixels, m0, &s0);
    with.match(pixels, m1, &s1);
    EXPECT_GT(m0.size(), pixels.size() / 2) << "coarse_to_fine " << c2f;
    EXPECT_EQ(m1.size(), 0u) << "coarse_to_fine " << c2f;
    EXPECT_EQ(s1.ambiguous, s1.searched - s1.below_threshold - s1.flat) << c2f;
  }
}

TEST(Uniqueness, RandomTextureKeepsItsMatches) {
  const cv::Mat left = random_texture({320, 120}, 5);
  const cv::Mat right = shifted(left, 17);
  for (const bool c2f : {false, true}) {
    WindowMatcher with(best_options(c2f, kBestUniqueness));
    with.set_images(left, right);
    const std::vector<cv::Point> pixels = row_pixels(60, 80, 300);
    std::vector<Match> matches;
    with.match(pixels, matches);
    EXPECT_GT(matches.size(), pixels.size() * 9 / 10) << c2f;
    for (const Match& m : matches)
      EXPECT_NEAR(m.disparity, 17, 0.5) << c2f;
  }
}

TEST(Uniqueness, BadMarginIsAnError) {
  MatcherOptions o;
  o.uniqueness = -1;
  EXPECT_THROW(WindowMatcher{o}, std::invalid_argument);
}

TEST(Uniqueness, PresetsSetItInBestOnly) {
  PipelineOptions o;
  apply_preset("best", o);
  EXPECT_EQ(o.matcher.uniqueness, kBestUniqueness);
  apply_preset("published", o);
  EXPECT_EQ(o.matcher.uniqueness, 0.f);
  EXPECT_FALSE(o.matcher.zero_mean);
  EXPECT_THROW(apply_preset("fastest", o), std::invalid_argument);
}

TEST(PeriodicScenes, GroundTruthIsExactAndTheBestPresetHasNoMoreGrossErrorsThanStereoBM) {
  const std::vector<NamedScene> scenes = periodic_scenes();
  ASSERT_GE(scenes.size(), 8u);
  // Stripes 16 px: the pair is the left view warped by its own ground truth, checked on the
  // noise-free rendering, then the matcher against StereoBM on the same contour pixels.
  SyntheticScene scene = scenes[2].scene;
  scene.camera_noise = 0;
  const SyntheticPair exact = render_scene(scene);
  int checked = 0;
  for (int y = 100; y < 380; y += 40) {
    for (int x = 100; x < 540; x += 17) {
      const float d = exact.disparity.at<float>(y, x);
      const int xr = static_cast<int>(std::lround(x - d));
      if (std::abs(d - std::round(d)) > 0.01 || xr < 0 || d < 20)
        continue;  // the box: never occluded
      // Only where the neighbourhood has the same depth (no occlusion edge).
      if (exact.disparity.at<float>(y, x - 2) != d || exact.disparity.at<float>(y, x + 2) != d)
        continue;
      EXPECT_NEAR(exact.left.at<uchar>(y, x), exact.right.at<uchar>(y, xr), 1) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);

  const SyntheticPair pair = render_scene(scenes[2].scene);
  PipelineOptions o;
  apply_preset("best", o);
  StereoPipeline pipeline(pair.calibration, o);
  const StereoResult& r = pipeline.process(pair.left, pair.right);
  cv::Mat d16;
  cv::StereoBM::create(128, 15)->compute(pair.left, pair.right, d16);
  const AccuracyFigures bm = evaluate_dense(dense_to_float(d16), r.contour_pixels, pair.disparity);
  const AccuracyFigures best = evaluate_matches(r.matches, r.contour_pixels, pair.disparity);
  EXPECT_LE(best.gross, bm.gross);
  EXPECT_GT(best.matched, 0u);
}

}  // namespace
}  // namespace pmesh::stereo
