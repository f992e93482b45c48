#include "services/stereo_depth/frame_codec.h"

#include <opencv2/imgcodecs.hpp>

#include <stdexcept>

namespace pmesh::stereo {

FrameEncoding parse_frame_encoding(const std::string& name) {
  if (name == "raw") return FrameEncoding::kRaw;
  if (name == "jpeg") return FrameEncoding::kJpeg;
  if (name == "png") return FrameEncoding::kPng;
  throw std::invalid_argument("unknown frame encoding '" + name + "' (raw, jpeg or png)");
}

const char* to_string(FrameEncoding encoding) {
  switch (encoding) {
    case FrameEncoding::kRaw:
      return "raw";
    case FrameEncoding::kJpeg:
      return "jpeg";
    case FrameEncoding::kPng:
      return "png";
  }
  return "?";
}

FrameCodec::FrameCodec(FrameEncoding encoding, int jpeg_quality, int png_level)
    : encoding_(encoding) {
  if (jpeg_quality < 1 || jpeg_quality > 100)
    throw std::invalid_argument("JPEG quality must be 1..100");
  if (png_level < 0 || png_level > 9) throw std::invalid_argument("PNG level must be 0..9");
  if (encoding_ == FrameEncoding::kJpeg) params_ = {cv::IMWRITE_JPEG_QUALITY, jpeg_quality};
  // Level 1: the fastest deflate; higher levels gain little on camera images and cost much.
  if (encoding_ == FrameEncoding::kPng) params_ = {cv::IMWRITE_PNG_COMPRESSION, png_level};
}

void FrameCodec::encode(const cv::Mat& image, std::vector<uint8_t>& out) const {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    throw std::invalid_argument("frame codec needs a non-empty 8-bit gray or BGR image");
  if (encoding_ == FrameEncoding::kRaw) {
    const std::size_t row = static_cast<std::size_t>(image.cols) * image.elemSize();
    out.resize(row * static_cast<std::size_t>(image.rows));
    for (int y = 0; y < image.rows; ++y)
      std::copy_n(image.ptr<uint8_t>(y), row, out.data() + row * static_cast<std::size_t>(y));
    return;
  }
  if (!cv::imencode(encoding_ == FrameEncoding::kJpeg ? ".jpg" : ".png", image, out, params_))
    throw std::runtime_error(std::string("cannot encode the image as ") + to_string(encoding_));
}

cv::Mat FrameCodec::decode(const uint8_t* data, std::size_t size, int width, int height,
                           const char* which) {
  const std::string what = std::string("StereoFrame ") + which + " image: ";
  if (data == nullptr || size == 0) throw std::invalid_argument(what + "no compressed data");
  if (size > static_cast<std::size_t>(INT32_MAX))
    throw std::invalid_argument(what + "compressed data implausibly large");
  cv::Mat image;
  try {
    const cv::Mat bytes(1, static_cast<int>(size), CV_8UC1, const_cast<uint8_t*>(data));
    image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw std::invalid_argument(what + "corrupt compressed data (" + e.what() + ")");
  }
  if (image.empty())
    throw std::invalid_argument(what + "corrupt compressed data (" + std::to_string(size) +
                                " bytes that decode to no image)");
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    throw std::invalid_argument(what + "decodes to " + std::to_string(image.channels()) +
                                " channels of " + std::to_string(8 * image.elemSize1()) +
                                " bits, not 8-bit gray or BGR");
  }
  if (image.cols != width || image.rows != height) {
    throw std::invalid_argument(what + "decodes to " + std::to_string(image.cols) + "x" +
                                std::to_string(image.rows) + ", the frame says " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  return image;
}

}  // namespace pmesh::stereo
