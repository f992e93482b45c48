#include "services/stereo_depth/rectifier.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <stdexcept>
#include <string>

namespace pmesh::stereo {
namespace {

bool near(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a, b, cv::NORM_INF) < 1e-9;
}

bool is_zero(const cv::Mat& m) {
  return m.empty() || cv::countNonZero(m != 0) == 0;
}

void to_gray(const cv::Mat& in, cv::Mat& out, const char* which) {
  if (in.type() == CV_8UC1) {
    out = in;
  } else if (in.type() == CV_8UC3) {
    cv::cvtColor(in, out, cv::COLOR_BGR2GRAY);
  } else {
    throw std::invalid_argument(std::string(which) + " image has unsupported type " +
                                std::to_string(in.type()) + " (want 8-bit gray or BGR)");
  }
}

}  // namespace

Rectifier::Rectifier(const StereoCalibration& c) : size_(c.image_size) {
  const cv::Mat eye = cv::Mat::eye(3, 3, CV_64F);
  identity_ = near(c.R1, eye) && near(c.R2, eye) && is_zero(c.D1) && is_zero(c.D2) &&
              near(c.P1.colRange(0, 3), c.K1) && near(c.P2.colRange(0, 3), c.K2);
  if (identity_) return;
  // Fixed-point maps: the fastest form cv::remap takes, with bilinear interpolation.
  cv::initUndistortRectifyMap(c.K1, c.D1, c.R1, c.P1, size_, CV_16SC2, map1_left_, map2_left_);
  cv::initUndistortRectifyMap(c.K2, c.D2, c.R2, c.P2, size_, CV_16SC2, map1_right_, map2_right_);
  if (internal::BilinearRemap::accelerated()) {
    fast_left_ = std::make_unique<internal::BilinearRemap>(map1_left_, map2_left_, size_);
    fast_right_ = std::make_unique<internal::BilinearRemap>(map1_right_, map2_right_, size_);
  }
}

void Rectifier::rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_out,
                        cv::Mat& right_out) {
  if (left.empty() || right.empty()) throw std::invalid_argument("empty image in stereo pair");
  if (left.size() != right.size()) {
    throw std::invalid_argument(
        "left and right images differ in size: " + std::to_string(left.cols) + "x" +
        std::to_string(left.rows) + " vs " + std::to_string(right.cols) + "x" +
        std::to_string(right.rows));
  }
  if (left.size() != size_) {
    throw std::invalid_argument("image size " + std::to_string(left.cols) + "x" +
                                std::to_string(left.rows) + " does not match the calibration's " +
                                std::to_string(size_.width) + "x" + std::to_string(size_.height));
  }
  // Gray first: remapping one channel costs a third of remapping three.
  to_gray(left, gray_left_, "left");
  to_gray(right, gray_right_, "right");
  if (identity_) {
    gray_left_.copyTo(left_out);
    gray_right_.copyTo(right_out);
    return;
  }
  if (fast_left_) {
    fast_left_->apply(gray_left_, left_out);
    fast_right_->apply(gray_right_, right_out);
    return;
  }
  cv::remap(gray_left_, left_out, map1_left_, map2_left_, cv::INTER_LINEAR);
  cv::remap(gray_right_, right_out, map1_right_, map2_right_, cv::INTER_LINEAR);
}

}  // namespace pmesh::stereo
