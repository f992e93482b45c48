#include "services/stereo_depth/internal/bilinear_remap.h"

#include <cstring>

namespace pmesh::stereo::internal {

BilinearRemap::BilinearRemap(const cv::Mat& map1, const cv::Mat& map2, cv::Size source)
    : source_size_(source), out_size_(map1.size()) {
  CV_Assert(map1.type() == CV_16SC2 && map2.type() == CV_16UC1 && map1.size() == map2.size());
  padded_ = cv::Mat::zeros(source.height + 2, source.width + 4, CV_8U);
  const std::size_t step = padded_.step1();
  const std::size_t count = static_cast<std::size_t>(out_size_.area());
  offsets_.resize(count);
  weights_.resize(count);
  std::size_t i = 0;
  for (int y = 0; y < out_size_.height; ++y) {
    const cv::Vec2s* xy = map1.ptr<cv::Vec2s>(y);
    const uint16_t* frac = map2.ptr<uint16_t>(y);
    for (int x = 0; x < out_size_.width; ++x, ++i) {
      const int sx = xy[x][0], sy = xy[x][1];
      // As cv::remap with BORDER_CONSTANT: a 2x2 footprint wholly outside gives 0 (here: the
      // padded image's top-left corner with weight 1, a zero); a footprint partly outside reads
      // the zero border for its outside samples.
      if (sx >= source.width || sx + 1 < 0 || sy >= source.height || sy + 1 < 0) {
        offsets_[i] = 0;
        weights_[i] = 0;
      } else {
        offsets_[i] = static_cast<int32_t>(static_cast<std::size_t>(sy + 1) * step + (sx + 1));
        weights_[i] = frac[x] & 1023;
      }
    }
  }
}

bool BilinearRemap::accelerated() {
#if PMESH_STEREO_X86_KERNELS
  static const bool avx2 = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return avx2;
#else
  return false;
#endif
}

void BilinearRemap::apply(const cv::Mat& source, cv::Mat& out) {
  CV_Assert(source.type() == CV_8UC1 && source.size() == source_size_);
  for (int y = 0; y < source.rows; ++y)
    std::memcpy(padded_.ptr<uint8_t>(y + 1) + 1, source.ptr<uint8_t>(y), source.cols);
  out.create(out_size_, CV_8UC1);
  CV_Assert(out.isContinuous());
  const std::size_t count = offsets_.size();
#if PMESH_STEREO_X86_KERNELS
  if (accelerated()) {
    bilinear_remap_avx2(padded_.ptr<uint8_t>(), padded_.step1(), offsets_.data(), weights_.data(),
                        count, out.ptr<uint8_t>());
    return;
  }
#endif
  bilinear_remap_scalar(padded_.ptr<uint8_t>(), padded_.step1(), offsets_.data(), weights_.data(),
                        count, out.ptr<uint8_t>());
}

void bilinear_remap_scalar(const uint8_t* padded, std::size_t step, const int32_t* offsets,
                           const uint16_t* weights, std::size_t count, uint8_t* out) {
  for (std::size_t i = 0; i < count; ++i) {
    const uint8_t* p = padded + offsets[i];
    const int ax = weights[i] & 31, ay = weights[i] >> 5;
    const int top = p[0] * (32 - ax) + p[1] * ax;
    const int bottom = p[step] * (32 - ax) + p[step + 1] * ax;
    out[i] = static_cast<uint8_t>((top * (32 - ay) + bottom * ay + 512) >> 10);
  }
}

}  // namespace pmesh::stereo::internal
