// Inverse norms of the N x N window around every pixel of an 8-bit image: running integer column
// sums of I and I^2 (exact), row box sums, then 1 / sqrt of the (zero-mean) energy, in loops the
// compiler vectorises. Pixels whose window does not fit, or whose energy is under `min_norm2`
// (flat windows), get 0; the window sums of I come out too (exact, for the zero-mean cosine).
// Included inside an anonymous namespace by window_norms.cc (the baseline) and by
// matcher_kernels_avx2.cc, so that each instruction set gets its own vectorised copy and none is
// shared.
//
// out[x] = sum of col[x - N / 2 .. x + N / 2] for x in [from, to): with N fixed at compile time
// the sum unrolls and the loop over x vectorises, instead of a running sum's serial chain.
template <int N>
inline void box_row(const int32_t* __restrict col, int32_t* __restrict out, int from, int to) {
  for (int x = from; x < to; ++x) {
    int32_t acc = 0;
    for (int c = 0; c < N; ++c)
      acc += col[x - N / 2 + c];
    out[x] = acc;
  }
}

// The same for any odd n: a running sum.
inline void box_row_any(const int32_t* col, int32_t* out, int n, int from, int to) {
  const int half = n / 2;
  int32_t acc = 0;
  for (int c = from - half; c <= from + half; ++c)
    acc += col[c];
  for (int x = from;; ++x) {
    out[x] = acc;
    if (x + 1 >= to) break;
    acc += col[x + half + 1] - col[x - half];
  }
}

inline void box_row_n(const int32_t* col, int32_t* out, int n, int from, int to) {
  switch (n) {
    case 5:
      return box_row<5>(col, out, from, to);
    case 9:
      return box_row<9>(col, out, from, to);
    default:
      return box_row_any(col, out, n, from, to);
  }
}

// `scratch` holds 4 * w ints and `energy` w floats; `sums` may be null. Rows [row_begin, row_end)
// are computed; a call that does not start at row 0 continues the previous call's column sums.
inline void window_norm_rows(const uint8_t* gray, std::size_t gray_step, int w, int h, int n,
                             bool zero_mean, float min_norm2, float* inv_norm, std::size_t inv_step,
                             int32_t* sums, std::size_t sums_step, int32_t* scratch, float* energy,
                             int row_begin, int row_end) {
  const int half = n / 2;
  int32_t* col = scratch;         // sum of I over the window's rows, per column
  int32_t* col_sq = col + w;      // sum of I^2
  int32_t* row_sum = col_sq + w;  // window sums of I along the current row
  int32_t* row_sq = row_sum + w;  // window sums of I^2
  if (row_begin == 0) {
    for (int x = 0; x < w; ++x)
      col[x] = col_sq[x] = 0;
    for (int r = 0; r < n; ++r) {
      const uint8_t* g = gray + static_cast<std::size_t>(r) * gray_step;
      for (int x = 0; x < w; ++x) {
        col[x] += g[x];
        col_sq[x] += g[x] * g[x];
      }
    }
  }
  const float inv_nn = 1.0f / static_cast<float>(n * n);
  const int nn = n * n;
  // n^4 255^2 < 2^31 up to n = 13: the zero-mean energy n^2 sum(I^2) - sum(I)^2 is then an exact
  // 32-bit integer and the loop vectorises; larger windows take 64 bits.
  const bool exact32 = n <= 13;
  for (int y = row_begin; y < row_end; ++y) {
    float* out = inv_norm + static_cast<std::size_t>(y) * inv_step;
    int32_t* sum_out = sums != nullptr ? sums + static_cast<std::size_t>(y) * sums_step : nullptr;
    if (y < half || y >= h - half) {
      for (int x = 0; x < w; ++x)
        out[x] = 0;
      if (sum_out != nullptr) {
        for (int x = 0; x < w; ++x)
          sum_out[x] = 0;
      }
      continue;
    }
    if (y > half) {
      const uint8_t* in = gray + static_cast<std::size_t>(y + half) * gray_step;
      const uint8_t* gone = gray + static_cast<std::size_t>(y - half - 1) * gray_step;
      for (int x = 0; x < w; ++x) {
        col[x] += in[x] - gone[x];
        col_sq[x] += in[x] * in[x] - gone[x] * gone[x];
      }
    }
    // The window sums along the row, then the energy and its inverse square root, each in a
    // loop of its own that the compiler vectorises.
    int32_t* s_out = sum_out != nullptr ? sum_out : row_sum;
    box_row_n(col, s_out, n, half, w - half);
    box_row_n(col_sq, row_sq, n, half, w - half);
    if (sum_out != nullptr) {
      for (int x = 0; x < half; ++x)
        sum_out[x] = sum_out[w - 1 - x] = 0;
    }
    if (!zero_mean) {
      for (int x = half; x < w - half; ++x)
        energy[x] = static_cast<float>(row_sq[x]);
    } else if (exact32) {
      for (int x = half; x < w - half; ++x)
        energy[x] = static_cast<float>(nn * row_sq[x] - s_out[x] * s_out[x]) * inv_nn;
    } else {
      for (int x = half; x < w - half; ++x)
        energy[x] = static_cast<float>(static_cast<int64_t>(nn) * row_sq[x] -
                                       static_cast<int64_t>(s_out[x]) * s_out[x]) *
                    inv_nn;
    }
    for (int x = 0; x < half; ++x)
      out[x] = out[w - 1 - x] = 0;
    // Correctly rounded sqrt and division: the same bits for every instruction set.
    // (A multiplication by 0 or 1 rather than a choice: the loop stays branch-free and
    // vectorises.)
    for (int x = half; x < w - half; ++x) {
      const float v = energy[x];
      const float keep = v >= min_norm2 ? 1.0f : 0.0f;
      out[x] = keep / __builtin_sqrtf(v > min_norm2 ? v : min_norm2);
    }
  }
}
