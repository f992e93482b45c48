#include "services/stereo_depth/stereo_camera_publisher.h"

#include <spdlog/spdlog.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <span>
#include <stdexcept>

#include "idl/runtime/idl_fields.h"

namespace pmesh::stereo {
namespace {

using Clock = std::chrono::steady_clock;

pmesh_PixelEncoding wire_encoding(FrameEncoding e, int channels) {
  switch (e) {
    case FrameEncoding::kJpeg:
      return pmesh_JPEG;
    case FrameEncoding::kPng:
      return pmesh_PNG;
    case FrameEncoding::kRaw:
      break;
  }
  return channels == 1 ? pmesh_MONO8 : pmesh_BGR8;
}

}  // namespace

StereoCameraPublisher::StereoCameraPublisher(ServiceContext& context, StereoCameraConfig config,
                                             CaptureDeviceFactory devices)
    : context_(context),
      config_(std::move(config)),
      devices_(std::move(devices)),
      codec_(config_.encoding, config_.jpeg_quality),
      writer_(context.participant()) {}

void StereoCameraPublisher::publish(const cv::Mat& l, const cv::Mat& r, int64_t stamp_ns) {
  cv::Mat left = l, right = r;
  if (config_.gray && left.channels() == 3) {
    cv::cvtColor(l, left, cv::COLOR_BGR2GRAY);
    cv::cvtColor(r, right, cv::COLOR_BGR2GRAY);
  }
  codec_.encode(left, left_bytes_);
  codec_.encode(right, right_bytes_);
  pmesh_StereoFrame f{};
  set_text(f.robot, context_.robot());
  set_text(f.camera, config_.camera);
  f.seq = ++seq_;
  f.stamp_ns = stamp_ns;
  f.width = static_cast<uint32_t>(left.cols);
  f.height = static_cast<uint32_t>(left.rows);
  f.encoding = wire_encoding(config_.encoding, left.channels());
  f.step = config_.encoding == FrameEncoding::kRaw
               ? static_cast<uint32_t>(left.cols * left.elemSize())
               : 0;
  borrow_into(f.left, std::span(left_bytes_));
  borrow_into(f.right, std::span(right_bytes_));
  writer_.write(f);
}

int StereoCameraPublisher::run() {
  CaptureSource source(config_.capture, devices_);
  spdlog::info("stereo-camera: {}, encoding {}", source.status(), to_string(config_.encoding));
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / std::max(config_.rate_hz, 0.01)));
  auto next = Clock::now();
  cv::Mat left, right;
  std::string size_problem;
  while (!context_.stop_requested()) {
    // A lost camera waiting for its back-off: nothing to ask it yet (the status keeps the reason).
    if (const auto wait = source.retry_in(); wait > Clock::duration::zero()) {
      if (!context_.wait_for(std::min<Clock::duration>(wait, std::chrono::milliseconds(100))))
        break;
      continue;
    }
    try {
      if (!source.next(left, right)) {
        spdlog::info("stereo-camera: source ended after {} frames", seq_);
        break;
      }
      publish(left, right, source.stamp_ns());
      if (source.size_problem() != size_problem) {
        size_problem = source.size_problem();
        if (!size_problem.empty()) spdlog::warn("stereo-camera: {}", size_problem);
      }
      // Images that cannot be the asked size will not fit the calibration made for it.
      context_.set_state(size_problem.empty() ? pmesh_SERVICE_RUNNING : pmesh_SERVICE_DEGRADED,
                         source.status() + ", frames " + std::to_string(seq_));
      if (config_.max_frames > 0 && seq_ >= config_.max_frames) break;
    } catch (const std::exception& e) {
      ++errors_;
      spdlog::error("stereo-camera: {}", e.what());
      context_.set_state(pmesh_SERVICE_DEGRADED, source.status() + ": " + e.what());
      // Not too fast after an error; a lost camera's reopening is paced by retry_in above.
      if (!context_.wait_for(std::chrono::milliseconds(100))) break;
      continue;
    }
    if (!source.live()) {
      next += period;
      if (!context_.wait_for(next - Clock::now())) break;
    }
  }
  return 0;
}

}  // namespace pmesh::stereo
