// SyntheticScene: renders a rectified stereo pair of fronto-parallel textured boxes in front of a
// textured wall, with its exact disparity map and calibration. Both views sample the same
// texture at the same point of each surface, so the pair is geometrically exact: the right view
// is the left one warped by the disparity its depth implies (Z = f b / d), occlusions included.
// Surfaces are a random texture by default, or a periodic one (stripes, checkers, floor tiles,
// with a little random texture mixed in, as real patterns are never exactly periodic): the
// repetitive textures where a wrong-period match is easy to count. An optional floor plane with
// its own texture. Used by tests, the accuracy program and the benchmark.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "services/stereo_depth/stereo_calibration.h"

namespace pmesh::stereo {

// How a surface is painted. Periods are on the surface, in metres.
struct SurfaceTexture {
  enum Kind { kRandom, kStripes, kCheckers, kTiles };
  Kind kind = kRandom;
  double period_m = 0.05;  // stripes (vertical: the intensity varies along x), checkers, tiles
  double noise = 0.15;     // periodic kinds: share of the random texture mixed in
};

struct SyntheticBox {
  // Camera frame (x right, y down, z forward), metres.
  double left_m = -0.3, right_m = 0.3, top_m = -0.3, bottom_m = 0.3;
  double depth_m = 1.5;
  SurfaceTexture texture;  // every box with the same texture looks the same: identical boxes
};

struct SyntheticScene {
  cv::Size size{640, 480};
  double focal_px = 400;
  double baseline_m = 0.12;
  double wall_depth_m = 6.0;
  SurfaceTexture wall;
  double floor_below_m = 0;  // > 0: a floor plane this far below the camera (y = +floor_below_m)
  SurfaceTexture floor{SurfaceTexture::kTiles, 0.3, 0.15};
  std::vector<SyntheticBox> boxes;
  unsigned seed = 1;
  // > 0: independent Gaussian noise of this standard deviation (gray levels) in each view, as a
  // camera's sensor adds; the disparity stays exact.
  double camera_noise = 0;
};

struct SyntheticPair {
  cv::Mat left, right;  // CV_8UC1
  cv::Mat disparity;    // CV_32F, left view, pixels
  StereoCalibration calibration;
};

SyntheticPair render_scene(const SyntheticScene& scene);

// A named scene with exact ground truth for the accuracy figures.
struct NamedScene {
  const char* name;
  SyntheticScene scene;
};

// The repetitive-texture scenes (stripes and checkers of several periods, a tiled floor, a shelf
// of identical boxes), each with an obstacle before a background.
std::vector<NamedScene> periodic_scenes();

// Shifts `image` left by `disparity` pixels (right view of a fronto-parallel plane): right(x) =
// left(x + disparity), columns that fall outside filled from a reflected copy.
cv::Mat shifted(const cv::Mat& image, int disparity);

// A random gray texture with features a few pixels wide.
cv::Mat random_texture(cv::Size size, unsigned seed, double blur_sigma = 1.5);

}  // namespace pmesh::stereo
