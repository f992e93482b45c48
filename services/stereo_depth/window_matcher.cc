#include "services/stereo_depth/window_matcher.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "services/stereo_depth/internal/matcher_kernels.h"

namespace pmesh::stereo {
namespace {

constexpr int kPad =
    64;  // extra zero words right of each pair row (see internal/matcher_kernels.h)

int round_up8(int k) {
  return (k + 7) & ~7;
}

// The uniqueness test proper: the runner-up's dissimilarity must exceed the best's by the margin
// (percent), and by more than float rounding (exact ties of identical windows come out a few
// units of the last place apart, and a cosine can round to a hair above 1).
bool distinct(float best, float runner_up, float margin_percent) {
  return (1 - runner_up) > (1 - best) * (1 + 0.01f * margin_percent) + 1e-4f;
}

}  // namespace

// One image prepared for matching: its pixels as 16-bit pairs (see internal/matcher_kernels.h) in
// padded rows, the inverse norm of the window around every pixel (0 where the window is flat)
// and, for zero-mean windows, each window's exact intensity sum.
//
// The rows are prepared lazily, in bands a little ahead of the rows being matched (ensure()), not
// all at once: a band is written just before it is read, while it is still in the cache. (On
// this project's machines that measured no faster than preparing the whole frame first; rows
// below the last one matched are never prepared at all.)
struct WindowMatcher::Level {
  static constexpr int kAhead = 16;  // rows prepared past the one asked for

  int n = 0;
  int h = 0;
  int pairs_per_row = 0;  // (n + 1) / 2
  int width = 0;
  int height = 0;
  bool zero_mean = false;
  cv::Mat gray;                      // CV_8U, the image itself (shared, not copied)
  cv::Mat pairs;                     // CV_32S, height x (width + kPad)
  cv::Mat inv_norm;                  // CV_32F, height x width
  cv::Mat sums;                      // CV_32S, window sums (zero-mean windows only)
  std::vector<int32_t> int_scratch;  // the norms' running column sums, between bands
  std::vector<float> float_scratch;
  internal::NormsFn norms = nullptr;
  internal::PairRowFn pair_row = nullptr;
  internal::NormRequest norm_rows;  // this frame's norms; ensure() moves its row range on
  int pairs_ready = 0;              // rows [0, pairs_ready) of `pairs` hold this frame
  int norms_ready = 0;  // rows [0, norms_ready) of `inv_norm` and `sums` hold this frame

  std::size_t stride() const { return pairs.step1(); }
  // Smallest squared norm that is not "flat": a standard deviation of half a gray level for
  // zero-mean windows, anything but black for raw ones.
  float min_norm2() const { return zero_mean ? 0.25f * n * n : 1e-3f; }

  // A new frame: allocation only (once per image size); the rows come with ensure().
  void begin(const cv::Mat& image, int window, bool zm, const internal::MatcherKernels& kernel) {
    n = window;
    h = window / 2;
    pairs_per_row = (window + 1) / 2;
    zero_mean = zm;
    norms = kernel.norms;
    pair_row = kernel.pair_row;
    gray = image;
    width = image.cols;
    height = image.rows;
    if (pairs.rows != height || pairs.cols != width + kPad) {
      pairs.create(height, width + kPad, CV_32S);
      pairs.colRange(width, width + kPad).setTo(0);
    }
    inv_norm.create(height, width, CV_32F);
    if (zero_mean) sums.create(height, width, CV_32S);
    CV_Assert(inv_norm.isContinuous() && (!zero_mean || sums.isContinuous()));
    int_scratch.resize(static_cast<std::size_t>(4 * width));
    float_scratch.resize(static_cast<std::size_t>(width));
    norm_rows.gray = gray.ptr<uint8_t>();
    norm_rows.gray_step = gray.step1();
    norm_rows.width = width;
    norm_rows.height = height;
    norm_rows.window = n;
    norm_rows.zero_mean = zero_mean;
    norm_rows.min_norm2 = min_norm2();
    norm_rows.inv_norm = inv_norm.ptr<float>();
    norm_rows.inv_step = inv_norm.step1();
    norm_rows.sums = zero_mean ? sums.ptr<int32_t>() : nullptr;
    norm_rows.sums_step = zero_mean ? sums.step1() : 0;
    norm_rows.scratch = int_scratch.data();
    norm_rows.energy = float_scratch.data();
    pairs_ready = norms_ready = 0;
  }

