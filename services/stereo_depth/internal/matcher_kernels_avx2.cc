// The matcher's kernels with 256-bit AVX2 vectors: eight candidate positions per multiply-add.
// This file is compiled with -mavx2 and everything it defines for itself has internal linkage or
// an AVX2-only name, so that no function compiled for AVX2 can be shared with code that runs on
// older CPUs.
#include <immintrin.h>

#include <algorithm>

#include "services/stereo_depth/internal/matcher_kernels.h"

namespace pmesh::stereo::internal {
namespace {
#include "services/stereo_depth/internal/kernel_common.inc"
#include "services/stereo_depth/internal/window_norm_rows.inc"

// `Blocks` accumulators of eight positions each, starting at position kb. `Pairs` > 0 fixes the
// window width at compile time (the common windows, fully unrolled); 0 reads it from the run. A
// single block keeps two partial sums (even and odd window rows) so that its additions do not
// form one long serial chain; integer addition makes the order irrelevant.
template <int Blocks, int Pairs>
inline void correlate_block(const CandidateRun& run, int kb, int32_t* dots) {
  const int pairs = Pairs > 0 ? Pairs : run.pairs;
  constexpr int kSums = Blocks == 1 ? 2 : Blocks;
  __m256i a[kSums];
  for (int b = 0; b < kSums; ++b)
    a[b] = _mm256_setzero_si256();
  for (int r = 0; r < run.rows; ++r) {
    const int32_t* row = run.base + static_cast<std::size_t>(r) * run.stride + kb;
    for (int i = 0; i < pairs; ++i) {
      const __m256i v = _mm256_set1_epi32(window_pair(run, r, i));
      const int32_t* p = row + 2 * i;
      for (int b = 0; b < Blocks; ++b) {
        const __m256i c = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 8 * b));
        const int sum = Blocks == 1 ? (r & 1) : b;
        a[sum] = _mm256_add_epi32(a[sum], _mm256_madd_epi16(v, c));
      }
    }
  }
  if constexpr (Blocks == 1) a[0] = _mm256_add_epi32(a[0], a[1]);
  for (int b = 0; b < Blocks; ++b)
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dots + kb + 8 * b), a[b]);
}

template <int Pairs>
inline void correlate_run(const CandidateRun& run, int32_t* dots) {
  int kb = 0;
  // The whole coarse range in one pass (each window word loaded once); four or more independent
  // sums of eight hide the latency of the additions.
  for (; kb + 64 <= run.count; kb += 64)
    correlate_block<8, Pairs>(run, kb, dots);
  for (; kb + 32 <= run.count; kb += 32)
    correlate_block<4, Pairs>(run, kb, dots);
  for (; kb + 16 <= run.count; kb += 16)
    correlate_block<2, Pairs>(run, kb, dots);
  for (; kb < run.count; kb += 8)
    correlate_block<1, Pairs>(run, kb, dots);
}

inline int first_argmax(float* s, int count) {
  // Whole vectors, the lanes past `count` of the last one replaced by -inf; the vector maximum;
  // then the first lane equal to it.
  const int blocks = (count + 7) / 8;
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 past_end = _mm256_castsi256_ps(
      _mm256_cmpgt_epi32(lane, _mm256_set1_epi32(count - 8 * (blocks - 1) - 1)));
  float* last = s + 8 * (blocks - 1);
  _mm256_storeu_ps(
      last, _mm256_blendv_ps(_mm256_loadu_ps(last), _mm256_set1_ps(-__builtin_inff()), past_end));
  __m256 m = _mm256_loadu_ps(s);
  for (int b = 1; b < blocks; ++b)
    m = _mm256_max_ps(m, _mm256_loadu_ps(s + 8 * b));
  __m128 h = _mm_max_ps(_mm256_castps256_ps128(m), _mm256_extractf128_ps(m, 1));
  h = _mm_max_ps(h, _mm_movehl_ps(h, h));
  h = _mm_max_ss(h, _mm_shuffle_ps(h, h, 1));
  const __m256 best = _mm256_set1_ps(_mm_cvtss_f32(h));
  for (int b = 0;; ++b) {
    const int eq = _mm256_movemask_ps(_mm256_cmp_ps(_mm256_loadu_ps(s + 8 * b), best, _CMP_EQ_OQ));
    if (eq != 0) return 8 * b + __builtin_ctz(static_cast<unsigned>(eq));
  }
}

