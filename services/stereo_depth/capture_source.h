// CaptureSource: stereo pairs from cv::VideoCapture, shared by stereo-camera and stereo-depth's
// own camera input. Either two sources (left, right) or one side-by-side source (most cheap USB
// stereo cameras deliver both images in one frame, left half first). A source is what
// VideoCapture accepts: a device index ("0"), a device path, a GStreamer or FFmpeg source
// string, a video file or an image sequence ("left_%03d.png"). Frames are stamped at capture.
// A live camera that fails is reopened with back-off (0.5 s doubling to 8 s), never a crash;
// files and sequences end (or start again with `loop`).
//
// The asked size: a camera is asked for it; a source that delivers another size of the same
// aspect ratio (a camera that ignores the request, a file) is scaled to it (cv::INTER_AREA); one
// of another aspect ratio is passed on at its own size, and size_problem() says so (scaling it
// would distort the geometry the calibration describes).
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "services/stereo_depth/capture_device.h"
#include "services/stereo_depth/frame_source.h"

namespace pmesh::stereo {

struct CaptureConfig {
  std::string left;           // or the side-by-side source
  std::string right;          // empty with side_by_side
  bool side_by_side = false;  // one source, left half | right half
  cv::Size size{0, 0};        // per image; asked of cameras, scaled to (see above); 0: the source's
  double rate_hz = 0;         // asked of live cameras; 0: the camera's own
  bool loop = false;          // files and sequences start again at their end
};

class CaptureSource : public FrameSource {
 public:
  using Clock = std::chrono::steady_clock;
  // `devices` makes the devices (default: cv::VideoCapture) and `clock` paces the back-off
  // (default: the steady clock): the seams for tests. Throws std::invalid_argument for an
  // inconsistent configuration and std::runtime_error for a file or sequence that cannot be
  // opened (a camera that cannot is retried instead).
  explicit CaptureSource(CaptureConfig config, CaptureDeviceFactory devices = {},
                         std::function<Clock::time_point()> clock = {});

  // The next pair; false when a file or sequence has ended. For a live camera, a failed grab
  // closes it and throws std::runtime_error; later calls reopen it once the back-off has passed
  // (throwing "reopening in ..." meanwhile), so the caller only logs and goes on.
  bool next(cv::Mat& left, cv::Mat& right) override;

  // Capture time of the last pair (the system clock, ns since the epoch), taken right after the
  // grab of both images.
  int64_t stamp_ns() const { return stamp_ns_; }
  bool live() const { return live_; }
  bool connected() const { return open_; }
  uint64_t reopens() const { return reopens_; }
  // The wait before the next reopening attempt (after the one scheduled now).
  Clock::duration backoff() const { return backoff_; }
  // How long until next() will try to reopen a lost camera (zero when it is open, or due).
  Clock::duration retry_in() const;
  // Empty, or why the images are not the asked size ("asked 640x480, source gives 800x600").
  const std::string& size_problem() const { return size_problem_; }
  // One line on the source's state, for ServiceStatus.
  std::string status() const;

 private:
  void open();
  void close();
  bool read_pair(cv::Mat& left, cv::Mat& right);
  void fit_size(cv::Mat& left, cv::Mat& right);
  void schedule_retry();

  CaptureConfig config_;
  CaptureDeviceFactory devices_;
  std::function<Clock::time_point()> clock_;
  std::unique_ptr<CaptureDevice> left_, right_;
  bool live_ = false;
  bool open_ = false;
  uint64_t reopens_ = 0;
  Clock::duration backoff_;
  Clock::time_point retry_at_{};
  std::string last_error_;
  std::string size_problem_;
  int64_t stamp_ns_ = 0;
  cv::Mat frame_l_, frame_r_;
};

}  // namespace pmesh::stereo