  // Makes every window centred on a row <= y (and all its candidates) readable.
  void ensure(int y) {
    if (y < norms_ready) return;
    const int norms_to = std::min(height, std::max(y + 1, norms_ready + kAhead));
    const int pairs_to = std::min(height, norms_to + h);
    for (; pairs_ready < pairs_to; ++pairs_ready)
      pair_row(gray.ptr<uint8_t>(pairs_ready), width, pairs.ptr<int32_t>(pairs_ready));
    norm_rows.row_begin = norms_ready;
    norm_rows.row_end = norms_to;
    norms(norm_rows);
    norms_ready = norms_to;
  }

  // Points `run` at the window around (x, y) (read in place, see internal/matcher_kernels.h); false
  // for a flat window.
  bool window_at(int x, int y, internal::CandidateRun& run) const {
    run.window_inv_norm = inv_norm.ptr<float>(y)[x];
    if (run.window_inv_norm == 0) return false;
    run.window_sum = zero_mean ? sums.ptr<int32_t>(y)[x] : 0;
    run.window = pairs.ptr<int32_t>(y - h) + (x - h);
    run.window_stride = stride();
    run.rows = n;
    run.pairs = pairs_per_row;
    return true;
  }

  // Asks the memory system for the window data of (x, y) ahead of its use: the matcher's only
  // accesses that no hardware prefetcher can guess.
  void prefetch(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    __builtin_prefetch(inv_norm.ptr<float>(y) + x);
    if (zero_mean) __builtin_prefetch(sums.ptr<int32_t>(y) + x);
  }

  // Points `run`'s candidates at the windows at (j0 + k, y), k < count. The kernels read up to 7
  // norms and sums past the last candidate: inside the matrix still, because a candidate row
  // has at least h rows below it and the matrices are continuous.
  void candidates_at(int y, int j0, int count, internal::CandidateRun& run) const {
    run.base = pairs.ptr<int32_t>(y - h) + (j0 - h);
    run.stride = stride();
    run.inv_norms = inv_norm.ptr<float>(y) + j0;
    run.sums = zero_mean ? sums.ptr<int32_t>(y) + j0 : nullptr;
    run.count = count;
  }
};

// Per coarse pixel, the best few coarse disparities of this frame.
//
// A row's entries are reset the first time the frame touches the row (row_stamp), not checked
// one by one against a frame stamp: the whole cache (hundreds of KB) has left the CPU's caches
// by the next frame, and a per-entry stamp made the first look-up of every entry a memory miss
// (the hottest instruction of the matcher). Resetting a row is one short sequential write that
// leaves the row's entries in the cache for the look-ups that follow.
struct WindowMatcher::CoarseCache {
  // One entry per coarse pixel, everything a lookup needs in 4 bytes; more than one candidate per
  // pixel lives in `more`.
  static constexpr uint8_t kUnset = 0xff;  // count of an entry not computed this frame
  struct Entry {
    int16_t best = 0;         // the best coarse disparity
    uint8_t count = kUnset;   // candidates found (0: none, a flat window)
    uint8_t flags = kUnique;  // kUnique, kConfident
  };
  int width = 0;
  int height = 0;
  int slots = 0;
  std::vector<Entry> entries;
  std::vector<uint32_t> row_stamp;  // the frame each row was last reset in; 0 never
  std::vector<int16_t> more;        // slots > 1: `slots` candidates per pixel, best first

