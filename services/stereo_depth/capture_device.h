// CaptureDevice: one video source as CaptureSource uses it (open, set a property, grab, retrieve,
// release), the seam between CaptureSource's logic (pairing, stamping, sizes, reopening with
// back-off) and cv::VideoCapture. The real one wraps cv::VideoCapture; tests put a source behind
// it that can fail mid-stream, which no file and no absent camera can do.
#pragma once

#include <opencv2/core.hpp>

#include <functional>
#include <memory>
#include <string>

namespace pmesh::stereo {

class CaptureDevice {
 public:
  virtual ~CaptureDevice() = default;
  // Opens `source` (a device index such as "0", a device path, a GStreamer/FFmpeg string, a video
  // file or an image sequence); false when it cannot be opened. Never throws.
  virtual bool open(const std::string& source) = 0;
  // Asks for a property (cv::CAP_PROP_*); the source may ignore it.
  virtual void set(int property, double value) = 0;
  virtual bool grab() = 0;
  virtual bool retrieve(cv::Mat& image) = 0;
  virtual void release() = 0;
};

using CaptureDeviceFactory = std::function<std::unique_ptr<CaptureDevice>()>;

// The real device: cv::VideoCapture (an index string opens the camera of that index).
std::unique_ptr<CaptureDevice> make_video_capture_device();

}  // namespace pmesh::stereo
