#include "services/stereo_depth/contour_extractor.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace pmesh::stereo {

ContourExtractor::ContourExtractor(ContourOptions options) : options_(options) {
  if (options_.element_size < 1 || options_.element_size % 2 == 0) {
    throw std::invalid_argument("morphology element size must be odd and positive");
  }
  if (options_.element_shape < 0 || options_.element_shape > 2) {
    throw std::invalid_argument(
        "morphology element shape must be 0 (rect), 1 (cross) or 2 (ellipse)");
  }
  if (options_.canny_low < 0 || options_.canny_high < options_.canny_low) {
    throw std::invalid_argument("Canny thresholds must satisfy 0 <= low <= high");
  }
  element_ = cv::getStructuringElement(options_.element_shape,
                                       cv::Size(options_.element_size, options_.element_size));
}

void ContourExtractor::extract(const cv::Mat& gray, cv::Mat& morphology, cv::Mat& edges,
                               std::vector<cv::Point>& pixels) const {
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
  cv::Canny(morphology, edges, options_.canny_low, options_.canny_high);

  pixels.clear();
  const int m = std::max(options_.margin, 1);
  const double slope = options_.max_edge_slope;
  for (int y = m; y < edges.rows - m; ++y) {
    const uchar* row = edges.ptr<uchar>(y);
    const uchar* up = morphology.ptr<uchar>(y - 1);
    const uchar* mid = morphology.ptr<uchar>(y);
    const uchar* down = morphology.ptr<uchar>(y + 1);
    for (int x = m; x < edges.cols - m; ++x) {
      if (!row[x]) continue;
      if (slope > 0) {
        // Sobel at this pixel only.
        const int gx =
            (up[x + 1] - up[x - 1]) + 2 * (mid[x + 1] - mid[x - 1]) + (down[x + 1] - down[x - 1]);
        const int gy =
            (down[x - 1] - up[x - 1]) + 2 * (down[x] - up[x]) + (down[x + 1] - up[x + 1]);
        if (std::abs(gy) > slope * std::abs(gx)) continue;
      }
      pixels.emplace_back(x, y);
    }
  }
}

}  // namespace pmesh::stereo
