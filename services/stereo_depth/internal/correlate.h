// The matcher's inner loop: exact integer dot products of one window with the windows at a run of
// consecutive positions of an image row, 16 bits x 16 bits -> 32 bits, two window columns per
// multiply-add (OpenCV's portable 128-bit intrinsics: pmaddwd on x86-64 SSE2, NEON on ARM).
//
// Layout: a "pair row" holds, at position k, the two pixels k and k + 1 as two 16-bit lanes of one
// 32-bit word (pixel k in the low lane). Column pair i of a window starting at k is then word
// k + 2 i, so one multiply-add gives, for four consecutive candidates at once, the products of two
// window columns. The window itself is stored the same way (its last odd column with the high
// lane zeroed). The candidates of one row are contiguous in memory; 8 or 16 of them accumulate in
// registers at once.
#pragma once

#include <opencv2/core/hal/intrin.hpp>

#include <cstddef>
#include <cstdint>

namespace pmesh::stereo::internal {

// Fills `out[k]` = g[k] | g[k + 1] << 16 for k < width (g[width] taken as 0).
inline void make_pair_row(const uint8_t* g, int width, int32_t* out) {
  for (int k = 0; k + 1 < width; ++k)
    out[k] = static_cast<int32_t>(g[k]) | (static_cast<int32_t>(g[k + 1]) << 16);
  out[width - 1] = g[width - 1];
}

// acc[k] = sum over r < rows, i < pairs of dot16(w[r * pairs + i], base[r * stride + k + 2 i]),
// for k < round_up(count, 8). `base` points at the pair word of the first candidate window's
// top-left pixel; rows must be readable for round_up(count, 8) + 2 pairs + 2 words.
inline void correlate_pairs(const int32_t* w, int rows, int pairs, const int32_t* base,
                            std::size_t stride, int count, int32_t* acc) {
#if CV_SIMD128
  int kb = 0;
  // Sixteen positions at a time: four independent sums hide the latency of the additions.
  for (; kb + 16 <= count; kb += 16) {
    cv::v_int32x4 a0 = cv::v_setzero_s32(), a1 = a0, a2 = a0, a3 = a0;
    for (int r = 0; r < rows; ++r) {
      const int32_t* row = base + static_cast<std::size_t>(r) * stride + kb;
      const int32_t* wr = w + r * pairs;
      for (int i = 0; i < pairs; ++i) {
        const cv::v_int16x8 b = cv::v_reinterpret_as_s16(cv::v_setall_s32(wr[i]));
        const int32_t* p = row + 2 * i;
        a0 += cv::v_dotprod(b, cv::v_reinterpret_as_s16(cv::v_load(p)));
        a1 += cv::v_dotprod(b, cv::v_reinterpret_as_s16(cv::v_load(p + 4)));
        a2 += cv::v_dotprod(b, cv::v_reinterpret_as_s16(cv::v_load(p + 8)));
        a3 += cv::v_dotprod(b, cv::v_reinterpret_as_s16(cv::v_load(p + 12)));
      }
    }
    cv::v_store(acc + kb, a0);
    cv::v_store(acc + kb + 4, a1);
    cv::v_store(acc + kb + 8, a2);
    cv::v_store(acc + kb + 12, a3);
  }
  for (; kb < count; kb += 8) {
    cv::v_int32x4 a0 = cv::v_setzero_s32(), a1 = a0;
    for (int r = 0; r < rows; ++r) {
      const int32_t* row = base + static_cast<std::size_t>(r) * stride + kb;
      const int32_t* wr = w + r * pairs;
      for (int i = 0; i < pairs; ++i) {
        const cv::v_int16x8 b = cv::v_reinterpret_as_s16(cv::v_setall_s32(wr[i]));
        const int32_t* p = row + 2 * i;
        a0 += cv::v_dotprod(b, cv::v_reinterpret_as_s16(cv::v_load(p)));
        a1 += cv::v_dotprod(b, cv::v_reinterpret_as_s16(cv::v_load(p + 4)));
      }
    }
    cv::v_store(acc + kb, a0);
    cv::v_store(acc + kb + 4, a1);
  }
#else
  const int padded = (count + 7) & ~7;
  for (int k = 0; k < padded; ++k) {
    int32_t s = 0;
    for (int r = 0; r < rows; ++r) {
      const int32_t* row = base + static_cast<std::size_t>(r) * stride + k;
      for (int i = 0; i < pairs; ++i) {
        const int32_t a = w[r * pairs + i], b = row[2 * i];
        s += static_cast<int16_t>(a & 0xffff) * static_cast<int16_t>(b & 0xffff) +
             static_cast<int16_t>(a >> 16) * static_cast<int16_t>(b >> 16);
      }
    }
    acc[k] = s;
  }
#endif
}

}  // namespace pmesh::stereo::internal