// The peak's bounds eight positions at a time (one compare of each score with its neighbour, the
// first fall found by a bit scan), then the maximum of everything outside them in whole vectors.
// Branches only where a peak is wider than eight: almost never mispredicted.
inline float peak_runner_up(const float* s, int count, int k) {
  // a: the peak's first position, the largest i in [1, k - 1] with s[i - 1] > s[i], else 0.
  int a = 0;
  for (int hi = k - 1; hi >= 1;) {
    const int lo = hi >= 8 ? hi - 7 : 1;
    const __m256 rise =
        _mm256_cmp_ps(_mm256_loadu_ps(s + lo - 1), _mm256_loadu_ps(s + lo), _CMP_GT_OQ);
    const unsigned m = static_cast<unsigned>(_mm256_movemask_ps(rise)) & ((2u << (hi - lo)) - 1);
    if (m != 0) {
      a = lo + 31 - __builtin_clz(m);
      break;
    }
    hi = lo - 1;
  }
  // b: the peak's last position, the smallest i in [k + 1, count - 2] with s[i + 1] > s[i],
  // else count - 1.
  int b = count - 1;
  for (int lo = k + 1; lo <= count - 2;) {
    const int hi = std::min(count - 2, lo + 7);
    const __m256 rise =
        _mm256_cmp_ps(_mm256_loadu_ps(s + lo + 1), _mm256_loadu_ps(s + lo), _CMP_GT_OQ);
    const unsigned m = static_cast<unsigned>(_mm256_movemask_ps(rise)) & ((2u << (hi - lo)) - 1);
    if (m != 0) {
      b = lo + __builtin_ctz(m);
      break;
    }
    lo = hi + 1;
  }
  // Positions i < a or b < i < count count; the others are -2.
  const __m256 none = _mm256_set1_ps(-2);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i va = _mm256_set1_epi32(a);
  const __m256i vb = _mm256_set1_epi32(b);
  const __m256i vc = _mm256_set1_epi32(count);
  __m256 r = none;
  for (int i0 = 0; i0 < count; i0 += 8) {
    const __m256i i = _mm256_add_epi32(lane, _mm256_set1_epi32(i0));
    const __m256i keep =
        _mm256_or_si256(_mm256_cmpgt_epi32(va, i),
                        _mm256_and_si256(_mm256_cmpgt_epi32(i, vb), _mm256_cmpgt_epi32(vc, i)));
    r = _mm256_max_ps(r,
                      _mm256_blendv_ps(none, _mm256_loadu_ps(s + i0), _mm256_castsi256_ps(keep)));
  }
  __m128 h = _mm_max_ps(_mm256_castps256_ps128(r), _mm256_extractf128_ps(r, 1));
  h = _mm_max_ps(h, _mm_movehl_ps(h, h));
  h = _mm_max_ss(h, _mm_shuffle_ps(h, h, 1));
  return _mm_cvtss_f32(h);
}

// One call per search does everything (correlation, cosines, argmax) with the window width fixed
// at compile time for the common windows: no further calls, no runtime loop bounds.
template <int Pairs>
BestCandidate best_run(const CandidateRun& run, int32_t* dots, float* scores) {
  correlate_run<Pairs>(run, dots);
  cosines_from_dots(run, dots, scores);
  return best_from_scores(run, scores);
}

}  // namespace

void correlate_avx2(const CandidateRun& run, int32_t* dots) {
  switch (run.pairs) {
    case 3:  // 5 x 5, the coarse window
      return correlate_run<3>(run, dots);
    case 5:  // 9 x 9, the default window
      return correlate_run<5>(run, dots);
    default:
      return correlate_run<0>(run, dots);
  }
}

void score_avx2(const CandidateRun& run, int32_t* dots, float* scores) {
  correlate_avx2(run, dots);
  cosines_from_dots(run, dots, scores);
}

BestCandidate best_avx2(const CandidateRun& run, int32_t* dots, float* scores) {
  switch (run.pairs) {
    case 3:
      return best_run<3>(run, dots, scores);
    case 5:
      return best_run<5>(run, dots, scores);
    default:
      return best_run<0>(run, dots, scores);
  }
}

}  // namespace pmesh::stereo::internal

namespace pmesh::stereo::internal {

void pair_row_avx2(const uint8_t* g, int width, int32_t* out) {
  pair_row_loop(g, width, out);
}

void norms_avx2(const NormRequest& q) {
  window_norm_rows(q.gray, q.gray_step, q.width, q.height, q.window, q.zero_mean, q.min_norm2,
                   q.inv_norm, q.inv_step, q.sums, q.sums_step, q.scratch, q.energy, q.row_begin,
                   q.row_end < 0 ? q.height : q.row_end);
}

}  // namespace pmesh::stereo::internal
