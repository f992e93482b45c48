#include "sim_ode/stereo_frame_publisher.h"

#include <span>
#include <stdexcept>
#include <vector>

#include "idl/runtime/idl_fields.h"

namespace pmesh::sim {

void fill_stereo_frame(const StereoImages& images, const std::string& camera,
                       pmesh_StereoFrame& out) {
  const cv::Mat& l = images.left;
  const cv::Mat& r = images.right;
  const int type = images.format == PixelFormat::Mono8 ? CV_8UC1 : CV_8UC3;
  if (l.empty() || l.type() != type || r.type() != type || l.size() != r.size() ||
      !l.isContinuous() || !r.isContinuous()) {
    throw std::invalid_argument(
        "StereoFrame: the pair must be two continuous images of one size "
        "and the format's type");
  }
  set_text(out.camera, camera);
  out.stamp_ns = images.stamp_ns;
  out.width = static_cast<uint32_t>(l.cols);
  out.height = static_cast<uint32_t>(l.rows);
  out.encoding = images.format == PixelFormat::Mono8 ? pmesh_MONO8 : pmesh_BGR8;
  out.step = static_cast<uint32_t>(l.step[0]);
  const std::size_t bytes = l.step[0] * static_cast<std::size_t>(l.rows);
  borrow_into(out.left, std::span<const uint8_t>(l.data, bytes));
  borrow_into(out.right, std::span<const uint8_t>(r.data, bytes));
}

void StereoFramePublisher::publish(const StereoImages& images) {
  pmesh_StereoFrame sample{};
  fill_stereo_frame(images, camera_, sample);
  if (codec_ && codec_->encoding() != stereo::FrameEncoding::kRaw) {
    // Each image compressed on its own, as stereo-camera sends them; the bytes live until the
    // write returns.
    std::vector<uint8_t> left;
    std::vector<uint8_t> right;
    codec_->encode(images.left, left);
    codec_->encode(images.right, right);
    sample.encoding = codec_->encoding() == stereo::FrameEncoding::kJpeg ? pmesh_JPEG : pmesh_PNG;
    sample.step = 0;
    borrow_into(sample.left, std::span<const uint8_t>(left.data(), left.size()));
    borrow_into(sample.right, std::span<const uint8_t>(right.data(), right.size()));
    writer_.write(sample);
    return;
  }
  writer_.write(sample);
}

}  // namespace pmesh::sim
