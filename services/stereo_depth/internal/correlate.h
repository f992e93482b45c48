// The matcher's inner loop: dot products of one window vector with the windows at a run of
// consecutive positions of an image row, eight positions at a time so that the compiler keeps
// the eight sums in registers and vectorises the loop over them.
#pragma once

#include <cstddef>

namespace pmesh::stereo::internal {

// acc[k] = sum over r, c of w[r * n + c] * base[r * stride + k + c], for k < round_up(count, 8).
// `base` points at the top-left pixel of the first candidate window; the rows must be readable
// for round_up(count, 8) + n - 1 floats (the matcher pads its images for this).
inline void correlate_row(const float* w, int n, const float* base, std::size_t stride, int count,
                          float* acc) {
  for (int kb = 0; kb < count; kb += 8) {
    float t0 = 0, t1 = 0, t2 = 0, t3 = 0, t4 = 0, t5 = 0, t6 = 0, t7 = 0;
    for (int r = 0; r < n; ++r) {
      const float* row = base + static_cast<std::size_t>(r) * stride + kb;
      const float* wr = w + r * n;
      for (int c = 0; c < n; ++c) {
        const float a = wr[c];
        const float* p = row + c;
        t0 += a * p[0];
        t1 += a * p[1];
        t2 += a * p[2];
        t3 += a * p[3];
        t4 += a * p[4];
        t5 += a * p[5];
        t6 += a * p[6];
        t7 += a * p[7];
      }
    }
    acc[kb + 0] = t0;
    acc[kb + 1] = t1;
    acc[kb + 2] = t2;
    acc[kb + 3] = t3;
    acc[kb + 4] = t4;
    acc[kb + 5] = t5;
    acc[kb + 6] = t6;
    acc[kb + 7] = t7;
  }
}

}  // namespace pmesh::stereo::internal
