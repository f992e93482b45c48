#include "services/stereo_depth/stereo_depth_service.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstring>
#include <stdexcept>
#include <type_traits>

#include "idl/runtime/clock.h"
#include "idl/runtime/idl_fields.h"
#include "idl/runtime/reader.h"
#include "idl/runtime/writer.h"
#include "idl/service/executor.h"
#include "services/stereo_depth/capture_source.h"
#include "services/stereo_depth/debug_images.h"
#include "services/stereo_depth/frame_codec.h"
#include "services/stereo_depth/frame_source.h"

namespace pmesh::stereo {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

void decode_stereo_frame(const pmesh_StereoFrame& f, cv::Mat& left, cv::Mat& right) {
  if (f.width == 0 || f.height == 0)
    throw std::invalid_argument("StereoFrame has an empty image (0 width or height)");
  if (f.width > 16384 || f.height > 16384) {
    throw std::invalid_argument("StereoFrame of " + std::to_string(f.width) + "x" +
                                std::to_string(f.height) + " is implausibly large");
  }
  // Read the encoding as the integer it is on the wire: loading an out-of-range value as the
  // C enum would be undefined behaviour, and bad input must only ever be an error.
  std::underlying_type_t<pmesh_PixelEncoding> encoding = 0;
  std::memcpy(&encoding, &f.encoding, sizeof encoding);
  if (encoding == pmesh_JPEG || encoding == pmesh_PNG) {
    const int w = static_cast<int>(f.width), h = static_cast<int>(f.height);
    left = FrameCodec::decode(f.left._buffer, f.left._length, w, h, "left");
    right = FrameCodec::decode(f.right._buffer, f.right._length, w, h, "right");
    if (left.type() != right.type())
      throw std::invalid_argument("StereoFrame left and right images differ in pixel type");
    return;
  }
  int channels = 0;
  if (encoding == pmesh_MONO8) {
    channels = 1;
  } else if (encoding == pmesh_BGR8) {
    channels = 3;
  } else {
    throw std::invalid_argument("StereoFrame has unknown encoding " + std::to_string(encoding));
  }
  const uint64_t row = static_cast<uint64_t>(f.width) * channels;
  if (f.step < row) {
    throw std::invalid_argument("StereoFrame step " + std::to_string(f.step) +
                                " is less than width x channels = " + std::to_string(row));
  }
  const uint64_t expected = static_cast<uint64_t>(f.step) * f.height;
  if (f.left._length != expected || f.right._length != expected) {
    throw std::invalid_argument("StereoFrame image data sizes (left " +
                                std::to_string(f.left._length) + ", right " +
                                std::to_string(f.right._length) +
                                " bytes) do not match height x step = " + std::to_string(expected));
  }
  const int type = channels == 1 ? CV_8UC1 : CV_8UC3;
  cv::Mat(static_cast<int>(f.height), static_cast<int>(f.width), type, f.left._buffer, f.step)
      .copyTo(left);
  cv::Mat(static_cast<int>(f.height), static_cast<int>(f.width), type, f.right._buffer, f.step)
      .copyTo(right);
}

void fill_obstacle(const StereoResult& r, uint64_t frame_seq, int64_t stamp_ns,
                   double processing_time_s, std::size_t max_points,
                   std::vector<pmesh_Point3>& points, pmesh_StereoObstacle& out) {
  out.stamp_ns = stamp_ns;
  out.frame_seq = frame_seq;
  out.obstacle = r.front.obstacle;
  out.front_distance_m = r.front.obstacle ? r.front.distance_m : 0.f;
  out.disparity_px = r.front.obstacle ? r.front.disparity_px : 0.f;
  out.contour_points = static_cast<uint32_t>(r.stats.searched);
  out.matched_points = static_cast<uint32_t>(r.stats.matched);
  out.processing_time_s = static_cast<float>(processing_time_s);
  out.too_near = r.front.too_near;
  points.clear();
  const std::size_t n = r.region_points.size();
  const std::size_t keep = std::min(n, max_points);
  for (std::size_t i = 0; i < keep; ++i) {
    const cv::Point3f& p = r.region_points[i * n / keep];
    points.push_back(pmesh_Point3{p.x, p.y, p.z});
  }
  borrow_into(out.points, std::span(points));
}

StereoDepthService::StereoDepthService(ServiceContext& context, StereoDepthConfig config)
    : context_(context),
      config_(std::move(config)),
      pipeline_(StereoCalibration::load(config_.calibration_path), config_.pipeline),
      writer_(context.participant()) {
  const StereoCalibration& c = pipeline_.calibration();
  spdlog::info("calibration {}: {}x{}, f {:.1f} px, baseline {:.4f} m; disparities {}..{}",
               config_.calibration_path, c.image_size.width, c.image_size.height, c.focal_px(),
               c.baseline_m(), pipeline_.options().matcher.min_disparity,
               pipeline_.options().matcher.max_disparity);
  config_.max_points = std::min<std::size_t>(config_.max_points, 512);
  config_.debug_every = std::max(config_.debug_every, 1);
}

void StereoDepthService::handle(const cv::Mat& left, const cv::Mat& right, uint64_t frame_seq,
                                int64_t stamp_ns, Clock::time_point received) {
  try {
    const StereoResult& r = pipeline_.process(left, right);
    const double seconds = std::chrono::duration<double>(Clock::now() - received).count();
    pmesh_StereoObstacle out{};
    fill_obstacle(r, frame_seq, stamp_ns == 0 ? now_ns() : stamp_ns, seconds, config_.max_points,
                  points_, out);
    writer_.write(out);
    ++frames_;
    if (r.front.too_near) {
      spdlog::warn(
          "frame {}: obstacle too near to measure (nearer than {:.3f} m: {} contour points at the "
          "largest disparity, {:.0f} px, {:.1f} ms)",
          frame_seq, r.front.distance_m, r.front.beyond_range, r.front.disparity_px, 1e3 * seconds);
    } else if (r.front.obstacle) {
      spdlog::info(
          "frame {}: obstacle at {:.3f} m (disparity {:.1f} px, {} of {} contour points matched, "
          "{:.1f} ms)",
          frame_seq, r.front.distance_m, r.front.disparity_px, r.stats.matched, r.stats.searched,
          1e3 * seconds);
    } else {
      spdlog::info("frame {}: no obstacle in front ({} of {} contour points matched, {:.1f} ms)",
                   frame_seq, r.stats.matched, r.stats.searched, 1e3 * seconds);
    }
    if (!config_.debug_dir.empty() &&
        (frames_ - 1) % static_cast<uint64_t>(config_.debug_every) == 0) {
      write_debug_images(config_.debug_dir, "frame_" + std::to_string(frame_seq), r);
    }
    context_.set_state(pmesh_SERVICE_RUNNING, "frames " + std::to_string(frames_) + ", skipped " +
                                                  std::to_string(skipped_));
  } catch (const std::exception& e) {
    ++skipped_;
    spdlog::error("frame {} skipped: {}", frame_seq, e.what());
    context_.set_state(pmesh_SERVICE_DEGRADED, std::string("frame skipped: ") + e.what());
  }
}

int StereoDepthService::run_dds() {
  Reader<pmesh_StereoFrame> reader(context_.participant(),
                                   {.qos = std::nullopt, .robot = context_.robot()});
  spdlog::info("waiting for StereoFrame of robot {}{}", context_.robot(),
               config_.camera.empty() ? "" : ", camera " + config_.camera);
  context_.set_state(pmesh_SERVICE_RUNNING, "waiting for frames");
  cv::Mat left, right;
  bool have = false;
  uint64_t seq = 0;
  int64_t stamp = 0;
  std::string error;
  Clock::time_point received;
  // Every frame taken is decoded; of those taken at one wake-up only the latest is processed.
  Executor executor;
  executor.add_reader(
      reader,
      [&](const pmesh_StereoFrame& f, const dds_sample_info_t&) {
        if (!config_.camera.empty() && text_of(f.camera) != config_.camera) return;
        received = Clock::now();
        seq = f.seq;
        stamp = f.stamp_ns;
        try {
          decode_stereo_frame(f, left, right);
          have = true;
          error.clear();
        } catch (const std::exception& e) {
          have = false;
          error = e.what();
        }
      },
      [&](std::size_t) {
        if (!error.empty()) {
          ++skipped_;
          spdlog::error("StereoFrame {} skipped: {}", seq, error);
          context_.set_state(pmesh_SERVICE_DEGRADED, "frame skipped: " + error);
          error.clear();
        }
        if (have) handle(left, right, seq, stamp, received);
        have = false;
      });
  executor.spin();
  return 0;
}

int StereoDepthService::run_source(FrameSource& source, bool paced) {
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / std::max(config_.file_rate_hz, 0.01)));
  // Give subscribers a moment to match before the first result (best effort: nothing waits).
  writer_.wait_for_readers(1, std::chrono::seconds(2));
  uint64_t seq = 0;
  auto next = Clock::now();
  cv::Mat left, right;
  while (!context_.stop_requested()) {
    const auto received = Clock::now();
    ++seq;
    try {
      if (!source.next(left, right)) break;
    } catch (const std::exception& e) {
      ++skipped_;
      spdlog::error("pair {} skipped: {}", seq, e.what());
      continue;
    }
    handle(left, right, seq, now_ns(), received);
    if (paced) {
      next += period;
      if (!context_.wait_for(next - Clock::now())) break;
    }
  }
  spdlog::info("done: {} frames processed, {} skipped", frames_, skipped_);
  return 0;
}

int StereoDepthService::run() {
  if (!config_.files.empty()) {
    FileFrameSource source(config_.files, config_.loop_files);
    return run_source(source, true);
  }
  if (!config_.camera_left.empty()) {
    CaptureSource source({config_.camera_left, config_.camera_right, config_.side_by_side,
                          pipeline_.calibration().image_size, 0, false});
    return run_source(source, !source.live());
  }
  return run_dds();
}

}  // namespace pmesh::stereo
