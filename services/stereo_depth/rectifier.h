// Rectifier: turns a raw stereo pair into a row-aligned gray pair, with the undistort-rectify
// maps computed once from the calibration (cv::initUndistortRectifyMap) and reused every frame.
// A calibration that is already rectified (identity rotation, no distortion, P == K) skips
// the remap entirely. On CPUs with AVX2 the remap is internal::BilinearRemap, bit for bit
// cv::remap's bilinear result in about half the time.
#pragma once

#include <opencv2/core.hpp>

#include <memory>

#include "services/stereo_depth/internal/bilinear_remap.h"
#include "services/stereo_depth/stereo_calibration.h"

namespace pmesh::stereo {

class Rectifier {
 public:
  explicit Rectifier(const StereoCalibration& calibration);

  // Gray (CV_8UC1) rectified images. Inputs are CV_8UC1 or CV_8UC3 (BGR) of the calibration's
  // image size; throws std::invalid_argument otherwise.
  void rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_out, cv::Mat& right_out);

  bool is_identity() const { return identity_; }
  cv::Size image_size() const { return size_; }

 private:
  cv::Size size_;
  bool identity_ = false;
  cv::Mat map1_left_, map2_left_, map1_right_, map2_right_;
  std::unique_ptr<internal::BilinearRemap> fast_left_, fast_right_;  // null: cv::remap
  cv::Mat gray_left_, gray_right_;                                   // reused buffers
};

}  // namespace pmesh::stereo
