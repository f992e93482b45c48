// stereo-camera -> StereoFrame -> stereo-depth -> StereoObstacle, over real DDS, from an image
// sequence and from a side-by-side video file written in the test (there is no camera here).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "ServiceStatus.h"
#include "StereoFrame.h"
#include "StereoObstacle.h"
#include "idl/runtime/reader.h"
#include "services/stereo_depth/synthetic_scene.h"
#include "tests/integration/stereo_depth/stereo_depth_argv.h"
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

using pmesh::testing::stereo_depth_argv;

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
  ChildProcess depth(stereo_depth_argv(robot, dir + "/calibration.yml"));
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
  ChildProcess depth(stereo_depth_argv(robot, dir + "/calibration.yml"));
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

// A short image sequence of 320x240 pairs (the box pair at half size) in `dir`.
void write_small_sequence(const std::string& dir, int count) {
  const stereo::SyntheticPair pair = box_pair();
  cv::Mat l, r;
  cv::resize(pair.left, l, {320, 240}, 0, 0, cv::INTER_AREA);
  cv::resize(pair.right, r, {320, 240}, 0, 0, cv::INTER_AREA);
  for (int i = 0; i < count; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "/left_%03d.png", i);
    cv::imwrite(dir + name, l);
    std::snprintf(name, sizeof name, "/right_%03d.png", i);
    cv::imwrite(dir + name, r);
  }
}

std::vector<std::string> sequence_camera(const std::string& robot, const std::string& dir,
                                         std::vector<std::string> more) {
  std::vector<std::string> a = {pmesh::testing::program("stereo-camera"),
                                "--domain",
                                std::to_string(pmesh::testing::test_domain()),
                                "--robot",
                                robot,
                                "--left",
                                dir + "/left_%03d.png",
                                "--right",
                                dir + "/right_%03d.png"};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

struct FrameSeen {
  uint64_t seq;
  int64_t stamp_ns;
  uint32_t width, height, step, left_bytes;
};

TEST(StereoCamera, WidthHeightAndRateOnAnImageSequence) {
  const std::string robot = "stereo-cam-size";
  const std::string dir = pmesh::testing::temp_dir(robot);
  constexpr int kFrames = 8;
  constexpr double kRate = 8;
  write_small_sequence(dir, kFrames);
  Participant participant(pmesh::testing::test_participant_config(robot));
  Reader<pmesh_StereoFrame> reader(participant, {.qos = std::nullopt, .robot = robot});
  const int64_t before_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                std::chrono::system_clock::now().time_since_epoch())
                                .count();
  // Asked 640x480 of a 320x240 source (same aspect ratio): scaled to it, paced at 8 Hz. Looped,
  // so that frames written before this reader matched (best effort: gone) do not matter on a
  // slow machine: the test takes the first kFrames that arrive.
  ChildProcess camera(sequence_camera(
      robot, dir, {"--width", "640", "--height", "480", "--rate", "8", "--gray", "--loop"}));
  std::vector<FrameSeen> frames;
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (frames.size() < kFrames && std::chrono::steady_clock::now() < until) {
    reader.take_each(
        [&](const pmesh_StereoFrame& f, const dds_sample_info_t& info) {
          if (!info.valid_data) return;
          frames.push_back({f.seq, f.stamp_ns, f.width, f.height, f.step, f.left._length});
        },
        200ms);
  }
  ASSERT_GE(frames.size(), static_cast<std::size_t>(kFrames)) << camera.stderr_text();
  const int64_t after_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::system_clock::now().time_since_epoch())
                               .count();
  std::sort(frames.begin(), frames.end(),
            [](const FrameSeen& a, const FrameSeen& b) { return a.seq < b.seq; });
  frames.resize(kFrames);  // one take may bring more
  for (const FrameSeen& f : frames) {
    EXPECT_EQ(f.width, 640u);
    EXPECT_EQ(f.height, 480u);
    EXPECT_EQ(f.step, 640u);  // gray, raw
    EXPECT_EQ(f.left_bytes, 640u * 480u);
    // Stamped at capture, on the system clock.
    EXPECT_GE(f.stamp_ns, before_ns);
    EXPECT_LE(f.stamp_ns, after_ns);
  }
  // Paced at the rate: frame k is grabbed no earlier than k periods after the loop started
  // (the first grab itself may come a little after that start), never faster. The stamps
  // increase with the sequence numbers.
  std::vector<double> gaps;
  for (int i = 1; i < kFrames; ++i) {
    EXPECT_GT(frames[i].stamp_ns, frames[i - 1].stamp_ns);
    gaps.push_back(1e-9 * static_cast<double>(frames[i].stamp_ns - frames[i - 1].stamp_ns));
  }
  const double span = 1e-9 * static_cast<double>(frames.back().stamp_ns - frames[0].stamp_ns);
  EXPECT_GE(span, (kFrames - 1.5) / kRate);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  std::printf("stereo-camera at --rate %.0f: %d frames over %.3f s, median gap %.3f s\n", kRate,
              kFrames, span, gaps[gaps.size() / 2]);
}

TEST(StereoCamera, ASourceThatCannotGiveTheAskedSizeIsSentAsItIsAndReported) {
  const std::string robot = "stereo-cam-badsize";
  const std::string dir = pmesh::testing::temp_dir(robot);
  write_small_sequence(dir, 2);
  Participant participant(pmesh::testing::test_participant_config(robot));
  Reader<pmesh_StereoFrame> frames(participant, {.qos = std::nullopt, .robot = robot});
  Reader<pmesh_ServiceStatus> status(participant, {.qos = std::nullopt, .robot = robot});
  // 400x240 is another aspect ratio than the source's 320x240: scaling would distort it.
  ChildProcess camera(
      sequence_camera(robot, dir, {"--width", "400", "--height", "240", "--rate", "5", "--loop"}));
  std::optional<cv::Size> size;
  std::string message;
  bool degraded = false;
  const auto until = std::chrono::steady_clock::now() + 60s;
  while ((!size || !degraded) && std::chrono::steady_clock::now() < until) {
    frames.take_each(
        [&](const pmesh_StereoFrame& f, const dds_sample_info_t& info) {
          if (info.valid_data)
            size = cv::Size(static_cast<int>(f.width), static_cast<int>(f.height));
        },
        100ms);
    status.take_each(
        [&](const pmesh_ServiceStatus& s, const dds_sample_info_t& info) {
          if (!info.valid_data || std::string(s.service) != "stereo-camera") return;
          message = s.message;
          degraded = degraded || (s.state == pmesh_SERVICE_DEGRADED &&
                                  message.find("asked 400x240") != std::string::npos);
        },
        100ms);
  }
  ASSERT_TRUE(size.has_value()) << camera.stderr_text();
  EXPECT_EQ(*size, cv::Size(320, 240));
  EXPECT_TRUE(degraded) << "last status: " << message;
  EXPECT_NE(camera.stderr_text().find("source gives 320x240"), std::string::npos)
      << camera.stderr_text();
  EXPECT_TRUE(camera.running()) << camera.stderr_text();
}

TEST(StereoCamera, HalfASizeIsRefused) {
  const auto r = pmesh::testing::run_program({pmesh::testing::program("stereo-camera"), "--domain",
                                              std::to_string(pmesh::testing::test_domain()),
                                              "--left", "0", "--right", "1", "--width", "640"},
                                             60s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--width and --height together"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace pmesh
