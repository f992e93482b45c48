// ContourExtractor: the published method's obstacle contours. Morphology (an opening, then a
// closing applied repeatedly) flattens texture so that obstacle regions (intensity holes or
// bumps) stand out from the background; Canny with two thresholds then gives their contours,
// and the contour pixels far enough from the border for a full matching window are listed.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "services/stereo_depth/edge_detector.h"

namespace pmesh::stereo {

struct ContourOptions {
  int element_shape = 0;       // cv::MORPH_RECT (0), cv::MORPH_CROSS (1), cv::MORPH_ELLIPSE (2)
  int element_size = 5;        // pixels, odd
  int opening_iterations = 1;  // the opening applied first
  int closing_repeats = 2;     // how many times the closing is applied after it
  // Hysteresis thresholds. The matcher's cost follows the number of contour pixels: 50/150 gives
  // 30 % fewer of them than 40/120 on Aloe (3.1-3.5x StereoBM's speed instead of 2.5-2.9x) for 0.4
  // points less within-1-px accuracy (97.3 % against 97.7 %); see the README.
  double canny_low = 50;
  double canny_high = 150;
  int margin = 4;  // contour pixels closer than this to the border are dropped (window / 2)
  // Not in the published method (0 = off): drop contour pixels whose edge is closer to
  // horizontal than this, i.e. keep only |gy| <= max_edge_slope * |gx|. Along a row, a
  // horizontal edge looks the same at every shift, so its matches are guesses.
  double max_edge_slope = 0;
};

class ContourExtractor {
 public:
  explicit ContourExtractor(ContourOptions options);

  // `gray` is CV_8UC1. Fills `morphology` (the filtered image), `edges` (Canny, 0/255: exactly
  // cv::Canny's) and `pixels` (the contour pixels inside the margin, row by row). Not const:
  // the edge detector's buffers and the derivatives are kept from one frame to the next.
  void extract(const cv::Mat& gray, cv::Mat& morphology, cv::Mat& edges,
               std::vector<cv::Point>& pixels);

  const ContourOptions& options() const { return options_; }

 private:
  ContourOptions options_;
  cv::Mat element_;
  EdgeDetector detector_;
  cv::Mat dx_, dy_;  // the Sobel derivatives of the morphology image, from the detector
};

}  // namespace pmesh::stereo
