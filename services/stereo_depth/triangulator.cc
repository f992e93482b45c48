#include "services/stereo_depth/triangulator.h"

#include <cmath>
#include <stdexcept>

namespace pmesh::stereo {

Triangulator::Triangulator(const cv::Mat& Q, CameraMount mount) : mount_(mount) {
  if (Q.rows != 4 || Q.cols != 4) throw std::invalid_argument("Q must be 4x4");
  cv::Mat(Q).convertTo(cv::Mat(4, 4, CV_64F, q_.val), CV_64F);
  cos_pitch_ = std::cos(mount.pitch_rad);
  sin_pitch_ = std::sin(mount.pitch_rad);
}

cv::Point3f Triangulator::camera_point(float x, float y, float d) const {
  // Q (x, y, d, 1) written out, with one division: this runs for every match of every frame.
  const double* q = q_.val;
  const double hw = q[12] * x + q[13] * y + q[14] * d + q[15];
  if (hw == 0) return {0, 0, 0};
  const double inv = 1.0 / hw;
  return {static_cast<float>((q[0] * x + q[1] * y + q[2] * d + q[3]) * inv),
          static_cast<float>((q[4] * x + q[5] * y + q[6] * d + q[7]) * inv),
          static_cast<float>((q[8] * x + q[9] * y + q[10] * d + q[11]) * inv)};
}

cv::Point3f Triangulator::to_robot(const cv::Point3f& c) const {
  // Camera axes in the robot frame, pitched down by theta about the camera's x axis:
  //   x_c = (0, -1, 0), y_c = (-sin, 0, -cos), z_c = (cos, 0, -sin).
  const double x = mount_.forward_m + c.z * cos_pitch_ - c.y * sin_pitch_;
  const double y = mount_.lateral_m - c.x;
  const double z = mount_.height_m - c.z * sin_pitch_ - c.y * cos_pitch_;
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
}

cv::Point3f Triangulator::robot_point(float x, float y, float d) const {
  return to_robot(camera_point(x, y, d));
}

float Triangulator::disparity_at_depth(double z_m) const {
  // Z = Q23 / (Q32 d + Q33)  =>  d = (Q23 / Z - Q33) / Q32.
  return static_cast<float>((q_(2, 3) / z_m - q_(3, 3)) / q_(3, 2));
}

}  // namespace pmesh::stereo
