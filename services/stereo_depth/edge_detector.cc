#include "services/stereo_depth/edge_detector.h"

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <utility>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// An AVX2 version of the suppression, compiled for AVX2 by a function attribute and called only
// when the CPU has it (the rest of the binary stays baseline x86-64).
#define PMESH_EDGE_AVX2 1
#include <immintrin.h>
#endif

namespace pmesh::stereo {
namespace {

// cv::Canny's direction test in fixed point: tan(22.5 deg) * 2^15, rounded. A gradient is
// "horizontal" when |dy| * 2^15 < |dx| * kTan22, "vertical" when |dy| * 2^15 exceeds
// |dx| * (kTan22 + 2^16) (that is, tan(67.5 deg) = tan(22.5 deg) + 2), diagonal otherwise.
constexpr int kShift = 15;
constexpr int kTan22 = 13573;
static_assert(kTan22 == static_cast<int>(0.4142135623730950488 * (1 << kShift) + 0.5));

// Map values, as in cv::Canny: the hysteresis only ever walks over kCandidate pixels.
constexpr uchar kCandidate = 0, kNotEdge = 1, kEdge = 2;

// Padding of each magnitude row: one zero column is read on either side of the image (the
// vector loops read no further: their loads cover columns j - 1 .. j + width of full groups).
constexpr int kMagLeftPad = 8, kMagRightPad = 16;

short clamp_threshold(double t) {
  return static_cast<short>(std::clamp(std::floor(t), 0.0, 32767.0));
}

// The L1 gradient magnitude |dx| + |dy| of one row (at most 4*255*2 = 2040: fits 16 bits).
void magnitude_row(const short* dx, const short* dy, int n, short* out) {
  int j = 0;
#if CV_SIMD128
  for (; j + 8 <= n; j += 8) {
    const cv::v_uint16x8 s = cv::v_abs(cv::v_load(dx + j)) + cv::v_abs(cv::v_load(dy + j));
    cv::v_store(out + j, cv::v_reinterpret_as_s16(s));
  }
#endif
  for (; j < n; ++j)
    out[j] = static_cast<short>(std::abs(dx[j]) + std::abs(dy[j]));
}

// One pixel of the suppression, exactly cv::Canny's rules: along the gradient's direction
// (one of four), the magnitude must exceed the neighbour on the "before" side and, along rows
// and columns, be at least the one on the "after" side (strictly above both on diagonals).
uchar classify(int j, int xs, int ys, const short* prev, const short* cur, const short* next,
               int low, int high) {
  const int m = cur[j];
  if (m <= low) return kNotEdge;
  const int x = std::abs(xs);
  const int y = std::abs(ys) << kShift;
  const int tg22x = x * kTan22;
  bool peak;
  if (y < tg22x) {
    peak = m > cur[j - 1] && m >= cur[j + 1];
  } else if (y > tg22x + (x << (kShift + 1))) {
    peak = m > prev[j] && m >= next[j];
  } else {
    const int s = (xs ^ ys) < 0 ? -1 : 1;
    peak = m > prev[j - s] && m > next[j + s];
  }
  if (!peak) return kNotEdge;
  return m > high ? kEdge : kCandidate;
}

#if PMESH_EDGE_AVX2
#define PMESH_AVX2_FN __attribute__((target("avx2"))) inline

PMESH_AVX2_FN __m256i load(const short* p) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
}
PMESH_AVX2_FN __m256i gt(__m256i a, __m256i b) {
  return _mm256_cmpgt_epi16(a, b);
}

// The suppression of one row, 16 pixels at a time: the same tests as the 8-wide loop in
// EdgeDetector::suppress_row (see there for the why). Returns the first column not done.
__attribute__((target("avx2"))) int suppress_row_avx2(int cols, short low, short high,
                                                      const short* prev, const short* cur,
                                                      const short* next, const short* dx,
                                                      const short* dy, uchar* map_row,
                                                      uchar**& top_ref) {
  const __m256i vlow = _mm256_set1_epi16(low), vhigh = _mm256_set1_epi16(high);
  const __m256i vtan22x2 = _mm256_set1_epi16(2 * kTan22), vzero = _mm256_setzero_si256();
  const __m256i vone = _mm256_set1_epi16(kNotEdge), vtwo = _mm256_set1_epi16(kEdge);
  const __m128i vtwo8 = _mm_set1_epi8(static_cast<char>(kEdge));
  uchar** top = top_ref;
  int j = 0;
  for (; j + 16 <= cols; j += 16) {
    const __m256i m = load(cur + j);
    const __m256i above_low = gt(m, vlow);
    const __m256i xs = load(dx + j), ys = load(dy + j);
    const __m256i ax = _mm256_abs_epi16(xs), ay = _mm256_abs_epi16(ys);
    const __m256i hi = _mm256_mulhi_epi16(ax, vtan22x2);
    const __m256i rem_zero = _mm256_cmpeq_epi16(_mm256_mullo_epi16(ax, vtan22x2), vzero);
    const __m256i not_horizontal = gt(_mm256_sub_epi16(ay, rem_zero), hi);
    const __m256i vertical = gt(_mm256_sub_epi16(ay, _mm256_add_epi16(ax, ax)), hi);
    const __m256i negative_slope = gt(vzero, _mm256_xor_si256(xs, ys));
    // _mm256_andnot_si256(a, b) is ~a & b.
    const __m256i along_row =
        _mm256_andnot_si256(gt(load(cur + j + 1), m), gt(m, load(cur + j - 1)));
    const __m256i along_col = _mm256_andnot_si256(gt(load(next + j), m), gt(m, load(prev + j)));
    const __m256i diag_neg = _mm256_and_si256(gt(m, load(prev + j + 1)), gt(m, load(next + j - 1)));
    const __m256i diag_pos = _mm256_and_si256(gt(m, load(prev + j - 1)), gt(m, load(next + j + 1)));
    // blendv(a, b, mask) takes b where the mask is set (masks are whole 16-bit lanes).
    const __m256i diagonal = _mm256_blendv_epi8(diag_pos, diag_neg, negative_slope);
    const __m256i off_row = _mm256_blendv_epi8(diagonal, along_col, vertical);
    const __m256i peak =
        _mm256_and_si256(above_low, _mm256_blendv_epi8(along_row, off_row, not_horizontal));
    const __m256i strong = _mm256_and_si256(peak, gt(m, vhigh));
    const __m256i value =
        _mm256_add_epi16(_mm256_add_epi16(vone, peak), _mm256_and_si256(strong, vtwo));
    // packus works within 128-bit halves; the permutation puts the 16 bytes in order.
    const __m128i bytes =
        _mm256_castsi256_si128(_mm256_permute4x64_epi64(_mm256_packus_epi16(value, value), 0xd8));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(map_row + j), bytes);
    const unsigned bits = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(bytes, vtwo8)));
    if (bits != 0) {
      for (int k = 0; k < 16; ++k) {
        *top = map_row + j + k;
        top += (bits >> k) & 1u;
      }
    }
  }
  top_ref = top;
  return j;
}
#endif

}  // namespace

