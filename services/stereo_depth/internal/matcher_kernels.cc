#include "services/stereo_depth/internal/matcher_kernels.h"

#include <opencv2/core/hal/intrin.hpp>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace pmesh::stereo::internal {
namespace {
#include "services/stereo_depth/internal/kernel_common.inc"

inline int first_argmax(float* s, int count) {
  // Eight running maxima side by side (vector max instructions), then the first score equal to
  // their maximum.
  float lanes[8];
  for (float& l : lanes)
    l = s[0];
  int k = 0;
  for (; k + 8 <= count; k += 8) {
    for (int j = 0; j < 8; ++j)
      lanes[j] = lanes[j] < s[k + j] ? s[k + j] : lanes[j];
  }
  float best = lanes[0];
  for (int j = 1; j < 8; ++j)
    best = best < lanes[j] ? lanes[j] : best;
  for (; k < count; ++k)
    best = best < s[k] ? s[k] : best;
  int i = 0;
  while (s[i] != best)
    ++i;
  return i;
}

// The peak's bounds by the definition's walk, then the two maxima outside it in running lanes.
inline float peak_runner_up(const float* s, int count, int k) {
  int a = k - 1, b = k + 1;
  while (a > 0 && s[a - 1] <= s[a])
    --a;
  while (b < count - 1 && s[b + 1] <= s[b])
    ++b;
  float lanes[8] = {-2, -2, -2, -2, -2, -2, -2, -2};
  auto lane_max = [&](int from, int to) {  // [from, to)
    int i = from;
    for (; i + 8 <= to; i += 8) {
      for (int j = 0; j < 8; ++j)
        lanes[j] = lanes[j] < s[i + j] ? s[i + j] : lanes[j];
    }
    for (; i < to; ++i)
      lanes[0] = lanes[0] < s[i] ? s[i] : lanes[0];
  };
  lane_max(0, a);
  lane_max(b + 1, count);
  float r = -2;
  for (const float l : lanes)
    r = r < l ? l : r;
  return r;
}
}  // namespace

float runner_up_reference(const float* s, int count, int k) {
  int a = k - 1, b = k + 1;
  while (a > 0 && s[a - 1] <= s[a])
    --a;
  while (b < count - 1 && s[b + 1] <= s[b])
    ++b;
  float r = -2;
  for (int i = 0; i < count; ++i) {
    if (i < a || i > b) r = std::max(r, s[i]);
  }
  return r;
}

void make_pair_row(const uint8_t* g, int width, int32_t* out) {
  pair_row_loop(g, width, out);
}

void correlate_reference(const CandidateRun& run, int32_t* dots) {
  const int padded = (run.count + 7) & ~7;
  for (int k = 0; k < padded; ++k) {
    int32_t s = 0;
    for (int r = 0; r < run.rows; ++r) {
      const int32_t* row = run.base + static_cast<std::size_t>(r) * run.stride + k;
      for (int i = 0; i < run.pairs; ++i) {
        int32_t a = run.window[static_cast<std::size_t>(r) * run.window_stride + 2 * i];
        if (i == run.pairs - 1) a &= 0xffff;
        const int32_t b = row[2 * i];
        s += static_cast<int16_t>(a & 0xffff) * static_cast<int16_t>(b & 0xffff) +
             static_cast<int16_t>(a >> 16) * static_cast<int16_t>(b >> 16);
      }
    }
    dots[k] = s;
  }
}

void correlate_baseline(const CandidateRun& run, int32_t* dots) {
#if CV_SIMD128
  const int rows = run.rows, pairs = run.pairs, count = run.count;
  int kb = 0;
  // Sixteen positions at a time: four independent sums hide the latency of the additions.
  for (; kb + 16 <= count; kb += 16) {
    cv::v_int32x4 a0 = cv::v_setzero_s32(), a1 = a0, a2 = a0, a3 = a0;
    for (int r = 0; r < rows; ++r) {
      const int32_t* row = run.base + static_cast<std::size_t>(r) * run.stride + kb;
      for (int i = 0; i < pairs; ++i) {
        const cv::v_int16x8 b = cv::v_reinterpret_as_s16(cv::v_setall_s32(window_pair(run, r, i)));
        const int32_t* p = row + 2 * i;
        a0 += cv::v_dotprod(b, cv::v_reinterpret_as_s16(cv::v_load(p)));
        a1 += cv::v_dotprod(b, cv::v_reinterpret_as_s16(cv::v_load(p + 4)));
        a2 += cv::v_dotprod(b, cv::v_reinterpret_as_s16(cv::v_load(p + 8)));
        a3 += cv::v_dotprod(b, cv::v_reinterpret_as_s16(cv::v_load(p + 12)));
      }
    }
    cv::v_store(dots + kb, a0);
    cv::v_store(dots + kb + 4, a1);
    cv::v_store(dots + kb + 8, a2);
    cv::v_store(dots + kb + 12, a3);
  }
  for (; kb < count; kb += 8) {
    cv::v_int32x4 a0 = cv::v_setzero_s32(), a1 = a0;
    for (int r = 0; r < rows; ++r) {
      const int32_t* row = run.base + static_cast<std::size_t>(r) * run.stride + kb;
      for (int i = 0; i < pairs; ++i) {
        const cv::v_int16x8 b = cv::v_reinterpret_as_s16(cv::v_setall_s32(window_pair(run, r, i)));
        const int32_t* p = row + 2 * i;
        a0 += cv::v_dotprod(b, cv::v_reinterpret_as_s16(cv::v_load(p)));
        a1 += cv::v_dotprod(b, cv::v_reinterpret_as_s16(cv::v_load(p + 4)));
      }
    }
    cv::v_store(dots + kb, a0);
    cv::v_store(dots + kb + 4, a1);
  }
#else
  correlate_reference(run, dots);
#endif
}

void score_baseline(const CandidateRun& run, int32_t* dots, float* scores) {
  correlate_baseline(run, dots);
  cosines_from_dots(run, dots, scores);
}

BestCandidate best_baseline(const CandidateRun& run, int32_t* dots, float* scores) {
  score_baseline(run, dots, scores);
  return best_from_scores(run, scores);
}

const std::vector<MatcherKernels>& matcher_kernels() {
  static const std::vector<MatcherKernels> kernels = [] {
    std::vector<MatcherKernels> k{{"baseline", correlate_baseline, score_baseline, best_baseline,
                                   norms_baseline, make_pair_row}};
#if PMESH_STEREO_X86_KERNELS
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2"))
      k.push_back({"avx2", correlate_avx2, score_avx2, best_avx2, norms_avx2, pair_row_avx2});
#endif
    return k;
  }();
  return kernels;
}

const MatcherKernels& chosen_matcher_kernels() {
  static const MatcherKernels* chosen = [] {
    const std::vector<MatcherKernels>& all = matcher_kernels();
    const char* wanted = std::getenv("PMESH_STEREO_KERNEL");
    if (wanted == nullptr || *wanted == '\0') return &all.back();
    for (const MatcherKernels& k : all) {
      if (k.name == wanted) return &k;
    }
    return static_cast<const MatcherKernels*>(nullptr);
  }();
  if (chosen == nullptr) {
    std::string names;
    for (const MatcherKernels& k : matcher_kernels())
      names += (names.empty() ? "" : ", ") + std::string(k.name);
    throw std::invalid_argument(
        "PMESH_STEREO_KERNEL=" + std::string(std::getenv("PMESH_STEREO_KERNEL")) +
        " names no kernel set this CPU can run (" + names + ")");
  }
  return *chosen;
}

}  // namespace pmesh::stereo::internal
