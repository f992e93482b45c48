// StereoRig: the simulated robot's stereo camera built from a StereoRigSpec: two pinhole cameras
// with the spec's intrinsics and distortion, the left one baseline/2 left of the rig's centre and
// the right one baseline/2 right of it with its small misalignment, both pitched down. It knows
// its true calibration, in the stereo library's type and file format, so stereo-depth can run on
// the simulated robot exactly calibrated.
#pragma once

#include "services/stereo_depth/stereo_calibration.h"
#include "sim_ode/camera/pinhole_camera.h"
#include "sim_ode/camera/pose3.h"
#include "sim_ode/stereo_rig_spec.h"

namespace pmesh::sim {

class StereoRig {
 public:
  explicit StereoRig(const StereoRigSpec& spec);

  const StereoRigSpec& spec() const { return spec_; }
  const PinholeCamera& left() const { return left_; }
  const PinholeCamera& right() const { return right_; }

  // The left camera's frame as seen from the right camera's (OpenCV's R, T: X_r = R X_l + T).
  Pose3 left_in_right() const { return right_.in_robot().inverse() * left_.in_robot(); }

  // The true calibration: both cameras' K and D (1x5, k3 = 0), R, T, E, F, and Bouguet's
  // rectification as stereo-calibrate computes it (zero disparity at infinity, alpha 0).
  stereo::StereoCalibration calibration() const;

 private:
  StereoRigSpec spec_;
  PinholeCamera left_;
  PinholeCamera right_;
};

// The camera frame (x right, y down, z forward) of a camera looking along the robot's x axis,
// pitched down by `pitch` radians, as a rotation into the robot frame (x forward, y left, z up).
Pose3 forward_camera_rotation(double pitch);

}  // namespace pmesh::sim
