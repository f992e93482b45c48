#include "services/stereo_depth/contour_extractor.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace pmesh::stereo {

namespace {

ContourOptions checked(ContourOptions o) {
  if (o.canny_low < 0 || o.canny_high < o.canny_low) {
    throw std::invalid_argument("Canny thresholds must satisfy 0 <= low <= high");
  }
  return o;
}

}  // namespace

ContourExtractor::ContourExtractor(ContourOptions options)
    : options_(checked(options)), detector_(options_.canny_low, options_.canny_high) {
  if (options_.element_size < 1 || options_.element_size % 2 == 0) {
    throw std::invalid_argument("morphology element size must be odd and positive");
  }
  if (options_.element_shape < 0 || options_.element_shape > 2) {
    throw std::invalid_argument(
        "morphology element shape must be 0 (rect), 1 (cross) or 2 (ellipse)");
  }
  element_ = cv::getStructuringElement(options_.element_shape,
                                       cv::Size(options_.element_size, options_.element_size));
}

void ContourExtractor::extract(const cv::Mat& gray, cv::Mat& morphology, cv::Mat& edges,
                               std::vector<cv::Point>& pixels) {
  CV_Assert(gray.type() == CV_8UC1);
  if (options_.opening_iterations > 0) {
    cv::morphologyEx(gray, morphology, cv::MORPH_OPEN, element_, cv::Point(-1, -1),
                     options_.opening_iterations);
  } else {
    gray.copyTo(morphology);
  }
  for (int i = 0; i < options_.closing_repeats; ++i) {
    cv::morphologyEx(morphology, morphology, cv::MORPH_CLOSE, element_);
  }
  // The same edges as cv::Canny(morphology, edges, low, high), and its Sobel derivatives.
  detector_.detect(morphology, edges, dx_, dy_);

  pixels.clear();
  const int m = std::max(options_.margin, 1);
  const double slope = options_.max_edge_slope;
  const int end = edges.cols - m;
  for (int y = m; y < edges.rows - m; ++y) {
    const uchar* row = edges.ptr<uchar>(y);
    const short* gx = dx_.ptr<short>(y);
    const short* gy = dy_.ptr<short>(y);
    auto take = [&](int x) {
      if (!row[x]) return;
      // Inside the margin the detector's Sobel is the 3x3 one at this very pixel.
      if (slope > 0 && std::abs(gy[x]) > slope * std::abs(gx[x])) return;
      pixels.emplace_back(x, y);
    };
    int x = m;
    // Edge rows are mostly zero: skip them 8 bytes at a time.
    for (; x + 8 <= end; x += 8) {
      std::uint64_t word;
      std::memcpy(&word, row + x, sizeof word);
      if (word == 0) continue;
      for (int k = 0; k < 8; ++k)
        take(x + k);
    }
    for (; x < end; ++x)
      take(x);
  }
}

}  // namespace pmesh::stereo
