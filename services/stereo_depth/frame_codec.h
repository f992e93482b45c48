// FrameCodec: one camera image to and from the bytes a StereoFrame carries: raw rows, or JPEG
// (lossy, at a set quality) or PNG (lossless) through cv::imencode / cv::imdecode. Compressed
// frames are for the wireless link: a raw 640x480 pair is about 600 KB, hundreds of UDP
// fragments, and at a few percent loss a best-effort frame almost never arrives whole.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace pmesh::stereo {

enum class FrameEncoding { kRaw, kJpeg, kPng };

// "raw", "jpeg", "png" (throws std::invalid_argument for anything else).
FrameEncoding parse_frame_encoding(const std::string& name);
const char* to_string(FrameEncoding encoding);

class FrameCodec {
 public:
  // `jpeg_quality` 1..100, `png_level` 0..9 (throws std::invalid_argument outside).
  explicit FrameCodec(FrameEncoding encoding, int jpeg_quality = 85, int png_level = 1);

  // Encodes an 8-bit gray or BGR image. Raw: its rows, packed (step = width x channels).
  void encode(const cv::Mat& image, std::vector<uint8_t>& out) const;

  // Decodes `size` bytes of a compressed (JPEG or PNG) image that must come out `width` x
  // `height`, 8-bit gray or BGR as encoded. `which` names the image in errors ("left"). Throws
  // std::invalid_argument naming what is wrong (corrupt data, wrong size or pixel type); never
  // crashes on bad bytes.
  static cv::Mat decode(const uint8_t* data, std::size_t size, int width, int height,
                        const char* which);

  FrameEncoding encoding() const { return encoding_; }

 private:
  FrameEncoding encoding_;
  std::vector<int> params_;
};

}  // namespace pmesh::stereo