  void resize(int w, int h, int m) {
    if (w == width && h == height && m == slots) return;
    width = w;
    height = h;
    slots = m;
    entries.assign(static_cast<std::size_t>(w) * h, Entry{});
    row_stamp.assign(static_cast<std::size_t>(h), 0);
    more.assign(m > 1 ? static_cast<std::size_t>(w) * h * m : 0, 0);
  }

  // The entry of (xc, yc), its row reset first when this frame has not touched it yet.
  Entry& at(int xc, int yc, uint32_t frame) {
    Entry* row = &entries[static_cast<std::size_t>(yc) * width];
    if (row_stamp[yc] != frame) {
      std::fill(row, row + width, Entry{});
      row_stamp[yc] = frame;
    }
    return row[xc];
  }
};

WindowMatcher::WindowMatcher(MatcherOptions options)
    : options_(options), kernel_(internal::chosen_matcher_kernels()), levels_(4), caches_(2) {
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
  if (options_.uniqueness < 0 || options_.uniqueness > 1000) {
    throw std::invalid_argument("uniqueness must lie in [0, 1000] percent");
  }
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
  levels_[0].begin(left, n, options_.zero_mean, kernel_);
  levels_[1].begin(right, n, options_.zero_mean, kernel_);
  if (options_.coarse_to_fine) {
    const int nc = options_.coarse_window > 0 ? options_.coarse_window : (n / 2) | 1;
    cv::pyrDown(left, half_left_);
    cv::pyrDown(right, half_right_);
    levels_[2].begin(half_left_, nc, options_.zero_mean, kernel_);
    levels_[3].begin(half_right_, nc, options_.zero_mean, kernel_);
    for (auto& cache : caches_)
      cache.resize(half_left_.cols, half_left_.rows, options_.coarse_candidates);
  }
}

bool WindowMatcher::is_unique(float best, float runner_up) const {
  if (options_.uniqueness <= 0 || runner_up <= -2) return true;
  return distinct(best, runner_up, options_.uniqueness);
}

void WindowMatcher::coarse_candidates(const Level& source, const Level& target, CoarseCache& cache,
                                      int x, int y, bool forward, const int*& candidates,
                                      int& count, int* flags) {
  int* out = coarse_out_;
  candidates = out;
  count = 0;
  if (flags != nullptr) *flags = kUnique;
  const int xc = x / 2;
  const int yc = y / 2;
  const int h = source.h;
  if (xc < h || yc < h || xc >= source.width - h || yc >= source.height - h) return;
  const std::size_t idx = static_cast<std::size_t>(yc) * cache.width + xc;
  CoarseCache::Entry& entry = cache.at(xc, yc, frame_);
  if (entry.count != CoarseCache::kUnset) {
    count = entry.count;
    if (flags != nullptr) *flags = entry.flags;
    if (cache.slots == 1) {
      out[0] = entry.best;
    } else {
      for (int i = 0; i < count; ++i)
        out[i] = cache.more[idx * cache.slots + i];
    }
    return;
  }
  entry.count = 0;
  entry.flags = kUnique;
  internal::CandidateRun run;
  if (!source.window_at(xc, yc, run)) return;
  // Coarse disparity D stands for 2 D - 1 .. 2 D + 1 at full resolution, and the fine search
  // reaches fine_radius beyond: D = max / 2 covers the largest disparity.
  const int dlo = options_.min_disparity / 2;
  const int dhi =
      options_.probe_beyond && forward ? options_.max_disparity : options_.max_disparity / 2;
  int jlo = forward ? xc - dhi : xc + dlo;
  int jhi = forward ? xc - dlo : xc + dhi;
  jlo = std::max(jlo, h);
  jhi = std::min(jhi, target.width - 1 - h);
  if (jhi < jlo) return;
  const int k_count = jhi - jlo + 1;
  target.candidates_at(yc, jlo, k_count, run);
  // The search back (reverse) never asks whether its match is unique.
  const bool test_unique = forward && options_.uniqueness > 0;
  run.runner_up = test_unique;
  float* s = scores_.data();
  const int slots = cache.slots;
  if (slots == 1) {
    // The global maximum is the best local maximum: a plain argmax, the runner-up in the same call.
    const internal::BestCandidate c = kernel_.best(run, dots_.data(), s);
    const int j = jlo + c.k;
    out[0] = forward ? xc - j : j - xc;
    count = 1;
    entry.best = static_cast<int16_t>(out[0]);
    entry.count = 1;
    entry.flags =
        static_cast<uint8_t>((!test_unique || is_unique(c.score, c.runner_up) ? kUnique : 0) |
                             (c.score >= options_.threshold ? kConfident : 0));
    if (flags != nullptr) *flags = entry.flags;
    return;
  }
  // The best local maxima of the coarse scores.
  kernel_.score(run, dots_.data(), s);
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
  int16_t* dst = &cache.more[idx * cache.slots];
  for (int i = 0; i < n; ++i)
    dst[i] = static_cast<int16_t>(out[i]);
  entry.best = static_cast<int16_t>(out[0]);
  entry.count = static_cast<uint8_t>(n);
  if (n > 0) {
    const int k = (forward ? xc - out[0] : xc + out[0]) - jlo;
    const bool confident = best[0] >= options_.threshold;
    const bool unique =
        !test_unique || is_unique(s[k], internal::runner_up_reference(s, k_count, k));
    entry.flags = static_cast<uint8_t>((unique ? kUnique : 0) | (confident ? kConfident : 0));
  }
  if (flags != nullptr) *flags = entry.flags;
}

bool WindowMatcher::search(const Level& source, const Level& target, const Level* coarse_source,
                           const Level* coarse_target, CoarseCache* cache, int x, int y,
                           bool forward, float& disparity, int& integer_disparity, float& score,
                           bool* unique, bool* beyond) {
  const int h = source.h;
  score = -2;
  const int* coarse = nullptr;
  int coarse_count = 0;
  int coarse_flags = kUnique;
  if (coarse_source != nullptr) {
    coarse_candidates(*coarse_source, *coarse_target, *cache, x, y, forward, coarse, coarse_count,
                      &coarse_flags);
  }
  const bool coarse_unique = (coarse_flags & kUnique) != 0;
  if (beyond != nullptr && options_.probe_beyond && coarse_count > 0 &&
      2 * coarse[0] - options_.fine_radius > options_.max_disparity) {
    // The coarse level's best lies beyond the range, where the full level does not search.
    *beyond = coarse_unique && (coarse_flags & kConfident) != 0;
    return false;
  }
  internal::CandidateRun run;
  if (!source.window_at(x, y, run)) return false;
  const int dmin = options_.min_disparity;
  const int dmax = options_.max_disparity;
  float* s = scores_.data();
  int best_j = -1;
  float best = -2, before = -2, after = -2;
  float second = -2;  // the runner-up of the uniqueness test
  const bool test_unique = unique != nullptr && options_.uniqueness > 0;
  bool have_neighbours = false;

  auto scan = [&](int dlo, int dhi) {
    int jlo = forward ? x - dhi : x + dlo;
    int jhi = forward ? x - dlo : x + dhi;
    jlo = std::max(jlo, h);
    jhi = std::min(jhi, target.width - 1 - h);
    if (jhi < jlo) return;
    target.candidates_at(y, jlo, jhi - jlo + 1, run);
    run.runner_up = test_unique;
    const internal::BestCandidate c = kernel_.best(run, dots_.data(), s);
    if (test_unique) {
      // Across runs (several coarse candidates), another run's best is a competitor unless it is
      // the best's neighbour.
      const float run_second = c.runner_up;
      if (c.score > best) {
        const bool far = best_j >= 0 && std::abs(best_j - (jlo + c.k)) > 1;
        second = std::max(run_second, far ? best : second);
      } else if (std::abs(jlo + c.k - best_j) > 1) {
        second = std::max(second, c.score);
      }
    }
    // A later run replaces the best only when strictly better, as one scan over both would.
    if (c.score > best) {
      best = c.score;
      best_j = jlo + c.k;
      before = c.before;
      after = c.after;
      have_neighbours = c.before > -2 && c.after > -2;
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
  if (unique != nullptr) {
    *unique = coarse_unique;
    if (test_unique && second > -2)
      *unique = *unique && distinct(best, second, options_.uniqueness);
  }
  integer_disparity = forward ? x - best_j : best_j - x;
  float j = static_cast<float>(best_j);
  if (options_.subpixel && have_neighbours) {
    const float denom = before - 2 * best + after;
    if (denom < 0) j += std::clamp(0.5f * (before - after) / denom, -0.5f, 0.5f);
  }
  disparity = forward ? static_cast<float>(x) - j : j - static_cast<float>(x);
  return true;
}

void WindowMatcher::prefetch_pixel(cv::Point p) const {
  levels_[0].prefetch(p.x, p.y);
  if (!options_.coarse_to_fine) return;
  const CoarseCache& cache = caches_[0];
  const int xc = p.x / 2, yc = p.y / 2;
  if (xc < cache.width && yc < cache.height && xc >= 0 && yc >= 0) {
    __builtin_prefetch(&cache.entries[static_cast<std::size_t>(yc) * cache.width + xc]);
    levels_[2].prefetch(xc, yc);
  }
}

WindowMatcher::Outcome WindowMatcher::match_pixel(cv::Point p, Match& out) {
  const Level& left = levels_[0];
  const int h = left.h;
  if (p.x < h || p.y < h || p.x >= left.width - h || p.y >= left.height - h)
    return Outcome::kOutside;
  const bool c2f = options_.coarse_to_fine;
  levels_[0].ensure(p.y);
  levels_[1].ensure(p.y);
  if (c2f) {
    levels_[2].ensure(p.y / 2);
    levels_[3].ensure(p.y / 2);
  }
  float d = 0, score = 0;
  int di = 0;
  bool unique = true, beyond = false;
  if (!search(left, levels_[1], c2f ? &levels_[2] : nullptr, c2f ? &levels_[3] : nullptr,
              &caches_[0], p.x, p.y, true, d, di, score, &unique, &beyond)) {
    if (beyond) return Outcome::kAtRangeLimit;
    return score <= -2 ? Outcome::kFlat : Outcome::kBelowThreshold;
  }
  if (score < options_.threshold) return Outcome::kBelowThreshold;
  if (options_.probe_beyond && di >= options_.max_disparity) return Outcome::kAtRangeLimit;
  if (!unique) return Outcome::kAmbiguous;
  if (options_.lr_check && c2f && !options_.lr_full_reverse) {
    // The reverse search at the coarse level only: its disparity, doubled, must agree with the
    // forward one. As accurate on Aloe as refining it too, for half the cost of the check.
    const int* back = nullptr;
    int back_count = 0;
    coarse_candidates(levels_[3], levels_[2], caches_[1], p.x - di, p.y, false, back, back_count);
    if (back_count == 0 || std::abs(2 * back[0] - di) > options_.lr_tolerance) {
      return Outcome::kLrRejected;
    }
  } else if (options_.lr_check) {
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
  at_limit_.clear();
  MatchStats local;
  // A few pixels ahead is about the memory latency of the work for one pixel.
  constexpr std::size_t kLookahead = 4;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    if (i + kLookahead < pixels.size()) prefetch_pixel(pixels[i + kLookahead]);
    const cv::Point& p = pixels[i];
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
      case Outcome::kAmbiguous:
        ++local.ambiguous;
        break;
      case Outcome::kAtRangeLimit:
        ++local.at_range_limit;
        at_limit_.push_back(p);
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
