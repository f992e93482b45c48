#include "services/stereo_depth/window_matcher.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "services/stereo_depth/internal/correlate.h"
#include "services/stereo_depth/internal/window_norms.h"

namespace pmesh::stereo {
namespace {

constexpr int kPad = 64;  // extra zero words right of each pair row (see correlate_pairs)

int round_up8(int k) {
  return (k + 7) & ~7;
}

}  // namespace

// One image prepared for matching: its pixels as 16-bit pairs (see internal/correlate.h) in
// padded rows, the inverse norm of the window around every pixel (0 where the window is flat)
// and, for zero-mean windows, each window's exact intensity sum.
struct WindowMatcher::Level {
  int n = 0;
  int h = 0;
  int pairs_per_row = 0;  // (n + 1) / 2
  int width = 0;
  int height = 0;
  bool zero_mean = false;
  cv::Mat gray;      // CV_8U, the image itself (shared, not copied)
  cv::Mat pairs;     // CV_32S, height x (width + kPad)
  cv::Mat inv_norm;  // CV_32F, height x width
  cv::Mat sums;      // CV_32S, window sums (zero-mean windows only)
  std::vector<int> int_scratch;
  std::vector<float> float_scratch;

  std::size_t stride() const { return pairs.step1(); }
  // Smallest squared norm that is not "flat": a standard deviation of half a gray level for
  // zero-mean windows, anything but black for raw ones.
  float min_norm2() const { return zero_mean ? 0.25f * n * n : 1e-3f; }

  void prepare(const cv::Mat& image, int window, bool zm) {
    n = window;
    h = window / 2;
    pairs_per_row = (window + 1) / 2;
    zero_mean = zm;
    gray = image;
    width = image.cols;
    height = image.rows;
    if (pairs.rows != height || pairs.cols != width + kPad) {
      pairs.create(height, width + kPad, CV_32S);
      pairs.colRange(width, width + kPad).setTo(0);
    }
    for (int y = 0; y < height; ++y)
      internal::make_pair_row(image.ptr<uint8_t>(y), width, pairs.ptr<int32_t>(y));
    internal::window_inverse_norms(image, n, zero_mean, min_norm2(), inv_norm, int_scratch,
                                   float_scratch, zero_mean ? &sums : nullptr);
  }

  // Copies the window around (x, y) into w as pair words (rows of pairs_per_row words, the odd
  // last column's high lane zeroed) and its intensity sum into `sum`; returns the window's
  // inverse norm, 0 for a flat window (then w is left alone).
  float extract(int x, int y, int32_t* w, int& sum) const {
    const float inv = inv_norm.ptr<float>(y)[x];
    if (inv == 0) return 0;
    sum = zero_mean ? sums.ptr<int>(y)[x] : 0;
    const int np = pairs_per_row;
    for (int r = 0; r < n; ++r) {
      const int32_t* p = pairs.ptr<int32_t>(y - h + r) + x - h;
      int32_t* wr = w + r * np;
      for (int i = 0; i < np; ++i)
        wr[i] = p[2 * i];
      if (n % 2 == 1) wr[np - 1] &= 0xffff;
    }
    return inv;
  }

  // scores[k] = cosine of w (intensity sum sum1, inverse norm inv1) with the window at
  // (j0 + k, y), k < count. The zero-mean dot product is sum(a b) - sum(a) sum(b) / n^2, formed
  // exactly in integers (n^2 sum(a b) - sum(a) sum(b)) before the one rounding to float.
  void scores(const int32_t* w, int sum1, float inv1, int y, int j0, int count, int32_t* dots,
              float* out) const {
    internal::correlate_pairs(w, n, pairs_per_row, pairs.ptr<int32_t>(y - h) + (j0 - h), stride(),
                              count, dots);
    const float* in = inv_norm.ptr<float>(y) + j0;
    if (!zero_mean) {
      for (int k = 0; k < count; ++k)
        out[k] = static_cast<float>(dots[k]) * inv1 * in[k];
      return;
    }
    const int* sb = sums.ptr<int>(y) + j0;
    const int nn = n * n;
    const float scale = inv1 / static_cast<float>(nn);
    if (n <= 13) {
      // n^4 255^2 < 2^31: 32-bit integers are exact (and vectorise).
      for (int k = 0; k < count; ++k)
        out[k] = static_cast<float>(nn * dots[k] - sum1 * sb[k]) * scale * in[k];
    } else {
      for (int k = 0; k < count; ++k)
        out[k] = static_cast<float>(static_cast<int64_t>(nn) * dots[k] -
                                    static_cast<int64_t>(sum1) * sb[k]) *
                 scale * in[k];
    }
  }
};

// Per coarse pixel, the best few coarse disparities, valid for the frame in `stamp`.
struct WindowMatcher::CoarseCache {
  int width = 0;
  int height = 0;
  int slots = 0;
  std::vector<uint32_t> stamp;
  std::vector<uint8_t> count;
  std::vector<int16_t> candidates;

