// The camera's lateral offset (stereo-depth --camera-lateral): the left camera of a rig sits
// beside the robot's centre line, and the front region (within its half width of that line)
// must be judged from the line, not from the camera.
#include <gtest/gtest.h>

#include <vector>

#include "services/stereo_depth/front_distance_estimator.h"
#include "services/stereo_depth/stereo_calibration.h"

namespace pmesh::stereo {
namespace {

// f = 400 px, baseline 0.12 m: disparity 48 px is 1 m of camera depth, 400 px per metre there.
const StereoCalibration kRig = StereoCalibration::rectified({640, 480}, 400, 0.12, 319.5, 239.5);

// A post of matches at 1 m depth whose centre lies `camera_x_m` right of the left camera.
std::vector<Match> post_at(double camera_x_m) {
  const int centre = static_cast<int>(319.5 + camera_x_m * 400);
  std::vector<Match> m;
  for (int i = 0; i < 100; ++i)
    m.push_back({centre - 2 + i % 5, 220 + i / 5, 48.f, 0.95f});
  return m;
}

TEST(CameraLateral, ShiftsTheRobotFramePointToTheLeft) {
  const Triangulator centred(kRig.Q, CameraMount{0.45, 0.2, 0.0, 0.0});
  const Triangulator offset(kRig.Q, CameraMount{0.45, 0.2, 0.06, 0.0});
  const cv::Point3f a = centred.robot_point(219.5f, 239.5f, 48.f);
  const cv::Point3f b = offset.robot_point(219.5f, 239.5f, 48.f);
  EXPECT_NEAR(a.y, 0.25, 1e-5);  // 100 px left of the axis at 1 m
  EXPECT_NEAR(b.y - a.y, 0.06, 1e-6);
  EXPECT_NEAR(b.x, a.x, 1e-6);
  EXPECT_NEAR(b.z, a.z, 1e-6);
}

TEST(CameraLateral, FrontRegionIsCentredOnTheRobotNotOnTheCamera) {
  FrontRegion region;  // half width 0.4 m
  const FrontDistanceEstimator centred(region, Triangulator(kRig.Q, {0.45, 0.2, 0.0, 0.0}));
  const FrontDistanceEstimator offset(region, Triangulator(kRig.Q, {0.45, 0.2, 0.06, 0.0}));
  auto sees = [](FrontDistanceEstimator e, const std::vector<Match>& m) {
    return e.estimate(m, {640, 480}).obstacle;
  };
  // 0.37 m left of the camera: inside the region of a centred camera, but 0.43 m left of the
  // robot's centre line when the camera sits 0.06 m left of it.
  EXPECT_TRUE(sees(centred, post_at(-0.37)));
  EXPECT_FALSE(sees(offset, post_at(-0.37)));
  // 0.43 m right of the camera: beside a centred camera's path, but 0.37 m right of the line.
  EXPECT_FALSE(sees(centred, post_at(0.43)));
  EXPECT_TRUE(sees(offset, post_at(0.43)));
  const FrontDistance f =
      FrontDistanceEstimator(region, Triangulator(kRig.Q, {0.45, 0.2, 0.06, 0.0}))
          .estimate(post_at(0.43), {640, 480});
  EXPECT_NEAR(f.distance_m, 1.2, 0.01);  // 1 m of depth + 0.2 m forward mount
}

}  // namespace
}  // namespace pmesh::stereo
