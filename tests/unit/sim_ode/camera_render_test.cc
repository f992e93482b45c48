// The simulated stereo camera: the world file's camera section, the rig's geometry against its
// true calibration (a fronto-parallel wall's disparity, a box corner's pixel), determinism, and
// the front-distance truth.
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <vector>

#include "sim_ode/camera/robot_body_pose.h"
#include "sim_ode/camera/scene_renderer.h"
#include "sim_ode/camera/sim_camera.h"
#include "sim_ode/camera/stereo_rig.h"
#include "sim_ode/front_distance_truth.h"
#include "sim_ode/simulation.h"
#include "sim_ode/world_loader.h"

namespace pmesh::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Pose3 robot_at(double x, double y, double yaw) {
  Pose3 p = Pose3::rotation({0, 0, 1}, yaw);
  p.t = {x, y, 0};
  return p;
}

TEST(CameraWorldFile, DefaultsWithoutASection) {
  const WorldSpec w = parse_world("name: x\n", "t.yaml");
  EXPECT_EQ(w.camera.width, 640);
  EXPECT_EQ(w.camera.height, 480);
  EXPECT_NEAR(w.camera.hfov, 60 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(w.camera.baseline, 0.12);
  EXPECT_DOUBLE_EQ(w.camera.height_above_floor, 0.45);
  EXPECT_GT(w.camera.pitch, 0);
  EXPECT_DOUBLE_EQ(w.camera.rate_hz, 10);
}

TEST(CameraWorldFile, ReadsEveryField) {
  const WorldSpec w = parse_world(R"(
camera:
  width: 320
  height: 240
  hfov_deg: 70
  baseline: 0.1
  mount: {forward: 0.15, lateral: 0.01, height: 0.5, pitch_deg: 3}
  distortion: [0, 0, 0, 0]
  right_misalignment: {yaw_deg: 0.1, pitch_deg: 0, roll_deg: -0.1, offset: [0.001, 0, 0]}
  noise: 0
  rate_hz: 15
  front_region: {min_forward: 0.1, max_range: 3, half_width: 0.3}
)",
                                  "t.yaml");
  EXPECT_EQ(w.camera.width, 320);
  EXPECT_NEAR(w.camera.hfov, 70 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(w.camera.forward, 0.15);
  EXPECT_NEAR(w.camera.pitch, 3 * kDeg, 1e-12);
  EXPECT_NEAR(w.camera.right_roll, -0.1 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(w.camera.right_offset[0], 0.001);
  EXPECT_DOUBLE_EQ(w.camera.noise_stddev, 0);
  EXPECT_DOUBLE_EQ(w.camera.rate_hz, 15);
  EXPECT_DOUBLE_EQ(w.camera.front_half_width, 0.3);
}

TEST(CameraWorldFile, ErrorsNameLineAndField) {
  auto message = [](const std::string& text) {
    try {
      parse_world(text, "w.yaml");
    } catch (const WorldFileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("name: a\ncamera:\n  baseline: wide\n"),
            "w.yaml:3: camera.baseline: expected a finite number within (0, 2] m, got 'wide'");
  EXPECT_EQ(message("camera:\n  mount: {height: 0.4, tilt: 3}\n"),
            "w.yaml:2: camera.mount.tilt: unknown field (expected one of: forward, lateral, "
            "height, pitch_deg)");
  EXPECT_EQ(message("camera:\n  distortion: [0.1, 0]\n"),
            "w.yaml:2: camera.distortion: expected 4 numbers [k1, k2, p1, p2]");
  EXPECT_EQ(message("camera:\n  width: 640.5\n"),
            "w.yaml:2: camera.width: expected a whole number of pixels from 16 to 4096");
  EXPECT_EQ(message("camera:\n  right_misalignment: {yaw_deg: 12}\n"),
            "w.yaml:2: camera.right_misalignment.yaw_deg: 12 is not a finite number within [-5, 5] "
            "degrees");
}

TEST(StereoRigModel, CamerasSitWhereTheSpecSays) {
  StereoRigSpec spec;
  const StereoRig rig(spec);
  const Vec3 l = rig.left().in_robot().t, r = rig.right().in_robot().t;
  EXPECT_NEAR(l[0], 0.2, 1e-12);
  EXPECT_NEAR(l[1], 0.06, 1e-12);
  EXPECT_NEAR(l[2], 0.45, 1e-12);
  EXPECT_NEAR(std::hypot(l[0] - r[0], l[1] - r[1], l[2] - r[2]), 0.12, 0.005);
  // The optical axis looks forward and a few degrees down.
  const Vec3 axis = rig.left().in_robot().rotate({0, 0, 1});
  EXPECT_NEAR(axis[0], std::cos(spec.pitch), 1e-12);
  EXPECT_NEAR(axis[2], -std::sin(spec.pitch), 1e-12);
  const stereo::StereoCalibration c = rig.calibration();
  EXPECT_NEAR(c.K1.at<double>(0, 0), 320 / std::tan(30 * kDeg), 1e-9);
  EXPECT_NEAR(cv::norm(c.T),
              std::hypot(0.12 + spec.right_offset[0], spec.right_offset[1], spec.right_offset[2]),
              1e-12);
  EXPECT_NEAR(c.baseline_m(), cv::norm(c.T), 1e-9);
}

// The camera rides on the chassis' true 3D pose: on the floor at the start pose, level.
TEST(StereoRigModel, RidesOnTheRobotsTrueBodyPose) {
  const WorldSpec world = load_world_file(PMESH_SOURCE_DIR "/sim_ode/worlds/corridor.yaml");
  Simulation sim(world);
  sim.run_for(0.5);
  const Pose3 robot = robot_frame_in_world(sim.robot());
  EXPECT_NEAR(robot.t[0], 0.7, 0.01);
  EXPECT_NEAR(robot.t[1], 0.0, 0.01);
  EXPECT_NEAR(robot.t[2], 0.0, 0.01);
  EXPECT_NEAR(robot.R[8], 1.0, 1e-3);  // z stays up
  const StereoRig rig(world.camera);
  const Vec3 camera = (robot * rig.left().in_robot()).t;
  EXPECT_NEAR(camera[2], 0.45, 0.01);
  EXPECT_NEAR(camera[0], 0.9, 0.01);
  // Pitched forward by 10 degrees about the robot's y axis, the optical axis dips 10 more.
  const Pose3 tilted = robot * Pose3::rotation({0, 1, 0}, 10 * kDeg);
  const Vec3 axis = (tilted * rig.left().in_robot()).rotate({0, 0, 1});
  EXPECT_NEAR(std::asin(-axis[2]), world.camera.pitch + 10 * kDeg, 1e-3);
}

// Exposures come at the rig's rate in simulated time, whatever the wall clock does: with
// wait_when_busy every one is rendered and handed to the sink in order.
TEST(SimCameraSchedule, ExposuresAtTheRateInSimulatedTime) {
  WorldSpec world = load_world_file(PMESH_SOURCE_DIR "/sim_ode/worlds/corridor.yaml");
  world.camera.width = 160;  // small images: this is about timing, not pictures
  world.camera.height = 120;
  world.camera.rate_hz = 20;
  Simulation sim(world);
  std::vector<StereoImages> got;
  std::mutex mutex;
  {
    SimCamera camera(world, {PixelFormat::Mono8, 1, true}, [&](const StereoImages& images) {
      std::lock_guard lock(mutex);
      got.push_back(images);
    });
    while (sim.sim_seconds() < 1.0 - 1e-9) {
      sim.run_for(0.01);  // the runner's slices
      camera.after_step(sim);
    }
    EXPECT_EQ(camera.frames_dropped(), 0u);
  }  // the destructor finishes the last frame
  ASSERT_EQ(got.size(), 20u);
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].index, i);
    EXPECT_NEAR(got[i].sim_time_s, 0.01 + 0.05 * static_cast<double>(i), 1e-9);
    EXPECT_EQ(got[i].left.size(), cv::Size(160, 120));
    if (i > 0) {
      EXPECT_GE(got[i].stamp_ns, got[i - 1].stamp_ns);
    }
  }
}