  void resize(int w, int h, int m) {
    if (w == width && h == height && m == slots) return;
    width = w;
    height = h;
    slots = m;
    stamp.assign(static_cast<std::size_t>(w) * h, 0);
    count.assign(static_cast<std::size_t>(w) * h, 0);
    candidates.assign(static_cast<std::size_t>(w) * h * m, 0);
  }
};

WindowMatcher::WindowMatcher(MatcherOptions options) : options_(options), levels_(4), caches_(2) {
  if (options_.window < 3 || options_.window % 2 == 0) {
    throw std::invalid_argument("matching window must be odd and at least 3");
  }
  if (options_.min_disparity < 0 || options_.max_disparity < options_.min_disparity) {
    throw std::invalid_argument("disparity range must satisfy 0 <= min <= max");
  }
  if (options_.threshold < -1 || options_.threshold > 1) {
    throw std::invalid_argument("cosine threshold must lie in [-1, 1]");
  }
  if (options_.coarse_candidates < 1 || options_.coarse_candidates > 16) {
    throw std::invalid_argument("coarse candidates must be between 1 and 16");
  }
  if (options_.fine_radius < 1) throw std::invalid_argument("fine radius must be at least 1");
  window_.resize(static_cast<std::size_t>(options_.window) * (options_.window + 1) / 2);
  scores_.resize(static_cast<std::size_t>(round_up8(options_.max_disparity + 1) + 16));
  dots_.resize(scores_.size());
}

WindowMatcher::~WindowMatcher() = default;

void WindowMatcher::set_images(const cv::Mat& left, const cv::Mat& right) {
  if (left.type() != CV_8UC1 || right.type() != CV_8UC1) {
    throw std::invalid_argument("matcher needs 8-bit gray images");
  }
  if (left.size() != right.size()) throw std::invalid_argument("matcher images differ in size");
  const int n = options_.window;
  if (left.cols < n + 1 || left.rows < n + 1)
    throw std::invalid_argument("image smaller than the window");
  ++frame_;
  if (frame_ == 0) ++frame_;  // 0 marks "never" in the caches
  levels_[0].prepare(left, n, options_.zero_mean);
  levels_[1].prepare(right, n, options_.zero_mean);
  if (options_.coarse_to_fine) {
    const int nc = options_.coarse_window > 0 ? options_.coarse_window : (n / 2) | 1;
    cv::Mat half_left, half_right;
    cv::pyrDown(left, half_left);
    cv::pyrDown(right, half_right);
    levels_[2].prepare(half_left, nc, options_.zero_mean);
    levels_[3].prepare(half_right, nc, options_.zero_mean);
    for (auto& cache : caches_)
      cache.resize(half_left.cols, half_left.rows, options_.coarse_candidates);
    window_.resize(
        std::max<std::size_t>(window_.size(), static_cast<std::size_t>(nc) * (nc + 1) / 2));
  }
}

void WindowMatcher::coarse_candidates(const Level& source, const Level& target, CoarseCache& cache,
                                      int x, int y, bool forward, const int*& candidates,
                                      int& count) {
  thread_local int out[16];
  candidates = out;
  count = 0;
  const int xc = x / 2;
  const int yc = y / 2;
  const int h = source.h;
  if (xc < h || yc < h || xc >= source.width - h || yc >= source.height - h) return;
  const std::size_t idx = static_cast<std::size_t>(yc) * cache.width + xc;
  const int16_t* stored = &cache.candidates[idx * cache.slots];
  if (cache.stamp[idx] == frame_) {
    count = cache.count[idx];
    for (int i = 0; i < count; ++i)
      out[i] = stored[i];
    return;
  }
  cache.stamp[idx] = frame_;
  cache.count[idx] = 0;
  int sum1 = 0;
  const float inv1 = source.extract(xc, yc, window_.data(), sum1);
  if (inv1 == 0) return;
  const int dlo = options_.min_disparity / 2;
  const int dhi = (options_.max_disparity + 1) / 2;
  int jlo = forward ? xc - dhi : xc + dlo;
  int jhi = forward ? xc - dlo : xc + dhi;
  jlo = std::max(jlo, h);
  jhi = std::min(jhi, target.width - 1 - h);
  if (jhi < jlo) return;
  const int k_count = jhi - jlo + 1;
  float* s = scores_.data();
  target.scores(window_.data(), sum1, inv1, yc, jlo, k_count, dots_.data(), s);
  const int slots = cache.slots;
  if (slots == 1) {
    // The global maximum is the best local maximum: a plain argmax.
    int best_k = 0;
    for (int k = 1; k < k_count; ++k)
      best_k = s[k] > s[best_k] ? k : best_k;
    const int j = jlo + best_k;
    out[0] = forward ? xc - j : j - xc;
    count = 1;
    cache.candidates[idx] = static_cast<int16_t>(out[0]);
    cache.count[idx] = 1;
    return;
  }
  // The best local maxima of the coarse scores.
  float best[16];
  int n = 0;
  for (int k = 0; k < k_count; ++k) {
    const bool peak = (k == 0 || s[k] >= s[k - 1]) && (k == k_count - 1 || s[k] > s[k + 1]);
    if (!peak) continue;
    int pos = n < slots ? n++ : slots;
    if (pos == slots) {
      if (s[k] <= best[slots - 1]) continue;
      pos = slots - 1;
    }
    while (pos > 0 && best[pos - 1] < s[k]) {
      best[pos] = best[pos - 1];
      out[pos] = out[pos - 1];
      --pos;
    }
    best[pos] = s[k];
    const int j = jlo + k;
    out[pos] = forward ? xc - j : j - xc;
  }
  count = n;
  int16_t* dst = &cache.candidates[idx * cache.slots];
  for (int i = 0; i < n; ++i)
    dst[i] = static_cast<int16_t>(out[i]);
  cache.count[idx] = static_cast<uint8_t>(n);
}

bool WindowMatcher::search(const Level& source, const Level& target, const Level* coarse_source,
                           const Level* coarse_target, CoarseCache* cache, int x, int y,
                           bool forward, float& disparity, int& integer_disparity, float& score) {
  const int h = source.h;
  score = -2;
  const int* coarse = nullptr;
  int coarse_count = 0;
  if (coarse_source != nullptr) {
    coarse_candidates(*coarse_source, *coarse_target, *cache, x, y, forward, coarse, coarse_count);
  }
  // The window is extracted after the coarse search, which uses the same scratch buffer.
  int sum1 = 0;
  const float inv1 = source.extract(x, y, window_.data(), sum1);
  if (inv1 == 0) return false;
  const int dmin = options_.min_disparity;
  const int dmax = options_.max_disparity;
  float* s = scores_.data();
  int best_j = -1;
  float best = -2, before = -2, after = -2;
  bool have_neighbours = false;

  auto scan = [&](int dlo, int dhi) {
    int jlo = forward ? x - dhi : x + dlo;
    int jhi = forward ? x - dlo : x + dhi;
    jlo = std::max(jlo, h);
    jhi = std::min(jhi, target.width - 1 - h);
    if (jhi < jlo) return;
    const int k_count = jhi - jlo + 1;
    target.scores(window_.data(), sum1, inv1, y, jlo, k_count, dots_.data(), s);
    for (int k = 0; k < k_count; ++k) {
      if (s[k] > best) {
        best = s[k];
        best_j = jlo + k;
        have_neighbours = k > 0 && k < k_count - 1;
        if (have_neighbours) {
          before = s[k - 1];
          after = s[k + 1];
        }
      }
    }
  };

  if (coarse_count > 0) {
    const int r = options_.fine_radius;
    for (int i = 0; i < coarse_count; ++i) {
      scan(std::max(dmin, 2 * coarse[i] - r), std::min(dmax, 2 * coarse[i] + r));
    }
  } else {
    scan(dmin, dmax);
  }
  if (best_j < 0) return false;
  score = best;
  integer_disparity = forward ? x - best_j : best_j - x;
  float j = static_cast<float>(best_j);
  if (options_.subpixel && have_neighbours) {
    const float denom = before - 2 * best + after;
    if (denom < 0) j += std::clamp(0.5f * (before - after) / denom, -0.5f, 0.5f);
  }
  disparity = forward ? static_cast<float>(x) - j : j - static_cast<float>(x);
  return true;
}

WindowMatcher::Outcome WindowMatcher::match_pixel(cv::Point p, Match& out) {
  const Level& left = levels_[0];
  const int h = left.h;
  if (p.x < h || p.y < h || p.x >= left.width - h || p.y >= left.height - h)
    return Outcome::kOutside;
  const bool c2f = options_.coarse_to_fine;
  float d = 0, score = 0;
  int di = 0;
  if (!search(left, levels_[1], c2f ? &levels_[2] : nullptr, c2f ? &levels_[3] : nullptr,
              &caches_[0], p.x, p.y, true, d, di, score)) {
    return score <= -2 ? Outcome::kFlat : Outcome::kBelowThreshold;
  }
  if (score < options_.threshold) return Outcome::kBelowThreshold;
  if (options_.lr_check) {
    float d_back = 0, s_back = 0;
    int di_back = 0;
    const int xr = p.x - di;
    if (!search(levels_[1], left, c2f ? &levels_[3] : nullptr, c2f ? &levels_[2] : nullptr,
                &caches_[1], xr, p.y, false, d_back, di_back, s_back) ||
        std::abs(di_back - di) > options_.lr_tolerance) {
      return Outcome::kLrRejected;
    }
  }
  out = Match{p.x, p.y, d, score};
  return Outcome::kMatched;
}

void WindowMatcher::match(const std::vector<cv::Point>& pixels, std::vector<Match>& out,
                          MatchStats* stats) {
  if (levels_[0].pairs.empty()) throw std::logic_error("WindowMatcher::match before set_images");
  out.clear();
  MatchStats local;
  for (const cv::Point& p : pixels) {
    Match m;
    const Outcome o = match_pixel(p, m);
    if (o == Outcome::kOutside) continue;
    ++local.searched;
    switch (o) {
      case Outcome::kMatched:
        ++local.matched;
        out.push_back(m);
        break;
      case Outcome::kFlat:
        ++local.flat;
        break;
      case Outcome::kBelowThreshold:
        ++local.below_threshold;
        break;
      case Outcome::kLrRejected:
        ++local.lr_rejected;
        break;
      case Outcome::kOutside:
        break;
    }
  }
  if (stats != nullptr) *stats = local;
}

std::optional<Match> WindowMatcher::match_one(cv::Point left_pixel) {
  if (levels_[0].pairs.empty())
    throw std::logic_error("WindowMatcher::match_one before set_images");
  Match m;
  if (match_pixel(left_pixel, m) == Outcome::kMatched) return m;
  return std::nullopt;
}

float WindowMatcher::similarity(cv::Point p, int disparity) const {
  // Straight from the definition, independent of the fast path, so tests can compare the two.
  const Level& l = levels_[0];
  const Level& r = levels_[1];
  const int h = l.h;
  const int n = l.n;
  const int xr = p.x - disparity;
  if (p.x < h || p.y < h || p.x >= l.width - h || p.y >= l.height - h || xr < h ||
      xr >= r.width - h) {
    throw std::out_of_range("window outside the image");
  }
  double ml = 0, mr = 0;
  if (options_.zero_mean) {
    for (int dy = -h; dy <= h; ++dy) {
      for (int dx = -h; dx <= h; ++dx) {
        ml += l.gray.at<uint8_t>(p.y + dy, p.x + dx);
        mr += r.gray.at<uint8_t>(p.y + dy, xr + dx);
      }
    }
    ml /= n * n;
    mr /= n * n;
  }
  double dot = 0, nl = 0, nr = 0;
  for (int dy = -h; dy <= h; ++dy) {
    for (int dx = -h; dx <= h; ++dx) {
      const double a = l.gray.at<uint8_t>(p.y + dy, p.x + dx) - ml;
      const double b = r.gray.at<uint8_t>(p.y + dy, xr + dx) - mr;
      dot += a * b;
      nl += a * a;
      nr += b * b;
    }
  }
  if (nl <= 0 || nr <= 0) return 0;
  return static_cast<float>(dot / std::sqrt(nl * nr));
}

}  // namespace pmesh::stereo
