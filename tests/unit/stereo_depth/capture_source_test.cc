// CaptureSource behind a fake device and a fake clock: a camera that disconnects mid-stream is
// reopened with back-off (0.5 s doubling to 8 s, judged on the fake clock), reported in status(),
// never a crash; the asked size (scaled to, or reported when the aspect ratio differs); and the
// same on a real image sequence.
#include <gtest/gtest.h>

#include <unistd.h>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "services/stereo_depth/capture_source.h"

namespace pmesh::stereo {
namespace {

using namespace std::chrono_literals;
using Clock = CaptureSource::Clock;

// What the fake camera does, shared by every device the factory makes (a reopened camera is a
// new device on the same hardware).
struct FakeCamera {
  cv::Size size{64, 48};
  int frames_before_failure = -1;  // >= 0: grab fails after this many frames of one opening
  int failed_opens = 0;            // opens that fail (then they succeed)
  int opens = 0;
  std::vector<std::string> opened;
  std::vector<std::pair<int, double>> asked;  // set() calls
};

class FakeDevice final : public CaptureDevice {
 public:
  explicit FakeDevice(FakeCamera& cam) : cam_(cam) {}
  bool open(const std::string& source) override {
    ++cam_.opens;
    if (cam_.failed_opens > 0) {
      --cam_.failed_opens;
      return false;
    }
    cam_.opened.push_back(source);
    return true;
  }
  void set(int property, double value) override { cam_.asked.emplace_back(property, value); }
  bool grab() override {
    if (cam_.frames_before_failure >= 0 && frames_ >= cam_.frames_before_failure) return false;
    ++frames_;
    return true;
  }
  bool retrieve(cv::Mat& image) override {
    image = cv::Mat(cam_.size, CV_8UC1, cv::Scalar(frames_));
    return true;
  }
  void release() override {}

