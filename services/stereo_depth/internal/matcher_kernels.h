// The window matcher's vector kernels, one set per instruction set: the inner loop (the cosines of
// one window with the windows at a run of consecutive positions of an image row, and their best),
// the per-frame window norms and the pair rows they read.
//
// The inner loop: The dot products are exact integers, 16 bits x 16 bits -> 32 bits,
// two window columns per multiply-add (pmaddwd on x86-64, its NEON equivalent on ARM); the
// cosine is formed from them with one rounding to float.
//
// Layout: a "pair row" holds, at position k, the two pixels k and k + 1 as two 16-bit lanes of one
// 32-bit word (pixel k in the low lane). Column pair i of a window starting at k is then word
// k + 2 i, so one multiply-add gives, for several consecutive candidates at once, the products of
// two window columns. The window itself is stored the same way (its last odd column with the high
// lane zeroed). The window is read in place from its own pair image (pair i of its row r at word
// 2 i of that row), its odd last column masked on the fly, so nothing is copied per pixel. The
// candidates of one row are contiguous in memory, so they fill whole vectors.
//
// There are several implementations of the same arithmetic: OpenCV's portable 128-bit intrinsics
// (the baseline, any CPU) and, on x86-64, an AVX2 version built apart and chosen at run time when
// the CPU has it. Both give the same numbers, bit for bit. (An AVX-512BW version was measured
// slower than AVX2 on this project's AMD EPYC machines and was dropped.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace pmesh::stereo::internal {

// Fills `out[k]` = g[k] | g[k + 1] << 16 for k < width (g[width] taken as 0).
void make_pair_row(const uint8_t* g, int width, int32_t* out);

// One window against `count` consecutive candidate windows of a row.
struct CandidateRun {
  const int32_t* window = nullptr;  // pair word of the window's top-left pixel
  std::size_t window_stride = 0;    // pair words per row of the window's image
  int rows = 0;                     // the window size n, odd
  int pairs = 0;                    // (n + 1) / 2
  int window_sum = 0;               // the window's intensity sum (zero-mean only)
  float window_inv_norm = 0;        // 1 / |window|
  const int32_t* base = nullptr;    // pair word of the first candidate's top-left pixel
  std::size_t stride = 0;           // pair words per image row
  // Readable for round_up(count, 8) values; only the first `count` are candidates.
  const float* inv_norms = nullptr;  // 1 / |candidate k|, 0 for flat windows
  const int32_t* sums = nullptr;     // candidate k's intensity sum; nullptr: raw windows
  int count = 0;
  bool runner_up = false;  // BestFn also finds the runner-up (BestCandidate::runner_up)
};

// dots[k] = sum over r < rows, i < pairs of dot16(w(r, i), base[r * stride + k + 2 i]) for
// k < round_up(count, 8), where w(r, i) = window[r * window_stride + 2 i], the last pair's high
// lane (the pixel right of the window) taken as 0. Rows must be readable for round_up(count, 8) + 2
// pairs words, and `dots` must hold round_up(count, 8) values.
using CorrelateFn = void (*)(const CandidateRun& run, int32_t* dots);

// scores[k] = the cosine of the window with candidate k, k < count; for zero-mean windows the dot
// product sum(a b) - sum(a) sum(b) / n^2 is formed exactly in integers first. `dots` is scratch;
// `scores` must hold round_up(count, 8) + 16 values (the kernels use the room past `count`).
using ScoreFn = void (*)(const CandidateRun& run, int32_t* dots, float* scores);

// The best candidate of a run: the first position of the largest cosine, with the cosines of its
// neighbours in the run (-2 where it has none) for sub-pixel refinement and, when the run asks
// for it, the runner-up of the uniqueness test (see runner_up_reference; -2 when asked for none).
struct BestCandidate {
  int k = -1;
  float score = -2;
  float before = -2;
  float after = -2;
  float runner_up = -2;
};
using BestFn = BestCandidate (*)(const CandidateRun& run, int32_t* dots, float* scores);

// The per-frame window norms of one image (internal/window_norm_rows.inc), on plain pointers.
struct NormRequest {
  const uint8_t* gray = nullptr;
  std::size_t gray_step = 0;  // bytes per row
  int width = 0;
  int height = 0;
  int window = 0;  // n, odd
  bool zero_mean = false;
  float min_norm2 = 0;
  float* inv_norm = nullptr;
  std::size_t inv_step = 0;  // floats per row
  int32_t* sums = nullptr;   // may be null
  std::size_t sums_step = 0;
  int32_t* scratch = nullptr;  // 4 * width; carries the running column sums between calls
  float* energy = nullptr;     // width
  // The rows computed by one call, [row_begin, row_end) (-1: to the last). An image may be done
  // in consecutive pieces, the first starting at row 0, with the same scratch throughout.
  int row_begin = 0;
  int row_end = -1;
};
using NormsFn = void (*)(const NormRequest& request);

using PairRowFn = void (*)(const uint8_t* g, int width, int32_t* out);  // make_pair_row

// One instruction set's kernels.
struct MatcherKernels {
  std::string_view name;  // "baseline", "avx2"
  CorrelateFn correlate;
  ScoreFn score;
  BestFn best;
  NormsFn norms;
  PairRowFn pair_row;
};

// Every implementation this CPU can run, the baseline first and the fastest last.
const std::vector<MatcherKernels>& matcher_kernels();

// The fastest of them, or the one named by the environment variable PMESH_STEREO_KERNEL (for
// comparisons and diagnosis). Throws std::invalid_argument when that names none of them.
const MatcherKernels& chosen_matcher_kernels();

// Straight from the definition, for tests: the dot products every kernel must give.
void correlate_reference(const CandidateRun& run, int32_t* dots);

// Straight from the definition, for tests: the runner-up every kernel must give, the best of
// `count` scores outside the peak at k. The peak is k's two neighbours and, beyond them, the run
// over which the score keeps falling (s[i - 1] <= s[i] going left, s[i + 1] <= s[i] going right).
// -2 when nothing is left outside it.
float runner_up_reference(const float* s, int count, int k);

// The implementations, each in its own file: the AVX2 one is compiled for AVX2 alone, and only
// called when the CPU has it.
void correlate_baseline(const CandidateRun& run, int32_t* dots);
void score_baseline(const CandidateRun& run, int32_t* dots, float* scores);
BestCandidate best_baseline(const CandidateRun& run, int32_t* dots, float* scores);
void norms_baseline(const NormRequest& request);
void correlate_avx2(const CandidateRun& run, int32_t* dots);
void score_avx2(const CandidateRun& run, int32_t* dots, float* scores);
BestCandidate best_avx2(const CandidateRun& run, int32_t* dots, float* scores);
void norms_avx2(const NormRequest& request);
void pair_row_avx2(const uint8_t* g, int width, int32_t* out);

}  // namespace pmesh::stereo::internal
