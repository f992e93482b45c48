// The matcher's inner loop: dot products of one window vector with the windows at a run of
// consecutive positions of an image row. Written with GCC/Clang vector types (4 floats, plain
// SSE2 on x86-64, NEON on ARM; no target-specific flags) so that 8 or 16 positions accumulate in
// registers at once: the candidates of one row are contiguous in memory, the window is not.
#pragma once

#include <cstddef>
#include <cstring>

namespace pmesh::stereo::internal {

typedef float Float4 __attribute__((vector_size(16)));

inline Float4 load4(const float* p) {
  Float4 v;
  std::memcpy(&v, p, sizeof v);  // unaligned load
  return v;
}

inline void store4(float* p, Float4 v) {
  std::memcpy(p, &v, sizeof v);
}

// acc[k] = sum over r, c of w[r * n + c] * base[r * stride + k + c], for k < round_up(count, 8).
// `base` points at the top-left pixel of the first candidate window; the rows must be readable
// for round_up(count, 8) + n - 1 floats (the matcher pads its images for this).
inline void correlate_row(const float* w, int n, const float* base, std::size_t stride, int count,
                          float* acc) {
  int kb = 0;
  // Sixteen positions at a time: four independent sums hide the latency of the additions.
  for (; kb + 16 <= count; kb += 16) {
    Float4 a0 = {0, 0, 0, 0}, a1 = a0, a2 = a0, a3 = a0;
    for (int r = 0; r < n; ++r) {
      const float* row = base + static_cast<std::size_t>(r) * stride + kb;
      const float* wr = w + r * n;
      for (int c = 0; c < n; ++c) {
        const float s = wr[c];
        const Float4 b = {s, s, s, s};
        const float* p = row + c;
        a0 += b * load4(p);
        a1 += b * load4(p + 4);
        a2 += b * load4(p + 8);
        a3 += b * load4(p + 12);
      }
    }
    store4(acc + kb, a0);
    store4(acc + kb + 4, a1);
    store4(acc + kb + 8, a2);
    store4(acc + kb + 12, a3);
  }
  for (; kb < count; kb += 8) {
    Float4 a0 = {0, 0, 0, 0}, a1 = a0;
    for (int r = 0; r < n; ++r) {
      const float* row = base + static_cast<std::size_t>(r) * stride + kb;
      const float* wr = w + r * n;
      for (int c = 0; c < n; ++c) {
        const float s = wr[c];
        const Float4 b = {s, s, s, s};
        const float* p = row + c;
        a0 += b * load4(p);
        a1 += b * load4(p + 4);
      }
    }
    store4(acc + kb, a0);
    store4(acc + kb + 4, a1);
  }
}

}  // namespace pmesh::stereo::internal
