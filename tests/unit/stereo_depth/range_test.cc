// The disparity range from the rig, "too near to measure", and the pipeline's warm-up.
#include <gtest/gtest.h>

#include "services/stereo_depth/stereo_pipeline.h"
#include "services/stereo_depth/stereo_presets.h"
#include "services/stereo_depth/synthetic_scene.h"

namespace pmesh::stereo {
namespace {

// A box 0.5 m wide standing on the floor, `distance` ahead of the robot (camera 0.4 m high,
// 0.1 m ahead of the robot's origin, f 400 px, baseline 0.12 m).
SyntheticPair box_at(double distance) {
  SyntheticScene scene;
  const CameraMount mount;
  scene.boxes.push_back(
      {-0.25, 0.25, mount.height_m - 0.5, mount.height_m, distance - mount.forward_m, {}});
  return render_scene(scene);
}

PipelineOptions best(double nearest_m) {
  PipelineOptions o;
  apply_preset("best", o);
  o.nearest_m = nearest_m;
  return o;
}

TEST(DisparityRange, FollowsFromTheRigAndTheNearestDistance) {
  const StereoCalibration c = StereoCalibration::rectified({640, 480}, 400, 0.12, 319.5, 239.5);
  EXPECT_EQ(max_disparity_for(c, 0.5, 0), 96);    // 400 x 0.12 / 0.5 = 96 exactly
  EXPECT_EQ(max_disparity_for(c, 0.7, 0), 69);    // 68.57 rounded up
  EXPECT_EQ(max_disparity_for(c, 0.01, 0), 320);  // at most half the width
  EXPECT_THROW(max_disparity_for(c, 0, 0), std::invalid_argument);
  StereoPipeline pipeline(c, best(0.5));
  EXPECT_EQ(pipeline.options().matcher.max_disparity, 96);
}

TEST(DisparityRange, AnObstacleNearerThanTheRangeIsTooNearNeverFar) {
  // Nearest distance 0.6 m (camera depth): 80 px. A box 0.5 m ahead of the robot is at 0.4 m
  // camera depth, 120 px (within the coarse level's look beyond, twice the range).
  const SyntheticPair near = box_at(0.5);
  StereoPipeline pipeline(near.calibration, best(0.6));
  ASSERT_EQ(pipeline.options().matcher.max_disparity, 80);
  const StereoResult& r = pipeline.process(near.left, near.right);
  EXPECT_TRUE(r.front.too_near) << r.front.beyond_range << " of " << r.stats.searched;
  EXPECT_TRUE(r.front.obstacle);
  EXPECT_GE(r.front.beyond_range, 12)
      << r.front.beyond_range << " of " << r.stats.searched << " matched " << r.stats.matched
      << " cluster " << r.front.cluster_size << " candidates " << r.front.candidates;
  // The reported distance is the nearest measurable one, an upper bound, about 0.6 + 0.1 m.
  EXPECT_NEAR(r.front.distance_m, 0.7, 0.05);
}

TEST(DisparityRange, AnObstacleInsideTheRangeIsMeasured) {
  const SyntheticPair far = box_at(1.5);
  StereoPipeline pipeline(far.calibration, best(0.6));
  const StereoResult& r = pipeline.process(far.left, far.right);
  EXPECT_FALSE(r.front.too_near) << r.front.beyond_range << " of " << r.stats.searched
                                 << " cluster " << r.front.cluster_size << " candidates "
                                 << r.front.candidates;
  ASSERT_TRUE(r.front.obstacle);
  EXPECT_NEAR(r.front.distance_m, 1.5, 0.075);
}

TEST(WarmUp, RunsAtConstructionUnlessTurnedOff) {
  const StereoCalibration c = StereoCalibration::rectified({320, 240}, 300, 0.1, 159.5, 119.5);
  StereoPipeline warm(c, best(0));
  EXPECT_EQ(warm.warm_ups(), 1);
  PipelineOptions o = best(0);
  o.warm_up = false;
  StereoPipeline cold(c, o);
  EXPECT_EQ(cold.warm_ups(), 0);
  // The warm-up leaves no trace in the results of real frames.
  const cv::Mat left = random_texture({320, 240}, 3), right = shifted(left, 11);
  const StereoResult& a = warm.process(left, right);
  const std::size_t matched = a.matches.size();
  EXPECT_EQ(cold.process(left, right).matches.size(), matched);
}

}  // namespace
}  // namespace pmesh::stereo
