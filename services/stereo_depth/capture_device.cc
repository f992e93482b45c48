#include "services/stereo_depth/capture_device.h"

#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cctype>

namespace pmesh::stereo {
namespace {

bool is_index(const std::string& s) {
  return !s.empty() && s.size() < 4 &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

class VideoCaptureDevice final : public CaptureDevice {
 public:
  bool open(const std::string& source) override {
    try {
      if (is_index(source)) return capture_.open(std::stoi(source));
      return capture_.open(source);
    } catch (const cv::Exception&) {
      return false;
    }
  }
  void set(int property, double value) override { capture_.set(property, value); }
  bool grab() override { return capture_.grab(); }
  bool retrieve(cv::Mat& image) override { return capture_.retrieve(image); }
  void release() override { capture_.release(); }

 private:
  cv::VideoCapture capture_;
};

}  // namespace

std::unique_ptr<CaptureDevice> make_video_capture_device() {
  return std::make_unique<VideoCaptureDevice>();
}

}  // namespace pmesh::stereo