EdgeDetector::EdgeDetector(double low, double high) {
  const double limit = 2147483647.0;
  if (!std::isfinite(low) || !std::isfinite(high) || std::abs(low) >= limit ||
      std::abs(high) >= limit) {
    throw std::invalid_argument("edge detector thresholds must be finite and under 2^31");
  }
  if (low > high) std::swap(low, high);  // as cv::Canny does
  low_threshold_ = low;
  high_threshold_ = high;
  low_ = clamp_threshold(low);
  high_ = clamp_threshold(high);
#if PMESH_EDGE_AVX2
  __builtin_cpu_init();
  avx2_ = __builtin_cpu_supports("avx2") != 0;
#endif
}

void EdgeDetector::detect(const cv::Mat& gray, cv::Mat& edges, cv::Mat& dx, cv::Mat& dy) {
  CV_Assert(gray.type() == CV_8UC1 && !gray.empty());
  // One pass for both derivatives; the same integers as cv::Sobel with BORDER_REPLICATE.
  cv::spatialGradient(gray, dx, dy, 3, cv::BORDER_REPLICATE);

  const int rows = gray.rows, cols = gray.cols;
  const std::ptrdiff_t mag_step = kMagLeftPad + cols + kMagRightPad;
  if (rows != rows_ || cols != cols_) {
    rows_ = rows;
    cols_ = cols;
    map_step_ = (cols + 2 + 16 + 15) / 16 * 16;
    map_.assign(static_cast<std::size_t>((rows + 2) * map_step_), kNotEdge);
    magnitude_.assign(static_cast<std::size_t>(4 * mag_step), 0);
    // Every pixel is pushed at most once (it is marked kEdge when pushed), so this never grows;
    // 16 spare slots for the branch-free pushes, which write past the top.
    stack_.resize(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) + 16);
  }
  // The first and last map rows stay kNotEdge, so that the hysteresis stops at the border.
  std::memset(map_.data(), kNotEdge, static_cast<std::size_t>(map_step_));
  std::memset(map_.data() + (rows + 1) * map_step_, kNotEdge, static_cast<std::size_t>(map_step_));
  top_ = stack_.data();

  // Ring of three magnitude rows; the fourth row stays zero and stands for rows -1 and `rows`.
  // Columns -1 and `cols` (and the padding) are zero too, as in cv::Canny.
  short* ring[3];
  for (int k = 0; k < 3; ++k)
    ring[k] = magnitude_.data() + k * mag_step + kMagLeftPad;
  const short* zero = magnitude_.data() + 3 * mag_step + kMagLeftPad;

  magnitude_row(dx.ptr<short>(0), dy.ptr<short>(0), cols, ring[0]);
  for (int y = 0; y < rows; ++y) {
    const bool has_next = y + 1 < rows;
    if (has_next) {
      magnitude_row(dx.ptr<short>(y + 1), dy.ptr<short>(y + 1), cols, ring[(y + 1) % 3]);
    }
    const short* prev = y > 0 ? ring[(y + 2) % 3] : zero;
    const short* next = has_next ? ring[(y + 1) % 3] : zero;
    suppress_row(prev, ring[y % 3], next, dx.ptr<short>(y), dy.ptr<short>(y),
                 map_.data() + (y + 1) * map_step_ + 1);
  }
  track_edges();
  write_edges(edges);
}