// A wall square to the cameras (rig pitch 0) at a known distance, rendered and rectified with the
// true calibration: SGBM's disparity at every pixel matches f B / Z of that pixel's ray.
TEST(SceneRendererGeometry, FrontoParallelWallGivesTheTrueDisparity) {
  for (const double wall_x : {1.2, 2.5}) {
    WorldSpec world = parse_world("walls:\n  - {name: w, from: [" + std::to_string(wall_x + 0.05) +
                                      ", -6], to: [" + std::to_string(wall_x + 0.05) +
                                      ", 6], thickness: 0.1, height: 3}\n",
                                  "wall.yaml");
    world.camera.pitch = 0;
    const StereoRig rig(world.camera);
    const SceneRenderer renderer(world, {3, 1.0});
    const Pose3 robot = robot_at(0, 0, 0);
    cv::Mat left, right;
    renderer.render(rig.left(), robot * rig.left().in_robot(), 0, PixelFormat::Mono8, left);
    renderer.render(rig.right(), robot * rig.right().in_robot(), 1, PixelFormat::Mono8, right);

    const stereo::StereoCalibration c = rig.calibration();
    cv::Mat m1x, m1y, m2x, m2y, rl, rr;
    cv::initUndistortRectifyMap(c.K1, c.D1, c.R1, c.P1, c.image_size, CV_32FC1, m1x, m1y);
    cv::initUndistortRectifyMap(c.K2, c.D2, c.R2, c.P2, c.image_size, CV_32FC1, m2x, m2y);
    cv::remap(left, rl, m1x, m1y, cv::INTER_LINEAR);
    cv::remap(right, rr, m2x, m2y, cv::INTER_LINEAR);
    auto sgbm = cv::StereoSGBM::create(0, 192, 7, 8 * 49, 32 * 49, 1, 0, 5, 0, 0,
                                       cv::StereoSGBM::MODE_SGBM);
    cv::Mat disparity16;
    sgbm->compute(rl, rr, disparity16);

    // The rectified left camera in the world: the left camera turned by R1^T.
    const double f = c.P1.at<double>(0, 0), cx = c.P1.at<double>(0, 2), cy = c.P1.at<double>(1, 2);
    const Pose3 left_world = robot * rig.left().in_robot();
    std::vector<double> errors;
    for (int v = 120; v < 360; v += 4) {
      for (int u = 240; u < 440; u += 4) {
        const short d16 = disparity16.at<short>(v, u);
        if (d16 <= 0) continue;
        const cv::Mat ray_rect = (cv::Mat_<double>(3, 1) << (u - cx) / f, (v - cy) / f, 1);
        const cv::Mat ray_left = c.R1.t() * ray_rect;
        const Vec3 d = left_world.rotate(
            {ray_left.at<double>(0), ray_left.at<double>(1), ray_left.at<double>(2)});
        const double z = (wall_x - left_world.t[0]) / d[0];  // depth along the rectified axis
        errors.push_back(d16 / 16.0 - f * c.baseline_m() / z);
      }
    }
    ASSERT_GT(errors.size(), 1500u) << "wall at " << wall_x;
    std::sort(errors.begin(), errors.end());
    const double median = errors[errors.size() / 2];
    EXPECT_LT(std::abs(median), 0.5) << "wall at " << wall_x << " m: median disparity error";
    // Most pixels, not just the median, are right.
    std::size_t close = 0;
    for (double e : errors)
      close += std::abs(e) < 0.5 ? 1 : 0;
    EXPECT_GT(close, errors.size() * 8 / 10) << "wall at " << wall_x;
    std::printf(
        "wall %.1f m from the robot: median disparity error %+.3f px, %.1f %% within 0.5 px\n",
        wall_x, median, 100.0 * static_cast<double>(close) / static_cast<double>(errors.size()));
  }
}

