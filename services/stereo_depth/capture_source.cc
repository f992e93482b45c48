#include "services/stereo_depth/capture_source.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace pmesh::stereo {
namespace {

constexpr auto kFirstBackoff = std::chrono::milliseconds(500);
constexpr auto kLongestBackoff = std::chrono::seconds(8);

// A file or an image sequence: it ends rather than disconnects.
bool is_file_source(const std::string& s) {
  if (s.find('%') != std::string::npos) return true;
  std::error_code ec;
  return std::filesystem::is_regular_file(s, ec);
}

int64_t system_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string size_text(cv::Size s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}

}  // namespace

CaptureSource::CaptureSource(CaptureConfig config, CaptureDeviceFactory devices,
                             std::function<Clock::time_point()> clock)
    : config_(std::move(config)),
      devices_(devices ? std::move(devices) : CaptureDeviceFactory(make_video_capture_device)),
      clock_(clock ? std::move(clock) : std::function<Clock::time_point()>(Clock::now)),
      backoff_(kFirstBackoff) {
  if (config_.left.empty()) throw std::invalid_argument("capture source: no source given");
  if (config_.side_by_side != config_.right.empty()) {
    throw std::invalid_argument(
        "capture source: give a left and a right source, or one side-by-side source");
  }
  if ((config_.size.width > 0) != (config_.size.height > 0) || config_.size.width < 0 ||
      config_.size.height < 0) {
    throw std::invalid_argument("capture source: give both width and height, or neither");
  }
  live_ = !is_file_source(config_.left);
  open();
  if (!open_ && !live_) throw std::runtime_error("cannot open " + last_error_);
}

void CaptureSource::open() {
  close();
  left_ = devices_();
  if (!left_->open(config_.left)) {
    last_error_ = config_.left;
    left_.reset();
    return;
  }
  if (!config_.side_by_side) {
    right_ = devices_();
    if (!right_->open(config_.right)) {
      last_error_ = config_.right;
      close();
      return;
    }
  }
  if (live_) {
    for (CaptureDevice* c : {left_.get(), right_.get()}) {
      if (c == nullptr) continue;
      if (config_.size.width > 0) {
        const int w = config_.side_by_side ? 2 * config_.size.width : config_.size.width;
        c->set(cv::CAP_PROP_FRAME_WIDTH, w);
        c->set(cv::CAP_PROP_FRAME_HEIGHT, config_.size.height);
      }
      if (config_.rate_hz > 0) c->set(cv::CAP_PROP_FPS, config_.rate_hz);
    }
  }
  open_ = true;
  last_error_.clear();
}

void CaptureSource::close() {
  if (left_) left_->release();
  if (right_) right_->release();
  left_.reset();
  right_.reset();
  open_ = false;
}

bool CaptureSource::read_pair(cv::Mat& left, cv::Mat& right) {
  // Grab both first, then decode: the two exposures are as close in time as the driver allows.
  if (!left_->grab()) return false;
  if (!config_.side_by_side && !right_->grab()) return false;
  stamp_ns_ = system_now_ns();
  if (!left_->retrieve(frame_l_) || frame_l_.empty()) return false;
  if (config_.side_by_side) {
    if (frame_l_.cols < 2) return false;
    const int half = frame_l_.cols / 2;
    left = frame_l_.colRange(0, half).clone();
    right = frame_l_.colRange(half, 2 * half).clone();
  } else {
    if (!right_->retrieve(frame_r_) || frame_r_.empty()) return false;
    left = frame_l_;
    right = frame_r_;
  }
  if (left.size() != right.size()) throw std::runtime_error("left and right images differ in size");
  fit_size(left, right);
  return true;
}

void CaptureSource::fit_size(cv::Mat& left, cv::Mat& right) {
  const cv::Size want = config_.size;
  if (want.width <= 0 || left.size() == want) {
    size_problem_.clear();
    return;
  }
  const cv::Size got = left.size();
  // Same aspect ratio within a pixel of the asked size: a scale, which the calibration of the
  // asked size describes too.
  const double scaled_height = static_cast<double>(got.height) * want.width / got.width;
  if (std::abs(scaled_height - want.height) <= 1.0) {
    cv::resize(left, left, want, 0, 0, cv::INTER_AREA);
    cv::resize(right, right, want, 0, 0, cv::INTER_AREA);
    size_problem_.clear();
    return;
  }
  size_problem_ = "asked " + size_text(want) + ", source gives " + size_text(got) +
                  " (another aspect ratio: sent as it is)";
}

void CaptureSource::schedule_retry() {
  retry_at_ = clock_() + backoff_;
  backoff_ = std::min<Clock::duration>(2 * backoff_, kLongestBackoff);
}

bool CaptureSource::next(cv::Mat& left, cv::Mat& right) {
  if (!open_) {
    if (!live_) return false;
    const auto now = clock_();
    if (now < retry_at_) {
      throw std::runtime_error(
          "camera " + config_.left + " lost, reopening in " +
          std::to_string(std::chrono::duration<double>(retry_at_ - now).count()).substr(0, 4) +
          " s");
    }
    open();
    if (!open_) {
      schedule_retry();
      throw std::runtime_error("cannot reopen camera " + last_error_);
    }
    ++reopens_;
    backoff_ = kFirstBackoff;
  }
  bool ok = false;
  try {
    ok = read_pair(left, right);
  } catch (const cv::Exception& e) {
    last_error_ = e.what();
  }
  if (ok) return true;
  if (!live_) {
    if (!config_.loop) return false;
    open();  // from the start again
    return open_ && read_pair(left, right);
  }
  close();
  schedule_retry();
  throw std::runtime_error("camera " + config_.left + " failed to deliver a frame; reopening");
}

CaptureSource::Clock::duration CaptureSource::retry_in() const {
  if (open_ || !live_) return Clock::duration::zero();
  return std::max(Clock::duration::zero(), retry_at_ - clock_());
}

std::string CaptureSource::status() const {
  std::string s = live_ ? "camera " : "file ";
  s += config_.left;
  if (!config_.side_by_side) {
    s += " + ";
    s += config_.right;
  }
  s += open_ ? " open" : " disconnected";
  if (reopens_ > 0) s += ", reopened " + std::to_string(reopens_) + "x";
  if (!size_problem_.empty()) {
    s += ", ";
    s += size_problem_;
  }
  return s;
}

}  // namespace pmesh::stereo