void EdgeDetector::suppress_row(const short* prev, const short* cur, const short* next,
                                const short* dx, const short* dy, uchar* map_row) {
  std::memset(map_row - 1, kNotEdge, static_cast<std::size_t>(cols_ + 2));
  int j = 0;
#if PMESH_EDGE_AVX2
  if (avx2_) j = suppress_row_avx2(cols_, low_, high_, prev, cur, next, dx, dy, map_row, top_);
#endif
#if CV_SIMD128
  using cv::v_int16x8;
  const v_int16x8 vlow = cv::v_setall_s16(low_), vhigh = cv::v_setall_s16(high_);
  const v_int16x8 vtan22x2 = cv::v_setall_s16(2 * kTan22), vzero = cv::v_setzero_s16();
  const v_int16x8 vone = cv::v_setall_s16(kNotEdge), vtwo = cv::v_setall_s16(kEdge);
  for (; j + 8 <= cols_; j += 8) {
    const v_int16x8 m = cv::v_load(cur + j);
    // No early exit for groups under `low`: on filtered images that branch is too often
    // mispredicted to pay (measured on Aloe: slower with it).
    const v_int16x8 above_low = m > vlow;
    const v_int16x8 xs = cv::v_load(dx + j), ys = cv::v_load(dy + j);
    const v_int16x8 ax = cv::v_reinterpret_as_s16(cv::v_abs(xs));
    const v_int16x8 ay = cv::v_reinterpret_as_s16(cv::v_abs(ys));
    // The direction test in 16 bits: with f = |dx| * kTan22, hi = f >> 15 and rem = f & 0x7fff
    // (the high and low halves of |dx| * 2 * kTan22), "|dy| * 2^15 < f" is |dy| < hi + (rem != 0)
    // and "|dy| * 2^15 > f + |dx| * 2^16" is |dy| - 2 |dx| > hi. Checked against the 32-bit
    // form for every |dx|, |dy| up to 2047 (Sobel values are at most 1020); the unit tests
    // compare the whole detector with cv::Canny.
    const v_int16x8 hi = cv::v_mul_hi(ax, vtan22x2);
    const v_int16x8 rem_zero = cv::v_mul_wrap(ax, vtan22x2) == vzero;  // -1 where rem == 0
    const v_int16x8 not_horizontal = (ay - rem_zero) > hi;             // !(|dy| < hi + (rem != 0))
    const v_int16x8 vertical = (ay - (ax + ax)) > hi;
    const v_int16x8 negative_slope = (xs ^ ys) < vzero;

    // "m >= n" is "!(n > m)".
    const v_int16x8 along_row = (m > cv::v_load(cur + j - 1)) & ~(cv::v_load(cur + j + 1) > m);
    const v_int16x8 along_col = (m > cv::v_load(prev + j)) & ~(cv::v_load(next + j) > m);
    const v_int16x8 diag_neg = (m > cv::v_load(prev + j + 1)) & (m > cv::v_load(next + j - 1));
    const v_int16x8 diag_pos = (m > cv::v_load(prev + j - 1)) & (m > cv::v_load(next + j + 1));
    const v_int16x8 peak =
        above_low & cv::v_select(not_horizontal,
                                 cv::v_select(vertical, along_col,
                                              cv::v_select(negative_slope, diag_neg, diag_pos)),
                                 along_row);
    const v_int16x8 strong = peak & (m > vhigh);
    // kNotEdge (1) where no peak, kCandidate (0) for a peak, kEdge (2) for a strong one.
    cv::v_pack_u_store(map_row + j, vone + peak + (strong & vtwo));
    // Push the strong pixels without a data-dependent loop: every lane's address is written,
    // the top only moves for strong ones (the stack has spare slots for the extra writes).
    const unsigned bits = static_cast<unsigned>(cv::v_signmask(strong));
    if (bits != 0) {
      uchar** top = top_;
      for (int k = 0; k < 8; ++k) {
        *top = map_row + j + k;
        top += (bits >> k) & 1u;
      }
      top_ = top;
    }
  }
#endif
  for (; j < cols_; ++j) {
    const uchar c = classify(j, dx[j], dy[j], prev, cur, next, low_, high_);
    map_row[j] = c;
    if (c == kEdge) *top_++ = map_row + j;
  }
}

