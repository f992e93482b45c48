// The parts of the matcher's kernels that are plain C++: included inside an anonymous namespace by
// each kernel's file, so that every instruction set gets its own (vectorised) copy and no copy is
// shared between them. `CORRELATE` must name that file's correlate function.

// Pair words of one image row: out[k] = g[k] | g[k + 1] << 16 for k < width (g[width] as 0).
inline void pair_row_loop(const uint8_t* __restrict g, int width, int32_t* __restrict out) {
  for (int k = 0; k + 1 < width; ++k)
    out[k] = static_cast<int32_t>(g[k]) | (static_cast<int32_t>(g[k + 1]) << 16);
  out[width - 1] = g[width - 1];
}

// The window's pair word i of row r; the last pair's high lane is the pixel right of the window.
inline int32_t window_pair(const pmesh::stereo::internal::CandidateRun& run, int r, int i) {
  const int32_t w = run.window[static_cast<std::size_t>(r) * run.window_stride + 2 * i];
  return i == run.pairs - 1 ? (w & 0xffff) : w;
}

// The cosines of a candidate run from its exact integer dot products: one rounding to float, then
// two multiplications in a fixed order, so every kernel gives the same bits.
//
// All round_up(count, 8) values are formed (those past `count` are garbage, never used): loops of
// whole vectors, with no scalar tail for the short runs of the fine search. The candidate arrays
// are readable that far (see CandidateRun).
inline void cosines_from_dots(const pmesh::stereo::internal::CandidateRun& run,
                              const int32_t* __restrict dots, float* __restrict out) {
  const float* __restrict in = run.inv_norms;
  const int count = (run.count + 7) & ~7;
  if (run.sums == nullptr) {
    const float inv1 = run.window_inv_norm;
    for (int k = 0; k < count; ++k)
      out[k] = static_cast<float>(dots[k]) * inv1 * in[k];
    return;
  }
  const int32_t* __restrict sb = run.sums;
  const int nn = run.rows * run.rows;
  const int sum1 = run.window_sum;
  const float scale = run.window_inv_norm / static_cast<float>(nn);
  if (run.rows <= 13) {
    // n^4 255^2 < 2^31: 32-bit integers are exact (and vectorise). The lanes past run.count
    // (padding to whole vectors) hold whatever the buffers held, and their products can
    // overflow; their scores are never read, but signed overflow is undefined, so the sums are
    // formed modulo 2^32, which leaves every real lane exactly as it was.
    const auto unn = static_cast<uint32_t>(nn), usum1 = static_cast<uint32_t>(sum1);
    for (int k = 0; k < count; ++k) {
      const uint32_t centred =
          unn * static_cast<uint32_t>(dots[k]) - usum1 * static_cast<uint32_t>(sb[k]);
      out[k] = static_cast<float>(static_cast<int32_t>(centred)) * scale * in[k];
    }
  } else {
    for (int k = 0; k < count; ++k)
      out[k] = static_cast<float>(static_cast<int64_t>(nn) * dots[k] -
                                  static_cast<int64_t>(sum1) * sb[k]) *
               scale * in[k];
  }
}

// Each kernel's file defines first_argmax(s, count): the first position of the largest of
// `count` >= 1 finite scores, where s[count .. count + 15] may be overwritten (the same answer as
// the obvious loop with a strict `>`, without its serial compare-and-branch chain).
inline int first_argmax(float* s, int count);

// Each kernel's file defines peak_runner_up(s, count, k): runner_up_reference's answer, reading
// s[0 .. round_up(count, 8) + 8) (the values past `count` are ignored).
inline float peak_runner_up(const float* s, int count, int k);

// The best candidate, and the runner-up from the same scores while they are still in the cache
// (no second call, no copy).
inline pmesh::stereo::internal::BestCandidate best_from_scores(
    const pmesh::stereo::internal::CandidateRun& run, float* s) {
  const int count = run.count;
  pmesh::stereo::internal::BestCandidate b;
  b.k = first_argmax(s, count);
  b.score = s[b.k];
  if (b.k > 0) b.before = s[b.k - 1];
  if (b.k + 1 < count) b.after = s[b.k + 1];
  if (run.runner_up) b.runner_up = peak_runner_up(s, count, b.k);
  return b;
}
