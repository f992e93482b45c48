// stereo-camera -> StereoFrame -> stereo-depth -> StereoObstacle, over real DDS, from an image
// sequence and from a side-by-side video file written in the test (there is no camera here).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>
#include <vector>

#include "StereoObstacle.h"
#include "idl/runtime/reader.h"
#include "services/stereo_depth/synthetic_scene.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;
using pmesh::testing::ChildProcess;

// A box 1.5 m ahead of the robot.
stereo::SyntheticPair box_pair() {
  stereo::SyntheticScene scene;
  scene.boxes.push_back({-0.25, 0.25, 0.4 - 0.5, 0.4, 1.4, {}});
  return stereo::render_scene(scene);
}

std::vector<std::string> depth_args(const std::string& robot, const std::string& calibration) {
  return {pmesh::testing::program("stereo-depth"),
          "--domain",
          std::to_string(pmesh::testing::test_domain()),
          "--robot",
          robot,
          "--calibration",
          calibration,
          "--camera-height",
          "0.4",
          "--camera-forward",
          "0.1"};
}

std::vector<std::string> camera_args(const std::string& robot, std::vector<std::string> more) {
  std::vector<std::string> a = {pmesh::testing::program("stereo-camera"),
                                "--domain",
                                std::to_string(pmesh::testing::test_domain()),
                                "--robot",
                                robot,
                                "--rate",
                                "5",
                                "--loop"};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// The first StereoObstacle with an obstacle, within a minute.
std::optional<float> obstacle_distance(Reader<pmesh_StereoObstacle>& reader) {
  const auto until = std::chrono::steady_clock::now() + 60s;
  std::optional<float> got;
  while (!got && std::chrono::steady_clock::now() < until) {
    reader.take_each(
        [&](const pmesh_StereoObstacle& o, const dds_sample_info_t&) {
          if (o.obstacle) got = o.front_distance_m;
        },
        200ms);
  }
  return got;
}

TEST(StereoCamera, ImageSequenceThroughTheMeshGivesTheObstacle) {
  const std::string robot = "stereo-cam-seq";
  const std::string dir = pmesh::testing::temp_dir(robot);
  const stereo::SyntheticPair pair = box_pair();
  for (int i = 0; i < 3; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "/left_%03d.png", i);
    cv::imwrite(dir + name, pair.left);
    std::snprintf(name, sizeof name, "/right_%03d.png", i);
    cv::imwrite(dir + name, pair.right);
  }
  pair.calibration.save(dir + "/calibration.yml");
  Participant participant(pmesh::testing::test_participant_config(robot));
  Reader<pmesh_StereoObstacle> reader(participant, {.qos = std::nullopt, .robot = robot});
  ChildProcess depth(depth_args(robot, dir + "/calibration.yml"));
  ChildProcess camera(
      camera_args(robot, {"--left", dir + "/left_%03d.png", "--right", dir + "/right_%03d.png",
                          "--encoding", "jpeg", "--quality", "95", "--gray"}));
  const auto d = obstacle_distance(reader);
  ASSERT_TRUE(d.has_value()) << camera.stderr_text() << depth.stderr_text();
  EXPECT_NEAR(*d, 1.5, 0.075);
  EXPECT_TRUE(camera.running()) << camera.stderr_text();
}

TEST(StereoCamera, SideBySideVideoFileThroughTheMeshGivesTheObstacle) {
  const std::string robot = "stereo-cam-video";
  const std::string dir = pmesh::testing::temp_dir(robot);
  const stereo::SyntheticPair pair = box_pair();
  pair.calibration.save(dir + "/calibration.yml");
  cv::Mat both, bgr;
  cv::hconcat(pair.left, pair.right, both);
  cv::cvtColor(both, bgr, cv::COLOR_GRAY2BGR);
  const std::string video = dir + "/pair.avi";
  {
    cv::VideoWriter writer(video, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                           5, bgr.size());
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 5; ++i)
      writer.write(bgr);
  }
  Participant participant(pmesh::testing::test_participant_config(robot));
  Reader<pmesh_StereoObstacle> reader(participant, {.qos = std::nullopt, .robot = robot});
  ChildProcess depth(depth_args(robot, dir + "/calibration.yml"));
  ChildProcess camera(camera_args(robot, {"--left", video, "--side-by-side", "--encoding", "png"}));
  const auto d = obstacle_distance(reader);
  ASSERT_TRUE(d.has_value()) << camera.stderr_text() << depth.stderr_text();
  EXPECT_NEAR(*d, 1.5, 0.075);
}

TEST(StereoCamera, AMissingSourceIsAClearErrorAndAMissingCameraIsRetried) {
  const auto r = pmesh::testing::run_program(
      {pmesh::testing::program("stereo-camera"), "--domain",
       std::to_string(pmesh::testing::test_domain()), "--left", "/nonexistent/left_%03d.png",
       "--right", "/nonexistent/right_%03d.png"},
      60s);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE((r.out + r.err).find("/nonexistent/left_%03d.png"), std::string::npos) << r.err;
  // A device that does not exist: reported and retried, the program keeps running.
  ChildProcess camera({pmesh::testing::program("stereo-camera"), "--domain",
                       std::to_string(pmesh::testing::test_domain()), "--left", "/dev/video97",
                       "--right", "/dev/video98"});
  // Wait for the report (an event, not a time), then check it is still running.
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (camera.stderr_text().find("reopen") == std::string::npos &&
         std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(100ms);
  EXPECT_NE(camera.stderr_text().find("reopen"), std::string::npos) << camera.stderr_text();
  EXPECT_TRUE(camera.running()) << camera.stderr_text();
}

}  // namespace
}  // namespace pmesh