void EdgeDetector::track_edges() {
  // Every candidate 8-connected to an edge pixel becomes one (the order does not matter).
  const std::ptrdiff_t s = map_step_;
  uchar** const bottom = stack_.data();
  uchar** top = top_;
  auto visit = [&top](uchar* q) {
    if (*q == kCandidate) {
      *q = kEdge;
      *top++ = q;
    }
  };
  while (top > bottom) {
    uchar* p = *--top;
    visit(p - s - 1);
    visit(p - s);
    visit(p - s + 1);
    visit(p - 1);
    visit(p + 1);
    visit(p + s - 1);
    visit(p + s);
    visit(p + s + 1);
  }
  top_ = top;
}

void EdgeDetector::write_edges(cv::Mat& edges) const {
  edges.create(rows_, cols_, CV_8U);
  for (int y = 0; y < rows_; ++y) {
    const uchar* m = map_.data() + (y + 1) * map_step_ + 1;
    uchar* out = edges.ptr<uchar>(y);
    int x = 0;
#if CV_SIMD128
    const cv::v_uint8x16 two = cv::v_setall_u8(kEdge);
    for (; x + 16 <= cols_; x += 16)
      cv::v_store(out + x, cv::v_load(m + x) == two);
#endif
    for (; x < cols_; ++x)
      out[x] = m[x] == kEdge ? 255 : 0;
  }
}

}  // namespace pmesh::stereo
