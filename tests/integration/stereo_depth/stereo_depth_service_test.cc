// stereo-depth as a process over real DDS: a test publisher sends StereoFrame samples made from
// image files, and the service answers each with the matching StereoObstacle.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cmath>
#include <optional>
#include <vector>

#include "StereoFrame.h"
#include "StereoObstacle.h"
#include "idl/runtime/reader.h"
#include "idl/runtime/writer.h"
#include "services/stereo_depth/synthetic_scene.h"
#include "tests/integration/stereo_depth/stereo_depth_argv.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;
using pmesh::testing::ChildProcess;

struct Scene {
  std::string dir, left, right, calibration;
};

// A box 1.5 m ahead of the robot (camera 0.1 m forward of the origin), written as PNG files.
Scene write_scene(const std::string& tag) {
  Scene s;
  s.dir = pmesh::testing::temp_dir(tag);
  stereo::SyntheticScene scene;
  scene.boxes.push_back({-0.25, 0.25, 0.4 - 0.5, 0.4, 1.4, {}});
  const stereo::SyntheticPair pair = stereo::render_scene(scene);
  s.left = s.dir + "/left.png";
  s.right = s.dir + "/right.png";
  s.calibration = s.dir + "/calibration.yml";
  cv::imwrite(s.left, pair.left);
  cv::imwrite(s.right, pair.right);
  pair.calibration.save(s.calibration);
  return s;
}

using pmesh::testing::stereo_depth_argv;

struct Published {
  uint64_t frame_seq = 0;
  bool obstacle = false;
  float distance = 0;
  uint32_t matched = 0;
  uint32_t points = 0;
};

// Publishes `frame` (re-sending it, as a camera would, until the answer comes) and returns the
// StereoObstacle whose frame_seq matches what was sent.
std::optional<Published> exchange(Writer<pmesh_StereoFrame>& writer,
                                  Reader<pmesh_StereoObstacle>& reader, pmesh_StereoFrame& frame) {
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < until) {
    const uint64_t sent = writer.write(frame).seq;
    std::optional<Published> got;
    const auto answer_until = std::chrono::steady_clock::now() + 3s;
    while (!got && std::chrono::steady_clock::now() < answer_until) {
      reader.take_each(
          [&](const pmesh_StereoObstacle& o, const dds_sample_info_t&) {
            if (o.frame_seq == sent)
              got = Published{o.frame_seq, o.obstacle, o.front_distance_m, o.matched_points,
                              o.points._length};
          },
          200ms);
    }
    if (got) return got;
  }
  return std::nullopt;
}

struct FrameBuffers {
  cv::Mat left, right;
  pmesh_StereoFrame sample{};
};

FrameBuffers frame_from_files(const Scene& s) {
  FrameBuffers f;
  f.left = cv::imread(s.left, cv::IMREAD_GRAYSCALE);
  f.right = cv::imread(s.right, cv::IMREAD_GRAYSCALE);
  f.sample.width = static_cast<uint32_t>(f.left.cols);
  f.sample.height = static_cast<uint32_t>(f.left.rows);
  f.sample.step = static_cast<uint32_t>(f.left.step);
  f.sample.encoding = pmesh_MONO8;
  set_text(f.sample.camera, "front");
  borrow_into(f.sample.left, std::span(f.left.data, f.left.total()));
  borrow_into(f.sample.right, std::span(f.right.data, f.right.total()));
  return f;
}

TEST(StereoDepthService, AnswersStereoFramesWithTheMatchingObstacle) {
  const std::string robot = "stereo-ok";
  const Scene scene = write_scene("stereo-ok");
  ChildProcess service(stereo_depth_argv(robot, scene.calibration));
  Participant participant(pmesh::testing::test_participant_config(robot));
  Writer<pmesh_StereoFrame> writer(participant);
  Reader<pmesh_StereoObstacle> reader(participant, {.qos = std::nullopt, .robot = robot});
  ASSERT_TRUE(writer.wait_for_readers(1, 30s)) << service.stderr_text();
  FrameBuffers frame = frame_from_files(scene);
  for (int i = 0; i < 2; ++i) {
    const auto got = exchange(writer, reader, frame.sample);
    ASSERT_TRUE(got.has_value()) << service.stderr_text();
    EXPECT_EQ(got->frame_seq, writer.last_seq());  // the answer is to the frame last written
    ASSERT_TRUE(got->obstacle) << service.stderr_text();
    EXPECT_NEAR(got->distance, 1.5, 0.075);
    EXPECT_GT(got->matched, 100u);
    EXPECT_GT(got->points, 0u);
    EXPECT_LE(got->points, 512u);
  }
}

TEST(StereoDepthService, SkipsBadFramesAndKeepsRunning) {
  const std::string robot = "stereo-bad";
  const Scene scene = write_scene("stereo-bad");
  ChildProcess service(stereo_depth_argv(robot, scene.calibration));
  Participant participant(pmesh::testing::test_participant_config(robot));
  Writer<pmesh_StereoFrame> writer(participant);
  Reader<pmesh_StereoObstacle> reader(participant, {.qos = std::nullopt, .robot = robot});
  ASSERT_TRUE(writer.wait_for_readers(1, 30s)) << service.stderr_text();
  FrameBuffers good = frame_from_files(scene);
  // Wrong step for the data, then an image of the wrong size for the calibration.
  FrameBuffers bad = frame_from_files(scene);
  bad.sample.step = bad.sample.step + 3;
  writer.write(bad.sample);
  FrameBuffers small = frame_from_files(scene);
  small.sample.width = 320;
  small.sample.height = 240;
  small.sample.step = 320;
  small.sample.left._length = small.sample.right._length = 320 * 240;
  writer.write(small.sample);
  // The service is still there and answers a good frame.
  const auto got = exchange(writer, reader, good.sample);
  ASSERT_TRUE(got.has_value()) << service.stderr_text();
  EXPECT_TRUE(got->obstacle);
  EXPECT_TRUE(service.running());
  const std::string log = service.stderr_text();
  EXPECT_NE(log.find("skipped"), std::string::npos) << log;
}

TEST(StereoDepthService, ProcessesImageFilesToo) {
  const std::string robot = "stereo-files";
  const Scene scene = write_scene("stereo-files");
  std::vector<std::string> args = stereo_depth_argv(robot, scene.calibration);
  for (const char* a : {"--left", "", "--right", "", "--debug-dir", ""})
    args.emplace_back(a);
  args[args.size() - 5] = scene.left;
  args[args.size() - 3] = scene.right;
  args[args.size() - 1] = scene.dir + "/debug";
  const auto r = pmesh::testing::run_program(args, 60s);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("frame 1: obstacle at 1."), std::string::npos) << r.err;
  for (const char* f : {"rectified", "morphology", "contours", "matches"}) {
    EXPECT_FALSE(cv::imread(scene.dir + "/debug/frame_1_" + f + ".png").empty()) << f;
  }
}

TEST(StereoDepthService, MissingCalibrationIsAClearError) {
  const auto r = pmesh::testing::run_program(
      stereo_depth_argv("stereo-nocal", "/nonexistent/calibration.yml"), 60s);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE((r.out + r.err).find("/nonexistent/calibration.yml"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace pmesh
