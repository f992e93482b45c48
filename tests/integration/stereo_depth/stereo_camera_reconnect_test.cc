// stereo-camera's publisher with a camera that disconnects mid-stream (a fake device behind the
// CaptureDevice seam: no real source here can fail mid-stream): it is reported in ServiceStatus
// (DEGRADED), reopened with back-off once the camera is back, reported again (RUNNING, reopened
// 1x), frames go on with the next sequence numbers, never a crash. In-process over real DDS; its
// own executable, because the end (request_stop) is process-wide.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "ServiceStatus.h"
#include "StereoFrame.h"
#include "idl/runtime/reader.h"
#include "idl/service/service_context.h"
#include "services/stereo_depth/stereo_camera_publisher.h"
#include "tests/support/test_environment.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;

// A 20 Hz camera that stops after `frames_before_loss` frames of its first opening and cannot
// be opened again until `back` is set.
struct FakeCamera {
  int frames_before_loss = 4;
  std::atomic<bool> lost{false};
  std::atomic<bool> back{false};
  std::atomic<int> opens{0};
};

class FakeDevice final : public stereo::CaptureDevice {
 public:
  explicit FakeDevice(FakeCamera& cam) : cam_(cam) {}
  bool open(const std::string&) override {
    if (cam_.lost && !cam_.back) return false;
    ++cam_.opens;
    return true;
  }
  void set(int, double) override {}
  bool grab() override {
    std::this_thread::sleep_for(50ms);
    if (!cam_.lost && frames_ >= cam_.frames_before_loss) {
      cam_.lost = true;
      return false;
    }
    ++frames_;
    return true;
  }
  bool retrieve(cv::Mat& image) override {
    image = cv::Mat(48, 64, CV_8UC3, cv::Scalar(frames_, 0, 0));
    return true;
  }
  void release() override {}

 private:
  FakeCamera& cam_;
  int frames_ = 0;
};

TEST(StereoCameraReconnect, ALostCameraIsReportedReopenedAndFramesGoOn) {
  const std::string robot = "stereo-cam-lost";
  FakeCamera cam;
  CommonOptions common;
  common.domain = pmesh::testing::test_domain();
  common.robot = robot;
  Participant participant(pmesh::testing::test_participant_config(robot));
  Reader<pmesh_StereoFrame> frames(participant, {.qos = std::nullopt, .robot = robot});
  Reader<pmesh_ServiceStatus> status(participant, {.qos = std::nullopt, .robot = robot});

  ServiceContext context("stereo-camera", common);
  stereo::StereoCameraConfig config;
  config.capture.left = "/dev/fake-stereo";
  config.capture.side_by_side = true;
  int exit_code = -1;
  std::thread run([&] {
    stereo::StereoCameraPublisher publisher(context, config,
                                            [&] { return std::make_unique<FakeDevice>(cam); });
    exit_code = publisher.run();
  });

  uint64_t last_seq = 0, seq_after_loss = 0;
  std::string degraded_message, running_message;
  bool failed_reopen = false;
  auto pump = [&] {
    frames.take_each(
        [&](const pmesh_StereoFrame& f, const dds_sample_info_t&) {
          last_seq = std::max<uint64_t>(last_seq, f.seq);
          if (cam.back) seq_after_loss = std::max<uint64_t>(seq_after_loss, f.seq);
        },
        50ms);
    status.take_each(
        [&](const pmesh_ServiceStatus& s, const dds_sample_info_t&) {
          if (std::string(s.service) != "stereo-camera") return;
          if (s.state == pmesh_SERVICE_DEGRADED && degraded_message.empty())
            degraded_message = s.message;
          if (s.state == pmesh_SERVICE_DEGRADED &&
              std::string(s.message).find("cannot reopen") != std::string::npos)
            failed_reopen = true;
          if (cam.back && s.state == pmesh_SERVICE_RUNNING) running_message = s.message;
        },
        50ms);
  };
  // Lost: the status says so, and a first reopening attempt fails while the camera is away
  // (events, waited for).
  auto until = std::chrono::steady_clock::now() + 60s;
  while ((degraded_message.empty() || !failed_reopen) && std::chrono::steady_clock::now() < until)
    pump();
  EXPECT_NE(degraded_message.find("/dev/fake-stereo"), std::string::npos) << degraded_message;
  EXPECT_NE(degraded_message.find("disconnected"), std::string::npos) << degraded_message;
  EXPECT_TRUE(failed_reopen);
  EXPECT_TRUE(cam.lost);
  const uint64_t seq_at_loss = last_seq;
  EXPECT_EQ(seq_at_loss, 4u);
  // Back: reopened (after the back-off), reported, frames go on.
  cam.back = true;
  until = std::chrono::steady_clock::now() + 60s;
  while (
      (running_message.find("reopened 1x") == std::string::npos || seq_after_loss <= seq_at_loss) &&
      std::chrono::steady_clock::now() < until)
    pump();
  EXPECT_NE(running_message.find("reopened 1x"), std::string::npos) << running_message;
  EXPECT_GT(seq_after_loss, seq_at_loss);  // the numbering goes on
  EXPECT_EQ(cam.opens.load(), 2);          // the first opening and one reopening
  context.request_stop();
  run.join();
  EXPECT_EQ(exit_code, 0);
}

}  // namespace
}  // namespace pmesh
