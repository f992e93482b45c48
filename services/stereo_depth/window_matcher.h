// WindowMatcher: the published method's matcher. For each contour pixel of the left image, the
// N x N gray window around it is a vector v1; along the same row of the right image, within a
// disparity range, the window v2 with the largest cosine similarity v1.v2 / (|v1| |v2|) is the
// match, and a best cosine below the threshold (0.9) means "no match".
//
// Options, all off by default (then it is exactly the published method):
//   zero_mean       subtract each window's mean first (normalised cross-correlation): windows of
//                   positive intensities otherwise all point roughly the same way;
//   subpixel        refine the disparity by a parabola through the best cosine and its neighbours;
//   lr_check        search back from the matched right window and keep the match only when the
//                   left-right disparities agree (with coarse_to_fine, the search back stops at
//                   the coarse level unless lr_full_reverse: on Aloe that is as accurate, and
//                   half the check's cost);
//   coarse_to_fine  fewer, better candidates: search a half-resolution pair first, then only
//                   around its best few disparities at full resolution;
//   uniqueness      reject ambiguous matches (repetitive texture): the best cosine must beat the
//                   best one outside its own peak by a margin, as StereoBM's uniqueness ratio
//                   does; the same test at the coarse level (over the whole range) and at the
//                   full level (over the candidates searched there).
// Speed: window norms and sums come from one pass of running sums per frame; the inner loop is an
// exact 16-bit integer multiply-add over contiguous candidate positions of one image row, two
// window columns per instruction, in the widest vectors the CPU has (internal/matcher_kernels.h),
// with no copy or allocation per pixel.
#pragma once

#include <opencv2/core.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "services/stereo_depth/internal/matcher_kernels.h"

namespace pmesh::stereo {

struct MatcherOptions {
  int window = 9;           // N, odd
  int min_disparity = 0;    // pixels
  int max_disparity = 127;  // pixels, inclusive
  float threshold = 0.9f;   // minimum best cosine for a match
  bool zero_mean = false;
  bool subpixel = false;
  bool lr_check = false;
  float lr_tolerance = 1.0f;     // pixels
  bool lr_full_reverse = false;  // with coarse_to_fine: refine the search back at full resolution
  bool coarse_to_fine = false;
  int coarse_candidates = 1;  // coarse disparities refined at full resolution
  int fine_radius = 3;        // full-resolution pixels searched around each coarse candidate
  int coarse_window = 0;      // window at half resolution, odd; 0: about half the full window
  // Uniqueness, in percent (0 = off): a match is kept only when the runner-up's dissimilarity
  // (1 - cosine) exceeds the best's by this share, (1 - runner_up) > (1 - best) (1 + u / 100).
  // The runner-up is the best cosine outside the best's own peak (the run of candidates on
  // either side of it over which the cosine keeps falling), so a broad peak is not ambiguous,
  // two near-equal peaks a period apart are.
  float uniqueness = 0;
  // Look beyond the range: a match at its largest disparity is reported in at_range_limit()
  // instead of matched (the true one may lie beyond); with coarse_to_fine the coarse level also
  // searches twice the range (to half the nearest distance), so that a pixel whose confident
  // (threshold) and unique coarse match lies beyond the range is reported there too.
  bool probe_beyond = false;
};

struct Match {
  int x = 0;  // left image pixel
  int y = 0;
  float disparity = 0;  // pixels, x_left - x_right
  float score = 0;      // best cosine
};

struct MatchStats {
  std::size_t searched = 0;         // contour pixels searched
  std::size_t matched = 0;          // passed every test
  std::size_t flat = 0;             // window without contrast: cosine undefined
  std::size_t below_threshold = 0;  // best cosine under the threshold
  std::size_t lr_rejected = 0;      // failed the left-right check
  std::size_t ambiguous = 0;        // failed the uniqueness test
  std::size_t at_range_limit = 0;   // best at the largest disparity: may lie beyond the range
};

class WindowMatcher {
 public:
  explicit WindowMatcher(MatcherOptions options);
  ~WindowMatcher();
  WindowMatcher(const WindowMatcher&) = delete;
  WindowMatcher& operator=(const WindowMatcher&) = delete;

  // Takes a rectified gray pair (CV_8UC1, same size) for matching. The matcher shares both
  // images (no copy) and reads them while matching, as it prepares rows on demand: do not write
  // into them until the frame's last match() or match_one().
  void set_images(const cv::Mat& left, const cv::Mat& right);

  // Matches every pixel of `pixels` (left image); appends the matches to `out` (cleared first).
  void match(const std::vector<cv::Point>& pixels, std::vector<Match>& out,
             MatchStats* stats = nullptr);

  // The match of one left pixel, or nothing when it has none.
  std::optional<Match> match_one(cv::Point left_pixel);

  // The similarity the matcher uses between left window (x, y) and right window (x - d, y).
  float similarity(cv::Point left_pixel, int disparity) const;

  const MatcherOptions& options() const { return options_; }

  // With probe_beyond, the left pixels of the last match() whose best candidate was the largest
  // disparity of the range or beyond it (above the threshold): the point is nearer than the
  // range can measure. They are not matches (the disparity would be a guess).
  const std::vector<cv::Point>& at_range_limit() const { return at_limit_; }

  // The kernel set in use ("baseline" or "avx2").
  std::string_view kernel() const { return kernel_.name; }

 private:
  struct Level;
  struct CoarseCache;
  enum class Outcome {
    kMatched,
    kFlat,
    kBelowThreshold,
    kLrRejected,
    kAmbiguous,
    kAtRangeLimit,
    kOutside
  };

  Outcome match_pixel(cv::Point p, Match& out);
  void prefetch_pixel(cv::Point p) const;
  // Best disparity of the window at (x, y) of `source`, searched in `target` (forward: right
  // candidates at x - d; reverse: left candidates at x + d). Returns false for a flat window.
  // `unique` (may be null) tells whether the best passed the uniqueness test at both levels;
  // `beyond` (may be null) whether the coarse level saw a confident, unique match beyond the
  // range (probe_beyond; then it returns false).
  bool search(const Level& source, const Level& target, const Level* coarse_source,
              const Level* coarse_target, CoarseCache* cache, int x, int y, bool forward,
              float& disparity, int& integer_disparity, float& score, bool* unique = nullptr,
              bool* beyond = nullptr);
  // `flags` (may be null): kUnique when the best coarse disparity passed the uniqueness test,
  // kConfident when its cosine reached the threshold.
  static constexpr int kUnique = 1, kConfident = 2;
  void coarse_candidates(const Level& source, const Level& target, CoarseCache& cache, int x, int y,
                         bool forward, const int*& candidates, int& count, int* flags = nullptr);
  // The uniqueness test on a best score and its runner-up (-2: none).
  bool is_unique(float best, float runner_up) const;

  MatcherOptions options_;
  const internal::MatcherKernels& kernel_;
  std::vector<Level> levels_;        // [0] left, [1] right, [2] coarse left, [3] coarse right
  std::vector<CoarseCache> caches_;  // forward, reverse
  cv::Mat half_left_, half_right_;   // the coarse pair
  int coarse_out_[16] = {};          // coarse_candidates' answer
  std::vector<float> scores_;        // scratch: one row of candidate scores
  std::vector<int32_t> dots_;        // scratch: one row of integer dot products
  std::vector<cv::Point> at_limit_;
  uint32_t frame_ = 0;
};

}  // namespace pmesh::stereo
