#include "sim_ode/camera/stereo_rig.h"

#include <opencv2/calib3d.hpp>

#include <cmath>

namespace pmesh::sim {
namespace {

PinholeCamera make_camera(const StereoRigSpec& s, const Pose3& in_robot) {
  const double f = (s.width / 2.0) / std::tan(s.hfov / 2);
  return PinholeCamera(s.width, s.height, f, f, (s.width - 1) / 2.0, (s.height - 1) / 2.0,
                       s.distortion, in_robot);
}

Pose3 left_pose(const StereoRigSpec& s) {
  Pose3 p = forward_camera_rotation(s.pitch);
  p.t = {s.forward, s.lateral + s.baseline / 2, s.height_above_floor};
  return p;
}

Pose3 right_pose(const StereoRigSpec& s) {
  // The ideal right camera is baseline metres along the left camera's x axis; the misalignment
  // moves it by the offset (left camera frame) and turns it about its own axes.
  const Pose3 left = left_pose(s);
  const Pose3 ideal = left * Pose3::translation({s.baseline + s.right_offset[0], s.right_offset[1],
                                                 s.right_offset[2]});
  const Pose3 turn = Pose3::rotation({0, 1, 0}, s.right_yaw) *
                     Pose3::rotation({1, 0, 0}, s.right_pitch) *
                     Pose3::rotation({0, 0, 1}, s.right_roll);
  return ideal * turn;
}

cv::Mat to_mat(const Pose3& p, cv::Mat& T) {
  cv::Mat R(3, 3, CV_64F);
  for (int i = 0; i < 9; ++i)
    R.at<double>(i / 3, i % 3) = p.R[i];
  T = (cv::Mat_<double>(3, 1) << p.t[0], p.t[1], p.t[2]);
  return R;
}

}  // namespace

Pose3 forward_camera_rotation(double pitch) {
  const double c = std::cos(pitch), s = std::sin(pitch);
  // Columns: the camera's x (right), y (down) and z (forward) axes in the robot frame.
  Pose3 p;
  p.R = {0,  -s, c,  //
         -1, 0,  0,  //
         0,  -c, -s};
  return p;
}

StereoRig::StereoRig(const StereoRigSpec& spec)
    : spec_(spec),
      left_(make_camera(spec, left_pose(spec))),
      right_(make_camera(spec, right_pose(spec))) {}

stereo::StereoCalibration StereoRig::calibration() const {
  stereo::StereoCalibration c;
  c.image_size = cv::Size(spec_.width, spec_.height);
  auto intrinsics = [](const PinholeCamera& cam, cv::Mat& K, cv::Mat& D) {
    K = (cv::Mat_<double>(3, 3) << cam.fx(), 0, cam.cx(), 0, cam.fy(), cam.cy(), 0, 0, 1);
    const auto& d = cam.distortion();
    D = (cv::Mat_<double>(1, 5) << d[0], d[1], d[2], d[3], 0);
  };
  intrinsics(left_, c.K1, c.D1);
  intrinsics(right_, c.K2, c.D2);
  c.R = to_mat(left_in_right(), c.T);
  const double* t = c.T.ptr<double>();
  const cv::Mat tx = (cv::Mat_<double>(3, 3) << 0, -t[2], t[1], t[2], 0, -t[0], -t[1], t[0], 0);
  c.E = tx * c.R;
  c.F = c.K2.inv().t() * c.E * c.K1.inv();
  c.F /= c.F.at<double>(2, 2);
  cv::stereoRectify(c.K1, c.D1, c.K2, c.D2, c.image_size, c.R, c.T, c.R1, c.R2, c.P1, c.P2, c.Q,
                    cv::CALIB_ZERO_DISPARITY, 0, c.image_size);
  return c;
}

}  // namespace pmesh::sim
