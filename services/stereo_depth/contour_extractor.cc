#include "services/stereo_depth/contour_extractor.h"

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <bit>
#include <cstdlib>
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

  // The list, without a branch per pixel (they are mispredicted too often on real edges):
  // edge bytes are 0/255, so their top bits say where the edge pixels of 16 are, and every edge
  // pixel is written to the output, which only advances for the ones kept.
  const int m = std::max(options_.margin, 1);
  const double slope = options_.max_edge_slope;
  const int end = edges.cols - m;
  pixels.clear();
  if (edges.rows <= 2 * m || end <= m) return;
  pixels.resize(static_cast<std::size_t>(
      cv::countNonZero(edges(cv::Range(m, edges.rows - m), cv::Range(m, end)))));
  cv::Point* out = pixels.data();
  for (int y = m; y < edges.rows - m; ++y) {
    const uchar* row = edges.ptr<uchar>(y);
    const short* gx = dx_.ptr<short>(y);
    const short* gy = dy_.ptr<short>(y);
    // Inside the margin the detector's Sobel is the 3x3 one at this very pixel.
    auto take = [&](int x) {
      const bool keep = !(slope > 0 && std::abs(gy[x]) > slope * std::abs(gx[x]));
      *out = cv::Point(x, y);
      out += keep;
    };
    int x = m;
#if CV_SIMD128
    // 16 pixels at a time: one mask bit per edge pixel.
    for (; x + 16 <= end; x += 16) {
      for (unsigned bits = static_cast<unsigned>(cv::v_signmask(cv::v_load(row + x))); bits != 0;
           bits &= bits - 1)
        take(x + std::countr_zero(bits));
    }
#endif
    for (; x < end; ++x)
      if (row[x]) take(x);
  }
  pixels.resize(static_cast<std::size_t>(out - pixels.data()));
}

}  // namespace pmesh::stereo
