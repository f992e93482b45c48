// pioneer-sim's stereo camera on DDS: StereoFrame pairs of camera `front` at the simulated rate
// (mono8 by default, bgr8 or JPEG on request), none with --no-camera, SimTruth's true front
// distance, and the tool modes that write the calibration and chessboard pairs without a
// simulation.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "SimTruth.h"
#include "StereoFrame.h"
#include "idl/runtime/idl_fields.h"
#include "idl/runtime/reader.h"
#include "services/stereo_depth/frame_codec.h"
#include "services/stereo_depth/stereo_calibration.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;

std::vector<std::string> sim_args(const std::string& robot, std::vector<std::string> extra) {
  std::vector<std::string> args{testing::program("pioneer-sim"),
                                "--domain",
                                std::to_string(testing::test_domain()),
                                "--robot",
                                robot,
                                "--port",
                                "0",
                                "--seed",
                                "3",
                                "--world",
                                "sim_ode/worlds/corridor.yaml"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

struct FrameCopy {
  uint64_t seq = 0;
  int64_t stamp_ns = 0;
  std::string camera;
  uint32_t width = 0, height = 0, step = 0;
  int encoding = -1;
  std::size_t left_bytes = 0, right_bytes = 0;
};

// Collects StereoFrame samples until the process exits (or the timeout).
std::vector<FrameCopy> collect_frames(Reader<pmesh_StereoFrame>& reader, testing::ChildProcess& sim,
                                      std::chrono::seconds timeout) {
  std::vector<FrameCopy> frames;
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    reader.take_each(
        [&](const pmesh_StereoFrame& f, const dds_sample_info_t& info) {
          if (!info.valid_data) return;
          frames.push_back({f.seq, f.stamp_ns, std::string(text_of(f.camera)), f.width, f.height,
                            f.step, static_cast<int>(f.encoding), f.left._length, f.right._length});
        },
        100ms);
    if (!sim.running()) break;
  }
  return frames;
}

TEST(PioneerSimCamera, PublishesMono8PairsAtTheSimulatedRateAndTheFrontTruth) {
  const std::string robot = "sim-camera";
  Participant participant(testing::test_participant_config(robot));
  Reader<pmesh_StereoFrame> frames_reader(participant, {.qos = std::nullopt, .robot = robot});
  Reader<pmesh_SimTruth> truth_reader(participant, {.qos = std::nullopt, .robot = robot});
  // Real time x2, 4 simulated seconds: 40 exposures at 10 Hz, every one rendered (--camera-wait:
  // the simulation waits for the renderer, so nothing depends on this machine's speed) once the
  // reader has matched.
  testing::ChildProcess sim(sim_args(robot, {"--speed", "2", "--duration", "4", "--camera-wait"}));
  ASSERT_TRUE(sim.wait_for_output("pioneer-sim ready", 30s)) << sim.stderr_text();
  const std::vector<FrameCopy> frames = collect_frames(frames_reader, sim, 60s);
  const auto code = sim.wait(30s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << sim.stderr_text();

  // Best effort over loopback may lose some; those that arrive come in order.
  ASSERT_GE(frames.size(), 5u) << sim.stderr_text();
  EXPECT_LE(frames.size(), 41u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const FrameCopy& f = frames[i];
    EXPECT_EQ(f.camera, "front");
    EXPECT_EQ(f.width, 640u);
    EXPECT_EQ(f.height, 480u);
    EXPECT_EQ(f.encoding, static_cast<int>(pmesh_MONO8));
    EXPECT_EQ(f.step, 640u);
    EXPECT_EQ(f.left_bytes, 640u * 480u);
    EXPECT_EQ(f.right_bytes, 640u * 480u);
    if (i > 0) {
      EXPECT_GT(f.seq, frames[i - 1].seq);
      EXPECT_GT(f.stamp_ns, frames[i - 1].stamp_ns);
    }
  }
  // The exit log counts what was rendered: never more than the 41 exposures of 4 simulated
  // seconds at 10 Hz, at least what arrived, none dropped.
  const std::string log = sim.stderr_text();
  const std::size_t at = log.find("camera: ");
  ASSERT_NE(at, std::string::npos) << log;
  const unsigned long rendered = std::stoul(log.substr(at + 8));
  EXPECT_GE(rendered, frames.size());
  EXPECT_LE(rendered, 41u);
  EXPECT_NE(log.find(", 0 dropped", at), std::string::npos) << log;

  // At the corridor's start the cabinet is 2.05 m ahead in the front region.
  bool have_truth = false;
  truth_reader.take_each(
      [&](const pmesh_SimTruth& s, const dds_sample_info_t& info) {
        if (!info.valid_data) return;
        have_truth = true;
        EXPECT_TRUE(s.front_obstacle);
        EXPECT_NEAR(s.front_distance_m, 2.05, 0.02);
      },
      2s);
  EXPECT_TRUE(have_truth);
}

TEST(PioneerSimCamera, Bgr8OnRequestAndNoFramesWithNoCamera) {
  const std::string robot = "sim-camera-bgr";
  Participant participant(testing::test_participant_config(robot));
  Reader<pmesh_StereoFrame> reader(participant, {.qos = std::nullopt, .robot = robot});
  {
    testing::ChildProcess sim(sim_args(
        robot, {"--speed", "2", "--duration", "3", "--camera-encoding", "bgr8", "--camera-wait"}));
    const std::vector<FrameCopy> frames = collect_frames(reader, sim, 60s);
    ASSERT_TRUE(sim.wait(30s).has_value());
    ASSERT_GE(frames.size(), 1u) << sim.stderr_text();
    EXPECT_EQ(frames.back().encoding, static_cast<int>(pmesh_BGR8));
    EXPECT_EQ(frames.back().step, 640u * 3);
    EXPECT_EQ(frames.back().left_bytes, 640u * 480u * 3);
  }
  {
    testing::ChildProcess sim(sim_args(robot, {"--speed", "2", "--duration", "2", "--no-camera"}));
    const std::vector<FrameCopy> frames = collect_frames(reader, sim, 60s);
    const auto code = sim.wait(30s);
    ASSERT_TRUE(code.has_value());
    EXPECT_EQ(*code, 0) << sim.stderr_text();
    EXPECT_TRUE(frames.empty());
  }
}

// JPEG, as sent over a wireless link: each image one JPEG file that decodes to the gray
// 640x480 image, a small fraction of the raw pair's bytes.
TEST(PioneerSimCamera, JpegOnRequestDecodesToTheGrayPair) {
  const std::string robot = "sim-camera-jpeg";
  Participant participant(testing::test_participant_config(robot));
  Reader<pmesh_StereoFrame> reader(participant, {.qos = std::nullopt, .robot = robot});
  testing::ChildProcess sim(sim_args(
      robot, {"--speed", "2", "--duration", "3", "--camera-encoding", "jpeg", "--camera-wait"}));
  std::vector<uint8_t> left;
  int encoding = -1;
  uint32_t width = 0, height = 0, step = 1;
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < until && sim.running()) {
    reader.take_each(
        [&](const pmesh_StereoFrame& f, const dds_sample_info_t& info) {
          if (!info.valid_data) return;
          left.assign(f.left._buffer, f.left._buffer + f.left._length);
          encoding = static_cast<int>(f.encoding);
          width = f.width;
          height = f.height;
          step = f.step;
        },
        100ms);
  }
  ASSERT_TRUE(sim.wait(30s).has_value());
  ASSERT_FALSE(left.empty()) << sim.stderr_text();
  EXPECT_EQ(encoding, static_cast<int>(pmesh_JPEG));
  EXPECT_EQ(step, 0u);
  EXPECT_LT(left.size(), 640u * 480u / 4);
  const cv::Mat image = stereo::FrameCodec::decode(
      left.data(), left.size(), static_cast<int>(width), static_cast<int>(height), "left");
  EXPECT_EQ(image.cols, 640);
  EXPECT_EQ(image.rows, 480);
  EXPECT_EQ(image.channels(), 1);
}

TEST(PioneerSimCamera, WritesTheTrueCalibrationAndChessboardsWithoutSimulating) {
  const std::string dir = testing::temp_dir("pioneer-sim-camera-tools");
  const std::string calibration = dir + "/rig.yml";
  const auto r = testing::run_program(
      {testing::program("pioneer-sim"), "--write-camera-calibration", calibration}, 60s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const stereo::StereoCalibration c = stereo::StereoCalibration::load(calibration);
  EXPECT_EQ(c.image_size, cv::Size(640, 480));
  EXPECT_NEAR(c.baseline_m(), 0.1215, 0.002);

  const auto boards = testing::run_program(
      {testing::program("pioneer-sim"), "--render-chessboards", "3", "--out", dir + "/boards"},
      120s);
  ASSERT_EQ(boards.exit_code, 0) << boards.err;
  for (const char* name : {"left_00.png", "right_02.png", "pairs.xml", "true_calibration.yml"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/boards/" + name)) << name;

  const auto bad =
      testing::run_program({testing::program("pioneer-sim"), "--render-chessboards", "3"}, 60s);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--out"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace pmesh
