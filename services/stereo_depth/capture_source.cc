#include "services/stereo_depth/capture_source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

namespace pmesh::stereo {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kFirstBackoff = std::chrono::milliseconds(500);
constexpr auto kLongestBackoff = std::chrono::seconds(8);

bool is_index(const std::string& s) {
  return !s.empty() && s.size() < 4 &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

// A file or an image sequence: it ends rather than disconnects.
bool is_file_source(const std::string& s) {
  if (s.find('%') != std::string::npos) return true;
  std::error_code ec;
  return std::filesystem::is_regular_file(s, ec);
}

bool open_capture(cv::VideoCapture& c, const std::string& source) {
  try {
    if (is_index(source)) return c.open(std::stoi(source));
    return c.open(source);
  } catch (const cv::Exception&) {
    return false;
  }
}

int64_t system_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

CaptureSource::CaptureSource(CaptureConfig config)
    : config_(std::move(config)), backoff_(kFirstBackoff) {
  if (config_.left.empty()) throw std::invalid_argument("capture source: no source given");
  if (config_.side_by_side != config_.right.empty()) {
    throw std::invalid_argument(
        "capture source: give a left and a right source, or one side-by-side source");
  }
  live_ = !is_file_source(config_.left);
  open();
  if (!open_ && !live_) throw std::runtime_error("cannot open " + last_error_);
}

void CaptureSource::open() {
  close();
  if (!open_capture(left_, config_.left)) {
    last_error_ = config_.left;
    return;
  }
  if (!config_.side_by_side && !open_capture(right_, config_.right)) {
    last_error_ = config_.right;
    left_.release();
    return;
  }
  if (live_) {
    for (cv::VideoCapture* c : {&left_, &right_}) {
      if (!c->isOpened()) continue;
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
  left_.release();
  right_.release();
  open_ = false;
}

bool CaptureSource::read_pair(cv::Mat& left, cv::Mat& right) {
  // Grab both first, then decode: the two exposures are as close in time as the driver allows.
  if (!left_.grab()) return false;
  if (!config_.side_by_side && !right_.grab()) return false;
  stamp_ns_ = system_now_ns();
  if (!left_.retrieve(frame_l_) || frame_l_.empty()) return false;
  if (config_.side_by_side) {
    if (frame_l_.cols < 2) return false;
    const int half = frame_l_.cols / 2;
    left = frame_l_.colRange(0, half).clone();
    right = frame_l_.colRange(half, 2 * half).clone();
    return true;
  }
  if (!right_.retrieve(frame_r_) || frame_r_.empty()) return false;
  left = frame_l_;
  right = frame_r_;
  return true;
}

bool CaptureSource::next(cv::Mat& left, cv::Mat& right) {
  if (!open_) {
    if (!live_) return false;
    const auto now = Clock::now();
    if (now < retry_at_) {
      throw std::runtime_error(
          "camera " + config_.left + " lost, reopening in " +
          std::to_string(std::chrono::duration<double>(retry_at_ - now).count()).substr(0, 4) +
          " s");
    }
    open();
    if (!open_) {
      retry_at_ = Clock::now() + backoff_;
      backoff_ = std::min<Clock::duration>(2 * backoff_, kLongestBackoff);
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
  if (ok) {
    if (left.size() != right.size())
      throw std::runtime_error("left and right images differ in size");
    return true;
  }
  if (!live_) {
    if (!config_.loop) return false;
    open();  // from the start again
    if (open_ && read_pair(left, right)) return true;
    return false;
  }
  close();
  retry_at_ = Clock::now() + backoff_;
  throw std::runtime_error("camera " + config_.left + " failed to deliver a frame; reopening");
}

std::string CaptureSource::status() const {
  std::string s = live_ ? "camera " : "file ";
  s += config_.left;
  if (!config_.side_by_side) s += " + " + config_.right;
  s += open_ ? " open" : " disconnected";
  if (reopens_ > 0) s += ", reopened " + std::to_string(reopens_) + "x";
  return s;
}

}  // namespace pmesh::stereo
