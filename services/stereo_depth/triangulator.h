// Triangulator: turns a rectified pixel and its disparity into a 3D point, with the calibration's
// disparity-to-depth matrix Q (so Z = f T / d), and carries the point from the rectified left
// camera frame (x right, y down, z forward) into the robot frame (x forward, y left, z up)
// through the camera mount: height above the floor, forward offset, downward pitch.
#pragma once

#include <opencv2/core.hpp>

namespace pmesh::stereo {

struct CameraMount {
  double height_m = 0.4;   // optical centre above the floor
  double forward_m = 0.1;  // optical centre ahead of the robot's origin
  double lateral_m = 0.0;  // optical centre left of the robot's centre line
  double pitch_rad = 0.0;  // positive: looking down
};

class Triangulator {
 public:
  Triangulator(const cv::Mat& Q, CameraMount mount);

  // Camera-frame point (metres) of pixel (x, y) with disparity d > 0.
  cv::Point3f camera_point(float x, float y, float d) const;
  // The same point in the robot frame.
  cv::Point3f robot_point(float x, float y, float d) const;
  cv::Point3f to_robot(const cv::Point3f& camera) const;

  // Disparity at which a point straight ahead lies at camera depth z (for range limits).
  float disparity_at_depth(double z_m) const;

 private:
  cv::Matx44d q_;
  CameraMount mount_;
  double cos_pitch_ = 1;
  double sin_pitch_ = 0;
};

}  // namespace pmesh::stereo