// The top front corner of a box, projected with the camera's intrinsics and distortion, lands
// where the rendered box's corner is, in both cameras.
TEST(SceneRendererGeometry, BoxCornerLandsAtItsProjection) {
  const WorldSpec world =
      parse_world("boxes:\n  - {name: b, center: [2.0, 0.3], size: [0.4, 0.4, 0.8]}\n", "b.yaml");
  const StereoRig rig(world.camera);
  const SceneRenderer renderer(world, {1, 0.0});
  const Pose3 robot = robot_at(0, 0, 0);
  const int16_t box_id = 1;
  for (const PinholeCamera* cam : {&rig.left(), &rig.right()}) {
    const Pose3 in_world = robot * cam->in_robot();
    cv::Mat image, ids;
    renderer.render(*cam, in_world, 0, PixelFormat::Mono8, image, &ids);
    const Vec3 corner = in_world.inverse().apply({1.8, 0.5, 0.8});  // front, left, top
    double u = 0, v = 0;
    ASSERT_TRUE(cam->project(corner, u, v));
    auto id_at = [&](double du, double dv) {
      return ids.at<int16_t>(static_cast<int>(std::lround(v + dv)),
                             static_cast<int>(std::lround(u + du)));
    };
    EXPECT_EQ(id_at(1.2, 1.2), box_id)
        << "inside, below right of the corner (" << u << ", " << v << ")";
    EXPECT_NE(id_at(-1.2, 1.2), box_id) << "left of the box's left edge";
    EXPECT_NE(id_at(1.2, -1.2), box_id) << "above the box's top edge";
    EXPECT_NE(id_at(-1.2, -1.2), box_id);
  }
}

