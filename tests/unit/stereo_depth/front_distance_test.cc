// Triangulation, the robot frame, and the front distance with its outlier rejection.
#include <gtest/gtest.h>

#include <cmath>

#include "services/stereo_depth/front_distance_estimator.h"
#include "services/stereo_depth/stereo_pipeline.h"
#include "services/stereo_depth/synthetic_scene.h"

namespace pmesh::stereo {
namespace {

const StereoCalibration kRig = StereoCalibration::rectified({640, 480}, 400, 0.12, 319.5, 239.5);

TEST(Triangulator, DepthIsFocalTimesBaselineOverDisparity) {
  Triangulator t(kRig.Q, CameraMount{0.4, 0.1, 0.0, 0.0});
  const cv::Point3f c = t.camera_point(319.5f, 239.5f, 32.f);
  EXPECT_NEAR(c.z, 400 * 0.12 / 32, 1e-5);
  EXPECT_NEAR(c.x, 0, 1e-6);
  const cv::Point3f r = t.to_robot(c);
  EXPECT_NEAR(r.x, 0.1 + 1.5, 1e-5);
  EXPECT_NEAR(r.z, 0.4, 1e-6);
  // A point right of and below the optical axis is right (negative y) and lower in the robot frame.
  const cv::Point3f rb = t.robot_point(419.5f, 339.5f, 32.f);
  EXPECT_NEAR(rb.y, -100 * 1.5 / 400, 1e-5);
  EXPECT_NEAR(rb.z, 0.4 - 100 * 1.5 / 400, 1e-5);
  EXPECT_NEAR(t.disparity_at_depth(1.5), 32, 1e-4);
}

TEST(Triangulator, PitchTiltsTheOpticalAxisDown) {
  Triangulator t(kRig.Q, CameraMount{0.5, 0.0, 0.0, M_PI / 6});
  const cv::Point3f r = t.to_robot({0, 0, 2});
  EXPECT_NEAR(r.x, 2 * std::cos(M_PI / 6), 1e-5);
  EXPECT_NEAR(r.z, 0.5 - 2 * std::sin(M_PI / 6), 1e-5);
}

std::vector<Match> wall_of_matches(float disparity, int count) {
  std::vector<Match> m;
  for (int i = 0; i < count; ++i)
    m.push_back({300 + i % 40, 230 + i / 40, disparity, 0.95f});
  return m;
}

TEST(FrontDistance, OneStrayMatchDoesNotStopTheRobot) {
  const Triangulator t(kRig.Q, CameraMount{0.4, 0.1, 0.0, 0.0});
  std::vector<Match> matches = wall_of_matches(24.f, 200);  // 2 m camera depth
  matches.push_back({320, 240, 110.f, 0.99f});              // one stray match at 0.44 m
  FrontDistanceEstimator estimator(FrontRegion{}, t);
  const FrontDistance f = estimator.estimate(matches, {640, 480});
  ASSERT_TRUE(f.obstacle);
  EXPECT_NEAR(f.distance_m, 2.1, 0.01);
  EXPECT_NEAR(f.disparity_px, 24, 0.01);
  // Without the rejection (a cluster of one), the stray match would win.
  FrontRegion naive;
  naive.min_cluster = 1;
  FrontDistanceEstimator naive_estimator(naive, t);
  EXPECT_LT(naive_estimator.estimate(matches, {640, 480}).distance_m, 0.6);
}

TEST(FrontDistance, IgnoresWhatIsOutsideTheRegion) {
  const Triangulator t(kRig.Q, CameraMount{0.4, 0.1, 0.0, 0.0});
  FrontRegion region;
  region.max_forward_m = 3.0;
  FrontDistanceEstimator estimator(region, t);
  // Far away (5 m): beyond the range.
  EXPECT_FALSE(estimator.estimate(wall_of_matches(9.6f, 200), {640, 480}).obstacle);
  // Near, but far to the left (x = 10 px at 1 m depth is 0.77 m left): beside the path.
  std::vector<Match> side;
  for (int i = 0; i < 100; ++i)
    side.push_back({10 + i % 5, 200 + i / 5, 48.f, 0.95f});
  EXPECT_FALSE(estimator.estimate(side, {640, 480}).obstacle);
}

PipelineOptions best_options() {
  PipelineOptions o;
  o.matcher.zero_mean = true;
  o.matcher.subpixel = true;
  o.matcher.lr_check = true;
  o.matcher.coarse_to_fine = true;
  o.contours.max_edge_slope = 2.0;
  return o;
}

double front_distance_error(const PipelineOptions& o, double distance) {
  SyntheticScene scene;
  // A box 0.5 m wide and 0.5 m tall standing on the floor, `distance` ahead of the robot.
  scene.boxes.push_back(
      {-0.25, 0.25, o.mount.height_m - 0.5, o.mount.height_m, distance - o.mount.forward_m, {}});
  const SyntheticPair pair = render_scene(scene);
  StereoPipeline pipeline(pair.calibration, o);
  const StereoResult& r = pipeline.process(pair.left, pair.right);
  if (!r.front.obstacle) return 1e9;
  return std::abs(r.front.distance_m - distance) / distance;
}

TEST(FrontDistance, ObstacleOneAndAHalfMetresAheadWithinFivePercent) {
  EXPECT_LT(front_distance_error(best_options(), 1.5), 0.05);
  PipelineOptions ncc_lr;
  ncc_lr.matcher.zero_mean = true;
  ncc_lr.matcher.lr_check = true;
  ncc_lr.contours.max_edge_slope = 2.0;
  EXPECT_LT(front_distance_error(ncc_lr, 1.5), 0.05);
}

TEST(FrontDistance, BoxesFromHalfAMetreToThreeMetres) {
  for (double d : {0.5, 1.0, 2.0, 3.0})
    EXPECT_LT(front_distance_error(best_options(), d), 0.05) << d << " m";
}

}  // namespace
}  // namespace pmesh::stereo
