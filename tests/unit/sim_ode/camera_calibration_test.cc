// Calibrating the simulated rig like a real one: every rendered chessboard is found, and
// stereo-calibrate's method (pmesh_stereo's calibrate_stereo) recovers the rig's true
// calibration. And stereo-depth's pipeline on rendered corridor frames measures the true front
// distance.
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include <unistd.h>

#include "services/stereo_depth/chessboard_calibrator.h"
#include "services/stereo_depth/stereo_pipeline.h"
#include "sim_ode/camera/chessboard_renderer.h"
#include "sim_ode/camera/scene_renderer.h"
#include "sim_ode/camera/stereo_rig.h"
#include "sim_ode/front_distance_truth.h"
#include "sim_ode/world_loader.h"

namespace pmesh::sim {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(ChessboardCalibration, StereoCalibrateRecoversTheTrueRig) {
  const WorldSpec world = parse_world("name: empty\n", "empty.yaml");
  const StereoRig rig(world.camera);
  const fs::path dir = temp_dir("pmesh_chessboards");
  const auto files = write_chessboard_set(rig, 14, dir.string(), 3);
  ASSERT_EQ(files.size(), 14u);
  ASSERT_TRUE(fs::exists(dir / "pairs.xml"));
  ASSERT_TRUE(fs::exists(dir / "true_calibration.yml"));

  // Every board is found (as stereo-calibrate looks for it).
  for (const auto& f : files) {
    for (const std::string& path : {f.left, f.right}) {
      const cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);
      std::vector<cv::Point2f> corners;
      EXPECT_TRUE(cv::findChessboardCorners(
          image, {9, 6}, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
          << path;
    }
  }

  stereo::CalibrationInput input;
  input.square_size_m = ChessboardSpec{}.square_m;
  input.pairs = stereo::read_image_list((dir / "pairs.xml").string());
  const stereo::CalibrationReport report = stereo::calibrate_stereo(input);
  EXPECT_EQ(report.used_pairs(), 14);
  const stereo::StereoCalibration truth =
      stereo::StereoCalibration::load((dir / "true_calibration.yml").string());
  const stereo::StereoCalibration& got = report.calibration;
  auto rel = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
  std::printf("stereo RMS %.3f px; fx %.2f / %.2f (true %.2f); baseline %.5f (true %.5f)\n",
              report.rms_px, got.K1.at<double>(0, 0), got.K2.at<double>(0, 0),
              truth.K1.at<double>(0, 0), cv::norm(got.T), cv::norm(truth.T));
  EXPECT_LT(report.rms_px, 0.3);
  EXPECT_LT(rel(got.K1.at<double>(0, 0), truth.K1.at<double>(0, 0)), 0.005);
  EXPECT_LT(rel(got.K1.at<double>(1, 1), truth.K1.at<double>(1, 1)), 0.005);
  EXPECT_LT(rel(got.K2.at<double>(0, 0), truth.K2.at<double>(0, 0)), 0.005);
  EXPECT_LT(rel(got.K2.at<double>(1, 1), truth.K2.at<double>(1, 1)), 0.005);
  EXPECT_LT(rel(cv::norm(got.T), cv::norm(truth.T)), 0.01);
  EXPECT_LT(rel(got.baseline_m(), truth.baseline_m()), 0.01);
  fs::remove_all(dir);
}

// The robot in the corridor facing an obstacle at known distances: stereo-depth's pipeline (best
// mode, the rig's true calibration and mount) measures the front distance within 5 %.
TEST(StereoOnRenderedFrames, FrontDistanceWithinFivePercent) {
  const WorldSpec world = load_world_file(PMESH_SOURCE_DIR "/sim_ode/worlds/corridor.yaml");
  const StereoRig rig(world.camera);
  const SceneRenderer renderer(world, {1, world.camera.noise_stddev});
  const StereoRigSpec& cam = world.camera;
  stereo::PipelineOptions options;
  options.matcher.zero_mean = true;  // stereo-depth --mode best
  options.matcher.subpixel = true;
  options.matcher.lr_check = true;
  options.matcher.coarse_to_fine = true;
  options.contours.max_edge_slope = 2.0;
  options.nearest_m = 0.4;  // as stereo-depth: the disparity range follows from the rig
  options.mount.height_m = cam.height_above_floor;
  options.mount.forward_m = cam.forward;
  options.mount.lateral_m = cam.lateral + cam.baseline / 2;  // the left camera's centre
  options.mount.pitch_rad = cam.pitch;
  options.front.max_forward_m = cam.front_max_range;
  options.front.half_width_m = cam.front_half_width;
  stereo::StereoPipeline pipeline(rig.calibration(), options);

  // Facing the bin (x 5.25 at its front, centre y -0.6) and the end wall (x 12), from 0.5 to 3 m.
  // 0.5 m ahead is 0.3 m from the cameras, nearer than stereo-depth's --nearest 0.4.
  struct Target {
    double face_x, y;
  };
  for (const Target target : {Target{5.25, -0.55}, Target{12.0, 0.4}}) {
    for (const double distance : {0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0}) {
      const Pose2D pose{target.face_x - distance, target.y, 0};
      const auto truth = true_front_distance(
          world, pose, {cam.front_min_forward, cam.front_max_range, cam.front_half_width});
      ASSERT_TRUE(truth);
      Pose3 robot = Pose3::rotation({0, 0, 1}, pose.theta);
      robot.t = {pose.x, pose.y, 0};
      cv::Mat left, right;
      renderer.render(rig.left(), robot * rig.left().in_robot(), 0, PixelFormat::Mono8, left);
      renderer.render(rig.right(), robot * rig.right().in_robot(), 1, PixelFormat::Mono8, right);
      const stereo::StereoResult& result = pipeline.process(left, right);
      if (!result.front.obstacle) {
        // The plain end wall 0.5 m ahead fills the view with no edge at all: nothing to match,
        // so no result, and the controller takes its front from the sonar (input_fusion.cc).
        // Never a wrong distance: a blank view is the only excuse for no result.
        std::printf("target x %.2f, true %.3f m: no result, %zu contour pixels in view\n",
                    target.face_x, *truth, result.stats.searched);
        EXPECT_LT(result.stats.searched, 50u) << "target " << target.face_x << " at " << distance;
        EXPECT_LE(distance, 0.5) << "no result at " << distance << " m";
        continue;
      }
      if (result.front.too_near) {
        // A plain wall 0.5 m ahead is 0.3 m from the cameras, nearer than the disparity range
        // reaches: reported as too near to measure (the controller takes that as near), with
        // the nearest distance measurable as an upper bound, never a wrong far distance.
        std::printf("target x %.2f, true %.3f m: too near to measure (beyond %.3f m), %d points\n",
                    target.face_x, *truth, result.front.distance_m, result.front.beyond_range);
        EXPECT_LE(*truth, result.front.distance_m) << "target " << target.face_x;
        EXPECT_LE(distance, 0.5) << "too near at " << distance << " m";
        continue;
      }
      const double error = (result.front.distance_m - *truth) / *truth;
      std::printf("target x %.2f, true %.3f m: stereo %.3f m (%+.1f %%), cluster %d of %d\n",
                  target.face_x, *truth, result.front.distance_m, 100 * error,
                  result.front.cluster_size, result.front.candidates);
      EXPECT_LT(std::abs(error), 0.05) << "target " << target.face_x << " at " << distance;
    }
  }
}

}  // namespace
}  // namespace pmesh::sim