TEST(SceneRendererDeterminism, SameSeedSameImagesOtherKeyOtherNoise) {
  const WorldSpec world = load_world_file(PMESH_SOURCE_DIR "/sim_ode/worlds/corridor.yaml");
  const StereoRig rig(world.camera);
  const SceneRenderer a(world, {7, 2.0}), b(world, {7, 2.0});
  const Pose3 cam = robot_at(1.0, 0.1, 0.1) * rig.left().in_robot();
  cv::Mat ia, ib, ic;
  a.render(rig.left(), cam, 5, PixelFormat::Bgr8, ia);
  b.render(rig.left(), cam, 5, PixelFormat::Bgr8, ib);
  EXPECT_EQ(cv::norm(ia, ib, cv::NORM_INF), 0);
  a.render(rig.left(), cam, 6, PixelFormat::Bgr8, ic);
  EXPECT_GT(cv::norm(ia, ic, cv::NORM_L1), 0);
  // Noise only: the images agree to a few grey levels on average.
  EXPECT_LT(cv::norm(ia, ic, cv::NORM_L1) / static_cast<double>(ia.total() * 3), 4.0);
}

TEST(SceneRendererShading, EverySurfaceIsTexturedAndTheSkyIsPlain) {
  const WorldSpec world = load_world_file(PMESH_SOURCE_DIR "/sim_ode/worlds/corridor.yaml");
  const StereoRig rig(world.camera);
  const SceneRenderer renderer(world, {1, 0.0});
  cv::Mat image, ids;
  renderer.render(rig.left(), robot_at(0.7, 0, 0) * rig.left().in_robot(), 0, PixelFormat::Mono8,
                  image, &ids);
  // The cabinet (box index 4: after the four walls) fills the left of the view, with texture.
  const cv::Mat cabinet = ids == 5;
  ASSERT_GT(cv::countNonZero(cabinet), 20000);
  cv::Scalar mean, stddev;
  cv::meanStdDev(image, mean, stddev, cabinet);
  EXPECT_GT(stddev[0], 15);
  cv::meanStdDev(image, mean, stddev, ids == SceneRenderer::kSky);
  EXPECT_LT(stddev[0], 0.5);
  cv::meanStdDev(image, mean, stddev, ids == SceneRenderer::kFloor);
  EXPECT_GT(stddev[0], 5);
}

TEST(FrontDistanceTruth, NearestObstacleAheadInTheRegion) {
  const WorldSpec world = load_world_file(PMESH_SOURCE_DIR "/sim_ode/worlds/corridor.yaml");
  const FrontRegionSpec region;  // 0.05..3.5 m, half width 0.4
  // Facing the bin (centre 5.5, -0.6, radius 0.25) from 1.5 m before its face.
  auto d = true_front_distance(world, {3.75, -0.5, 0}, region);
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, 1.5, 1e-9);
  // Beside the bin's centre line, the strip's edge cuts the disc behind its front.
  // (strip edge at y = -0.45, 0.15 from the centre: the chord there reaches 0.2 m forward of it)
  d = true_front_distance(world, {3.75, -0.05, 0}, region);
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, 5.5 - 0.2 - 3.75, 1e-9);
  // Down the middle at the start: the cabinet (x from 2.75, y from 0.2) is in the strip.
  d = true_front_distance(world, {0.7, 0, 0}, region);
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, 2.75 - 0.7, 1e-9);
  // Facing the end wall from 2 m.
  d = true_front_distance(world, {10.0, 0.4, 0}, region);
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, 2.0, 1e-9);
  // Nothing within 3.5 m.
  EXPECT_FALSE(true_front_distance(world, {6.2, -0.4, 0}, region));
  // Turned towards a side wall 0.9 m away.
  d = true_front_distance(world, {6.5, 0.1, std::numbers::pi / 2}, region);
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, 0.9, 1e-9);
}

}  // namespace
}  // namespace pmesh::sim
