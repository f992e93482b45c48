// BilinearRemap: cv::remap(INTER_LINEAR, BORDER_CONSTANT 0) of an 8-bit gray image with fixed
// maps, bit for bit, about twice as fast on CPUs with AVX2. The maps are OpenCV's fixed-point
// ones (CV_16SC2 integer source positions + CV_16UC1 5-bit fractions); they are turned once into
// a byte offset per pixel into a zero-bordered copy of the source, so each frame is two gathers
// and a few integer multiply-adds per eight pixels with no bounds checks. With 5-bit fractions
// OpenCV's 15-bit weights are exact multiples of 32, so the integer result is the same.
#pragma once

#include <opencv2/core.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pmesh::stereo::internal {

class BilinearRemap {
 public:
  // map1 CV_16SC2, map2 CV_16UC1 (cv::initUndistortRectifyMap / cv::convertMaps), the output
  // size; `source` the size of the images to be remapped.
  BilinearRemap(const cv::Mat& map1, const cv::Mat& map2, cv::Size source);

  // `source` is CV_8UC1 of the size given above; `out` becomes CV_8UC1 of the maps' size.
  void apply(const cv::Mat& source, cv::Mat& out);

  // Whether this CPU runs the fast path (AVX2); without it, apply() is a plain C++ loop and
  // cv::remap is the better choice.
  static bool accelerated();

 private:
  cv::Size source_size_;
  cv::Size out_size_;
  cv::Mat padded_;                 // the source with a zero border: 1 left/top, 3 right, 1 bottom
  std::vector<int32_t> offsets_;   // per output pixel: top-left sample's byte offset in padded_
  std::vector<uint16_t> weights_;  // per output pixel: 32 * y fraction + x fraction (0..1023)
};

// The per-frame loops, on plain pointers: out[i] from the 2x2 samples at padded + offsets[i].
void bilinear_remap_scalar(const uint8_t* padded, std::size_t step, const int32_t* offsets,
                           const uint16_t* weights, std::size_t count, uint8_t* out);
void bilinear_remap_avx2(const uint8_t* padded, std::size_t step, const int32_t* offsets,
                         const uint16_t* weights, std::size_t count, uint8_t* out);

}  // namespace pmesh::stereo::internal