 private:
  FakeCamera& cam_;
  int frames_ = 0;
};

struct FakeRig {
  FakeCamera cam;
  Clock::time_point now{};
  CaptureDeviceFactory factory() {
    return [this] { return std::make_unique<FakeDevice>(cam); };
  }
  std::function<Clock::time_point()> clock() {
    return [this] { return now; };
  }
};

CaptureConfig two_cameras() {
  CaptureConfig c;
  c.left = "/dev/fake-left";
  c.right = "/dev/fake-right";
  return c;
}

// Calls next() until it delivers or the fake clock has run `limit`; returns the waits between
// failed reopening attempts ("cannot reopen") as the fake clock saw them.
std::vector<double> reopen_attempts(CaptureSource& source, FakeRig& rig, Clock::duration limit,
                                    bool& delivered) {
  std::vector<double> attempts;
  const Clock::time_point start = rig.now;
  Clock::time_point last = start;
  cv::Mat l, r;
  delivered = false;
  while (rig.now - start < limit) {
    try {
      delivered = source.next(l, r);
      if (delivered) return attempts;
    } catch (const std::runtime_error& e) {
      if (std::string(e.what()).find("cannot reopen") != std::string::npos) {
        attempts.push_back(std::chrono::duration<double>(rig.now - last).count());
        last = rig.now;
      }
    }
    rig.now += 50ms;
  }
  return attempts;
}

TEST(CaptureSource, ACameraLostMidStreamIsReopenedWithBackOff) {
  FakeRig rig;
  rig.cam.frames_before_failure = 3;
  CaptureSource source(two_cameras(), rig.factory(), rig.clock());
  ASSERT_TRUE(source.live());
  cv::Mat l, r;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(source.next(l, r));
    EXPECT_EQ(l.size(), cv::Size(64, 48));
  }
  // The fourth grab fails: reported, closed, never a crash.
  try {
    source.next(l, r);
    FAIL() << "a failed grab must be reported";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/fake-left failed to deliver"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(source.connected());
  EXPECT_NE(source.status().find("disconnected"), std::string::npos) << source.status();
  EXPECT_EQ(source.retry_in(), std::chrono::duration_cast<Clock::duration>(500ms));
  // Before the first back-off has passed, no attempt: "reopening in".
  rig.now += 100ms;
  try {
    source.next(l, r);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("reopening in 0.4"), std::string::npos) << e.what();
  }
  EXPECT_EQ(source.retry_in(), std::chrono::duration_cast<Clock::duration>(400ms));
  // The camera stays away for five openings: attempts 0.5, 1, 2, 4, 8 s apart, then 8 again.
  const int opens_before = rig.cam.opens;
  rig.cam.failed_opens = 6;
  rig.cam.frames_before_failure = -1;
  bool delivered = false;
  const std::vector<double> waits = reopen_attempts(source, rig, 60s, delivered);
  ASSERT_TRUE(delivered);
  ASSERT_EQ(waits.size(), 6u);
  // Measured from the loss; the clock advances by 50 ms steps.
  EXPECT_NEAR(waits[0], 0.5 - 0.1, 0.051);
  const double want[] = {1, 2, 4, 8, 8};
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(waits[i + 1], want[i], 0.051) << i;
  EXPECT_EQ(rig.cam.opens - opens_before, 8);  // six failed (left), then left and right
  EXPECT_TRUE(source.connected());
  EXPECT_EQ(source.reopens(), 1u);
  EXPECT_NE(source.status().find("reopened 1x"), std::string::npos) << source.status();
  // A good opening resets the back-off.
  EXPECT_EQ(source.backoff(), std::chrono::duration_cast<Clock::duration>(500ms));
}

TEST(CaptureSource, ACameraAbsentAtStartIsRetriedNotAnError) {
  FakeRig rig;
  rig.cam.failed_opens = 2;
  CaptureSource source(two_cameras(), rig.factory(), rig.clock());
  EXPECT_FALSE(source.connected());
  bool delivered = false;
  reopen_attempts(source, rig, 10s, delivered);
  EXPECT_TRUE(delivered);
  EXPECT_TRUE(source.connected());
}

TEST(CaptureSource, TheAskedSizeIsAskedAndAFittingSourceIsScaledToIt) {
  FakeRig rig;
  rig.cam.size = {1280, 960};  // a camera that ignores the request
  CaptureConfig c = two_cameras();
  c.size = {640, 480};
  c.rate_hz = 15;
  CaptureSource source(c, rig.factory(), rig.clock());
  // Each camera was asked for the size and the rate.
  int widths = 0, heights = 0, rates = 0;
  for (const auto& [prop, value] : rig.cam.asked) {
    widths += prop == cv::CAP_PROP_FRAME_WIDTH && value == 640;
    heights += prop == cv::CAP_PROP_FRAME_HEIGHT && value == 480;
    rates += prop == cv::CAP_PROP_FPS && value == 15;
  }
  EXPECT_EQ(widths, 2);
  EXPECT_EQ(heights, 2);
  EXPECT_EQ(rates, 2);
  cv::Mat l, r;
  ASSERT_TRUE(source.next(l, r));
  EXPECT_EQ(l.size(), cv::Size(640, 480));
  EXPECT_EQ(r.size(), cv::Size(640, 480));
  EXPECT_TRUE(source.size_problem().empty());
}

TEST(CaptureSource, ASourceOfAnotherAspectRatioIsSentAsItIsAndReported) {
  FakeRig rig;
  rig.cam.size = {800, 450};
  CaptureConfig c = two_cameras();
  c.size = {640, 480};
  CaptureSource source(c, rig.factory(), rig.clock());
  cv::Mat l, r;
  ASSERT_TRUE(source.next(l, r));
  EXPECT_EQ(l.size(), cv::Size(800, 450));
  EXPECT_NE(source.size_problem().find("asked 640x480, source gives 800x450"), std::string::npos)
      << source.size_problem();
  EXPECT_NE(source.status().find("asked 640x480"), std::string::npos) << source.status();
}

TEST(CaptureSource, SideBySideCamerasAreAskedForTwiceTheWidth) {
  FakeRig rig;
  rig.cam.size = {1280, 480};
  CaptureConfig c;
  c.left = "0";
  c.side_by_side = true;
  c.size = {640, 480};
  CaptureSource source(c, rig.factory(), rig.clock());
  bool asked_double = false;
  for (const auto& [prop, value] : rig.cam.asked)
    asked_double |= prop == cv::CAP_PROP_FRAME_WIDTH && value == 1280;
  EXPECT_TRUE(asked_double);
  cv::Mat l, r;
  ASSERT_TRUE(source.next(l, r));
  EXPECT_EQ(l.size(), cv::Size(640, 480));
  EXPECT_EQ(r.size(), cv::Size(640, 480));
}

TEST(CaptureSource, HalfASizeIsAnError) {
  CaptureConfig c = two_cameras();
  c.size = {640, 0};
  FakeRig rig;
  EXPECT_THROW(CaptureSource(c, rig.factory(), rig.clock()), std::invalid_argument);
}

TEST(CaptureSource, AnImageSequenceIsScaledToTheAskedSizeAndEnds) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("capture_seq_" + std::to_string(::getpid())))
          .string();
  std::filesystem::create_directories(dir);
  for (int i = 0; i < 3; ++i) {
    const cv::Mat img(120, 160, CV_8UC1, cv::Scalar(40 * i));
    cv::imwrite(dir + "/l_" + std::to_string(i) + ".png", img);
    cv::imwrite(dir + "/r_" + std::to_string(i) + ".png", img);
  }
  CaptureConfig c;
  c.left = dir + "/l_%d.png";
  c.right = dir + "/r_%d.png";
  c.size = {320, 240};
  CaptureSource source(c);
  EXPECT_FALSE(source.live());
  cv::Mat l, r;
  int frames = 0;
  while (source.next(l, r)) {
    EXPECT_EQ(l.size(), cv::Size(320, 240));
    ++frames;
  }
  EXPECT_EQ(frames, 3);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pmesh::stereo
