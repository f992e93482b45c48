// StereoCalibration: everything known about a calibrated stereo rig (both cameras' intrinsics
// and distortion, the pose of the right camera, and Bouguet's rectification), stored as one
// OpenCV YAML file that stereo-calibrate writes and stereo-depth reads.
#pragma once

#include <opencv2/core.hpp>

#include <stdexcept>
#include <string>

namespace pmesh::stereo {

// A calibration file that is missing or wrong; the message names the file and the field.
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StereoCalibration {
  cv::Size image_size;
  cv::Mat K1, D1, K2, D2;  // intrinsics (3x3) and distortion (1xN) of the left and right cameras
  cv::Mat R, T, E, F;      // right camera relative to the left: rotation, translation (metres)
  cv::Mat R1, R2, P1, P2;  // rectifying rotations and projections (Bouguet)
  cv::Mat Q;               // 4x4 disparity-to-depth matrix

  // Focal length (pixels) and baseline (metres) of the rectified pair, from P2.
  double focal_px() const;
  double baseline_m() const;

  // A rig that is already rectified (Middlebury pairs, synthetic pairs): identity rotations,
  // no distortion, both cameras with focal length f and principal point (cx, cy), the right
  // camera `baseline_m` to the right of the left one.
  static StereoCalibration rectified(cv::Size size, double focal_px, double baseline_m, double cx,
                                     double cy);

  // Throws CalibrationError naming the file and the missing or malformed field.
  static StereoCalibration load(const std::string& path);
  void save(const std::string& path) const;
};

}  // namespace pmesh::stereo
