// StereoRigSpec: the simulated robot's stereo camera described as plain data (what the world
// file's `camera:` section says): image size, field of view, baseline, where the rig sits on the
// robot, lens distortion, the right camera's small misalignment, image noise, the frame rate, and
// the front region the true front distance is measured in. sim_ode/camera builds the model.
#pragma once

#include <array>
#include <cstdint>

namespace pmesh::sim {

struct StereoRigSpec {
  int width = 640;  // pixels, both cameras
  int height = 480;
  double hfov = 1.0471975511965976;  // horizontal field of view, radians (60 degrees)
  double baseline = 0.12;            // metres between the optical centres
  // The rig's centre in the robot frame (x forward from the robot's centre, y left, z up from the
  // floor when the robot stands level) and its downward pitch; the left camera sits baseline/2 to
  // the left of the centre, the right one baseline/2 to the right.
  double forward = 0.2;
  double lateral = 0.0;
  double height_above_floor = 0.45;
  double pitch = 0.06981317007977318;  // radians, positive looking down (4 degrees)
  // Lens distortion of both cameras in OpenCV's model (k1, k2, p1, p2); zeros: ideal pinholes.
  std::array<double, 4> distortion = {-0.06, 0.012, 0.0004, -0.0003};
  // The right camera's deviation from the ideal rig: rotation about its own axes (radians:
  // yaw about its y axis, pitch about its x axis, roll about its z axis) and offset (metres, in
  // the left camera's frame: x right, y down, z forward).
  double right_yaw = 0.004363323129985824;     // 0.25 degrees
  double right_pitch = -0.002617993877991494;  // -0.15 degrees
  double right_roll = 0.003490658503988659;    // 0.2 degrees
  std::array<double, 3> right_offset = {0.0015, -0.001, 0.002};
  double noise_stddev = 1.0;  // Gaussian image noise, grey levels (0: none)
  double rate_hz = 10;        // frames per simulated second
  // The front region of the true front distance (as stereo-depth's defaults): ahead of the
  // robot's centre from min_forward to max_range, within half_width of its centre line.
  double front_min_forward = 0.05;
  double front_max_range = 3.5;
  double front_half_width = 0.4;
};

}  // namespace pmesh::sim
