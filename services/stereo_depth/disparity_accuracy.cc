#include "services/stereo_depth/disparity_accuracy.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

namespace pmesh::stereo {
namespace {

void add(AccuracyFigures& f, float d, float truth) {
  ++f.matched;
  const double e = std::abs(d - truth);
  f.mean_abs_error += e;
  if (e <= 1.0) ++f.within_1px;
  if (e > 3.0) ++f.gross;
}

void finish(AccuracyFigures& f) {
  if (f.matched) f.mean_abs_error /= static_cast<double>(f.matched);
}

}  // namespace

AccuracyFigures evaluate_matches(const std::vector<Match>& matches,
                                 const std::vector<cv::Point>& pixels, const cv::Mat& truth) {
  AccuracyFigures f;
  for (const cv::Point& p : pixels)
    f.pixels += truth.at<float>(p) > 0 ? 1 : 0;
  for (const Match& m : matches) {
    const float t = truth.at<float>(m.y, m.x);
    if (t > 0) add(f, m.disparity, t);
  }
  finish(f);
  return f;
}

AccuracyFigures evaluate_dense(const cv::Mat& disparity, const std::vector<cv::Point>& pixels,
                               const cv::Mat& truth) {
  AccuracyFigures f;
  for (const cv::Point& p : pixels) {
    const float t = truth.at<float>(p);
    if (t <= 0) continue;
    ++f.pixels;
    const float d = disparity.at<float>(p);
    if (d >= 0) add(f, d, t);
  }
  finish(f);
  return f;
}

cv::Mat dense_to_float(const cv::Mat& disparity16) {
  cv::Mat out;
  disparity16.convertTo(out, CV_32F, 1.0 / 16);
  // Invalid pixels come out as (min_disparity - 1); anything negative is invalid here.
  return out;
}

MiddleburyPair load_middlebury(const std::string& left, const std::string& right,
                               const std::string& truth, int width) {
  MiddleburyPair p;
  const cv::Mat l = cv::imread(left, cv::IMREAD_GRAYSCALE);
  const cv::Mat r = cv::imread(right, cv::IMREAD_GRAYSCALE);
  const cv::Mat t = cv::imread(truth, cv::IMREAD_GRAYSCALE);
  if (l.empty()) throw std::runtime_error("cannot read " + left);
  if (r.empty()) throw std::runtime_error("cannot read " + right);
  if (t.empty()) throw std::runtime_error("cannot read " + truth);
  if (l.size() != r.size() || l.size() != t.size()) {
    throw std::runtime_error("Middlebury images differ in size: " + left);
  }
  p.scale = static_cast<double>(width) / l.cols;
  const cv::Size size(width, static_cast<int>(std::lround(l.rows * p.scale)));
  cv::resize(l, p.left, size, 0, 0, cv::INTER_AREA);
  cv::resize(r, p.right, size, 0, 0, cv::INTER_AREA);
  // Nearest neighbour keeps "unknown" (0) from bleeding into known disparities.
  cv::Mat tf;
  t.convertTo(tf, CV_32F, p.scale);
  cv::resize(tf, p.truth, size, 0, 0, cv::INTER_NEAREST);
  return p;
}

}  // namespace pmesh::stereo
