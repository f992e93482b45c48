// SyntheticScene: renders a rectified stereo pair of fronto-parallel textured boxes in front of a
// textured wall, with its exact disparity map and calibration. Both views sample the same
// texture at the same point of each surface, so the pair is geometrically exact: the right view
// is the left one warped by the disparity its depth implies (Z = f b / d), occlusions included.
// Used by tests, the accuracy program and the benchmark.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "services/stereo_depth/stereo_calibration.h"

namespace pmesh::stereo {

struct SyntheticBox {
  // Camera frame (x right, y down, z forward), metres.
  double left_m = -0.3, right_m = 0.3, top_m = -0.3, bottom_m = 0.3;
  double depth_m = 1.5;
};

struct SyntheticScene {
  cv::Size size{640, 480};
  double focal_px = 400;
  double baseline_m = 0.12;
  double wall_depth_m = 6.0;
  std::vector<SyntheticBox> boxes;
  unsigned seed = 1;
};

struct SyntheticPair {
  cv::Mat left, right;  // CV_8UC1
  cv::Mat disparity;    // CV_32F, left view, pixels
  StereoCalibration calibration;
};

SyntheticPair render_scene(const SyntheticScene& scene);

// Shifts `image` left by `disparity` pixels (right view of a fronto-parallel plane): right(x) =
// left(x + disparity), columns that fall outside filled from a reflected copy.
cv::Mat shifted(const cv::Mat& image, int disparity);

// A random gray texture with features a few pixels wide.
cv::Mat random_texture(cv::Size size, unsigned seed, double blur_sigma = 1.5);

}  // namespace pmesh::stereo
