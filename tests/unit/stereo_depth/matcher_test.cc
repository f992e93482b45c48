// The window matcher: known shifts, the threshold, the fast path against the definition.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

#include "services/stereo_depth/synthetic_scene.h"
#include "services/stereo_depth/window_matcher.h"

namespace pmesh::stereo {
namespace {

std::vector<cv::Point> grid(cv::Size size, int margin, int step) {
  std::vector<cv::Point> points;
  for (int y = margin; y < size.height - margin; y += step) {
    for (int x = margin; x < size.width - margin; x += step)
      points.emplace_back(x, y);
  }
  return points;
}

struct Preset {
  const char* name;
  bool zero_mean, subpixel, lr_check, coarse_to_fine;
};
const Preset kPresets[] = {{"published", false, false, false, false},
                           {"ncc", true, false, false, false},
                           {"ncc+subpixel+lr", true, true, true, false},
                           {"ncc+coarse-to-fine+lr", true, false, true, true}};

MatcherOptions options_for(const Preset& p) {
  MatcherOptions o;
  o.max_disparity = 63;
  o.zero_mean = p.zero_mean;
  o.subpixel = p.subpixel;
  o.lr_check = p.lr_check;
  o.coarse_to_fine = p.coarse_to_fine;
  return o;
}

TEST(WindowMatcher, KnownShiftGivesThatDisparity) {
  const cv::Mat left = random_texture({320, 240}, 7);
  const int shift = 23;
  // A scene point at left x appears in the right image at x - d: right(x) = left(x + shift).
  const cv::Mat r2 = shifted(left, shift);
  for (const Preset& p : kPresets) {
    WindowMatcher matcher(options_for(p));
    matcher.set_images(left, r2);
    // Pixels whose match lies inside the right image.
    std::vector<cv::Point> pixels;
    for (const cv::Point& q : grid(left.size(), 8, 7)) {
      if (q.x - shift >= 8) pixels.push_back(q);
    }
    std::vector<Match> matches;
    MatchStats stats;
    matcher.match(pixels, matches, &stats);
    EXPECT_EQ(stats.searched, pixels.size()) << p.name;
    EXPECT_GT(matches.size(), pixels.size() * 95 / 100) << p.name;
    std::size_t exact = 0;
    for (const Match& mt : matches)
      exact += std::abs(mt.disparity - shift) < 0.25f ? 1 : 0;
    EXPECT_GT(exact, matches.size() * 98 / 100) << p.name;
  }
}

TEST(WindowMatcher, SubpixelRecoversAFractionalShift) {
  const cv::Mat left = random_texture({320, 240}, 11, 2.0);
  const double shift = 12.5;
  cv::Mat right;
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, -shift, 0, 1, 0);
  cv::warpAffine(left, right, m, left.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  MatcherOptions o;
  o.max_disparity = 40;
  o.zero_mean = true;
  for (bool subpixel : {false, true}) {
    o.subpixel = subpixel;
    WindowMatcher matcher(o);
    matcher.set_images(left, right);
    std::vector<Match> matches;
    matcher.match(grid(left.size(), 20, 9), matches);
    ASSERT_GT(matches.size(), 100u);
    double err = 0;
    for (const Match& mt : matches)
      err += std::abs(mt.disparity - shift);
    err /= static_cast<double>(matches.size());
    if (subpixel) {
      EXPECT_LT(err, 0.2);
    } else {
      EXPECT_NEAR(err, 0.5, 0.05);  // integer disparities: 12 or 13
    }
  }
}

TEST(WindowMatcher, FastPathAgreesWithTheDefinitionAndTheThreshold) {
  const cv::Mat left = random_texture({200, 120}, 3);
  cv::Mat right = random_texture({200, 120}, 4);
  // Half the right image is the left shifted by 9, half is unrelated texture.
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, -9, 0, 1, 0);
  cv::Mat warped;
  cv::warpAffine(left, warped, m, left.size(), cv::INTER_NEAREST, cv::BORDER_REFLECT);
  warped.rowRange(0, 60).copyTo(right.rowRange(0, 60));
  for (bool zero_mean : {false, true}) {
    MatcherOptions o;
    o.max_disparity = 30;
    o.zero_mean = zero_mean;
    o.threshold = zero_mean ? 0.9f : 0.97f;
    WindowMatcher matcher(o);
    matcher.set_images(left, right);
    int matched_top = 0, matched_bottom = 0, bottom = 0;
    for (const cv::Point& p : grid(left.size(), 6, 5)) {
      // Brute force over the whole range, from the definition.
      float best = -2;
      int best_d = -1;
      for (int d = 0; d <= o.max_disparity && p.x - d >= 4; ++d) {
        const float s = matcher.similarity(p, d);
        if (s > best) {
          best = s;
          best_d = d;
        }
      }
      const auto match = matcher.match_one(p);
      if (best >= o.threshold + 1e-4f) {
        ASSERT_TRUE(match.has_value()) << p << " best " << best;
        EXPECT_EQ(static_cast<int>(match->disparity), best_d) << p;
        EXPECT_NEAR(match->score, best, 1e-4) << p;
      } else if (best < o.threshold - 1e-4f) {
        EXPECT_FALSE(match.has_value()) << p << " best " << best;
      }
      // Rows 66 and below have windows entirely in the unrelated half.
      if (p.y >= 66) ++bottom;
      if (match && p.y < 55) ++matched_top;
      if (match && p.y >= 66) ++matched_bottom;
    }
    // The threshold rejects non-matches: with zero-mean windows, unrelated texture rarely
    // reaches 0.9 anywhere in the range.
    EXPECT_GT(matched_top, 200) << zero_mean;
    if (zero_mean) {
      EXPECT_LT(matched_bottom, bottom * 3 / 100) << "of " << bottom;
    }
  }
}

TEST(WindowMatcher, FlatWindowsDoNotMatch) {
  const cv::Mat flat(100, 100, CV_8UC1, cv::Scalar(128));
  MatcherOptions o;
  o.zero_mean = true;
  o.max_disparity = 20;
  WindowMatcher matcher(o);
  matcher.set_images(flat, flat);
  std::vector<Match> matches;
  MatchStats stats;
  matcher.match(grid(flat.size(), 10, 10), matches, &stats);
  EXPECT_TRUE(matches.empty());
  EXPECT_EQ(stats.flat, stats.searched);
}

TEST(WindowMatcher, RejectsBadOptionsAndImages) {
  MatcherOptions o;
  o.window = 4;
  EXPECT_THROW(WindowMatcher{o}, std::invalid_argument);
  o.window = 9;
  o.max_disparity = -1;
  EXPECT_THROW(WindowMatcher{o}, std::invalid_argument);
  WindowMatcher ok{MatcherOptions{}};
  EXPECT_THROW(ok.set_images(cv::Mat(50, 50, CV_8UC1), cv::Mat(50, 60, CV_8UC1)),
               std::invalid_argument);
  EXPECT_THROW(ok.set_images(cv::Mat(50, 50, CV_16UC1), cv::Mat(50, 50, CV_16UC1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace pmesh::stereo

namespace pmesh::stereo {
namespace {

// The rows are prepared lazily, a band ahead of the pixels being matched: pixels in any order,
// one pixel at a time, and a second frame must all give what one sorted pass gives.
TEST(WindowMatcher, AnyPixelOrderGivesTheSameMatches) {
  const cv::Mat left = random_texture({320, 240}, 11);
  const cv::Mat right = shifted(left, 17);
  MatcherOptions o = options_for(kPresets[3]);
  o.subpixel = true;
  std::vector<cv::Point> pixels = grid(left.size(), 5, 3);
  WindowMatcher matcher(o);
  matcher.set_images(left, right);
  std::vector<Match> sorted;
  matcher.match(pixels, sorted);
  ASSERT_GT(sorted.size(), pixels.size() / 2);

  auto same = [](std::vector<Match> a, std::vector<Match> b) {
    auto key = [](const Match& m) { return std::make_pair(m.y, m.x); };
    std::sort(a.begin(), a.end(), [&](auto& p, auto& q) { return key(p) < key(q); });
    std::sort(b.begin(), b.end(), [&](auto& p, auto& q) { return key(p) < key(q); });
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].disparity != b[i].disparity ||
          a[i].score != b[i].score)
        return false;
    }
    return true;
  };
  WindowMatcher fresh(o);
  fresh.set_images(left, right);
  std::vector<cv::Point> reversed(pixels.rbegin(), pixels.rend());
  std::vector<Match> backwards;
  fresh.match(reversed, backwards);
  EXPECT_TRUE(same(sorted, backwards));

  WindowMatcher one_by_one(o);
  one_by_one.set_images(left, right);
  std::vector<Match> singles;
  for (std::size_t i = 0; i < pixels.size(); i += 2) {  // every other, from the bottom up
    const cv::Point p = pixels[pixels.size() - 1 - i];
    if (auto m = one_by_one.match_one(p)) singles.push_back(*m);
  }
  std::vector<cv::Point> every_other;
  for (std::size_t i = 0; i < pixels.size(); i += 2)
    every_other.push_back(pixels[pixels.size() - 1 - i]);
  std::vector<Match> batch;
  matcher.match(every_other, batch);  // the first matcher, on the same frame again
  EXPECT_TRUE(same(singles, batch));

  // A new frame replaces the old one entirely.
  const cv::Mat right2 = shifted(left, 9);
  matcher.set_images(left, right2);
  std::vector<Match> second;
  matcher.match(pixels, second);
  ASSERT_FALSE(second.empty());
  std::size_t nine = 0;
  for (const Match& m : second)
    nine += std::abs(m.disparity - 9) < 0.5f;
  EXPECT_GT(nine, second.size() * 95 / 100);
}

// With coarse-to-fine, the left-right check's search back stops at the coarse level unless
// lr_full_reverse; on a plain shift both keep the true matches, and both reject the pixels whose
// right window is occluded (here: replaced by other texture).
TEST(WindowMatcher, CoarseAndFullSearchBackAgreeOnAShift) {
  const cv::Mat left = random_texture({320, 240}, 5);
  cv::Mat right = shifted(left, 21);
  // An occluder in the right image: its windows match nothing on the left.
  random_texture({60, 240}, 99).copyTo(right.colRange(140, 200));
  std::vector<cv::Point> pixels = grid(left.size(), 5, 4);
  for (bool full : {false, true}) {
    MatcherOptions o = options_for(kPresets[3]);
    o.lr_full_reverse = full;
    WindowMatcher matcher(o);
    matcher.set_images(left, right);
    std::vector<Match> matches;
    MatchStats stats;
    matcher.match(pixels, matches, &stats);
    std::size_t right_answer = 0, in_occluder = 0;
    for (const Match& m : matches) {
      right_answer += m.disparity == 21;
      const float xr = static_cast<float>(m.x) - m.disparity;
      in_occluder += xr > 144 && xr < 196;
    }
    EXPECT_GT(right_answer, matches.size() * 98 / 100) << "full " << full;
    EXPECT_EQ(in_occluder, 0u) << "full " << full;
    EXPECT_GT(stats.below_threshold + stats.lr_rejected, 0u) << "full " << full;
  }
}

}  // namespace
}  // namespace pmesh::stereo
