// DisparityAccuracy: how close disparities come to a ground truth (Middlebury style: a disparity
// image, 0 where unknown), on a chosen set of pixels, for the sparse matcher and for dense
// matchers (StereoBM, StereoSGBM) alike, plus the loader for a Middlebury pair scaled to a width.
#pragma once

#include <opencv2/core.hpp>

#include <cstddef>
#include <string>
#include <vector>

#include "services/stereo_depth/window_matcher.h"

namespace pmesh::stereo {

struct AccuracyFigures {
  std::size_t pixels = 0;      // pixels evaluated (ground truth known)
  std::size_t matched = 0;     // of those, with a disparity
  std::size_t within_1px = 0;  // of the matched, |d - truth| <= 1
  std::size_t gross = 0;       // of the matched, |d - truth| > 3 (a wrong peak, not noise)
  double mean_abs_error = 0;   // over the matched, pixels
  double matched_share() const { return pixels ? double(matched) / double(pixels) : 0; }
  double within_share() const { return matched ? double(within_1px) / double(matched) : 0; }
  // Gross errors as a share of all pixels evaluated, so that matchers compared on the same
  // pixels compare their counts (matching less cannot hide behind a smaller denominator).
  double gross_share() const { return pixels ? double(gross) / double(pixels) : 0; }
};

// Sparse matches against `truth` (CV_32F): `pixels` are all the contour pixels searched.
AccuracyFigures evaluate_matches(const std::vector<Match>& matches,
                                 const std::vector<cv::Point>& pixels, const cv::Mat& truth);

// A dense disparity (CV_32F, negative = invalid) against `truth` at `pixels`.
AccuracyFigures evaluate_dense(const cv::Mat& disparity, const std::vector<cv::Point>& pixels,
                               const cv::Mat& truth);

// StereoBM / StereoSGBM output (CV_16S, 4 fractional bits) as CV_32F with invalid < 0.
cv::Mat dense_to_float(const cv::Mat& disparity16);

struct MiddleburyPair {
  cv::Mat left, right;  // gray, scaled
  cv::Mat truth;        // CV_32F disparity of the left view in scaled pixels, 0 unknown
  double scale = 1;
};

// Loads left/right/ground truth (gray value = disparity in pixels) and scales all three to
// `width` pixels wide, the disparities by the same factor. Throws std::runtime_error.
MiddleburyPair load_middlebury(const std::string& left, const std::string& right,
                               const std::string& truth, int width);

}  // namespace pmesh::stereo
