#include "services/stereo_depth/internal/window_norms.h"

#include <opencv2/core/hal/intrin.hpp>

#include <cmath>

namespace pmesh::stereo::internal {

void window_inverse_norms(const cv::Mat& gray, int n, bool zero_mean, float min_norm2,
                          cv::Mat& inv_norm, std::vector<int>& scratch, std::vector<float>& energy,
                          cv::Mat* sums) {
  CV_Assert(gray.type() == CV_8UC1 && n % 2 == 1 && gray.cols >= n && gray.rows >= n);
  const int w = gray.cols, h = gray.rows, half = n / 2;
  inv_norm.create(h, w, CV_32F);
  if (sums != nullptr) {
    sums->create(h, w, CV_32S);
    sums->setTo(0);
  }
  scratch.assign(static_cast<std::size_t>(2 * w), 0);
  energy.resize(static_cast<std::size_t>(w));
  int* col = scratch.data();  // sum of I over the window's rows, per column
  int* col_sq = col + w;      // sum of I^2
  for (int r = 0; r < n; ++r) {
    const uchar* g = gray.ptr<uchar>(r);
    for (int x = 0; x < w; ++x) {
      col[x] += g[x];
      col_sq[x] += g[x] * g[x];
    }
  }
  const float inv_nn = 1.0f / static_cast<float>(n * n);
  const long long nn = static_cast<long long>(n) * n;
  for (int y = 0; y < h; ++y) {
    float* out = inv_norm.ptr<float>(y);
    if (y < half || y >= h - half) {
      for (int x = 0; x < w; ++x)
        out[x] = 0;
      continue;
    }
    if (y > half) {
      const uchar* in = gray.ptr<uchar>(y + half);
      const uchar* gone = gray.ptr<uchar>(y - half - 1);
      for (int x = 0; x < w; ++x) {
        col[x] += in[x] - gone[x];
        col_sq[x] += in[x] * in[x] - gone[x] * gone[x];
      }
    }
    int s = 0, ss = 0;
    for (int c = 0; c < n; ++c) {
      s += col[c];
      ss += col_sq[c];
    }
    float* e = energy.data();
    int* sum_row = sums != nullptr ? sums->ptr<int>(y) : nullptr;
    for (int x = half;; ++x) {
      // n^2 times the zero-mean energy is an exact integer; only the final scaling rounds.
      e[x] = zero_mean ? static_cast<float>(nn * ss - static_cast<long long>(s) * s) * inv_nn
                       : static_cast<float>(ss);
      if (sum_row != nullptr) sum_row[x] = s;
      if (x + half + 1 >= w) break;
      s += col[x + half + 1] - col[x - half];
      ss += col_sq[x + half + 1] - col_sq[x - half];
    }
    for (int x = 0; x < half; ++x)
      out[x] = out[w - 1 - x] = 0;
    int x = half;
#if CV_SIMD128
    // OpenCV's portable 128-bit intrinsics (SSE2 on x86-64, NEON on ARM).
    const cv::v_float32x4 vmin = cv::v_setall_f32(min_norm2), one = cv::v_setall_f32(1.0f),
                          zero = cv::v_setzero_f32();
    for (; x + 4 <= w - half; x += 4) {
      const cv::v_float32x4 v = cv::v_load(e + x);
      const cv::v_float32x4 r = one / cv::v_sqrt(cv::v_max(v, vmin));
      cv::v_store(out + x, cv::v_select(v >= vmin, r, zero));
    }
#endif
    for (; x < w - half; ++x) {
      const float v = e[x];
      const float clamped = v > min_norm2 ? v : min_norm2;
      const float r = 1.0f / std::sqrt(clamped);
      out[x] = v >= min_norm2 ? r : 0.0f;
    }
  }
}

}  // namespace pmesh::stereo::internal
