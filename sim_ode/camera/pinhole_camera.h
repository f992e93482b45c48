// PinholeCamera: one simulated camera: intrinsics, OpenCV's lens distortion (k1, k2, p1, p2), its
// pose on the robot, and a table with the ray of every pixel (the undistorted normalised
// coordinates of the pixel's centre), so that rendering never inverts the distortion per frame.
// Pixel (0, 0)'s centre is at image coordinates (0, 0), as in OpenCV.
#pragma once

#include <array>
#include <vector>

#include "sim_ode/camera/pose3.h"

namespace pmesh::sim {

class PinholeCamera {
 public:
  static constexpr int kTile = 16;  // the renderer culls primitives per tile of kTile^2 pixels

  // The bounds of the rays (x/z, y/z) of one tile's pixels.
  struct TileBounds {
    float x0, x1, y0, y1;
  };

  PinholeCamera(int width, int height, double fx, double fy, double cx, double cy,
                std::array<double, 4> distortion, Pose3 in_robot);

  int width() const { return width_; }
  int height() const { return height_; }
  double fx() const { return fx_; }
  double fy() const { return fy_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  const std::array<double, 4>& distortion() const { return distortion_; }
  // Camera frame (x right, y down, z forward) to robot frame.
  const Pose3& in_robot() const { return in_robot_; }

  // The ray table: x/z and y/z of pixel (u, v)'s ray at index v * ray_stride() + u; rows are
  // padded to whole tiles with copies of their last pixel's ray.
  const std::vector<float>& ray_x() const { return ray_x_; }
  const std::vector<float>& ray_y() const { return ray_y_; }
  int ray_stride() const { return tiles_x_ * kTile; }
  int tiles_x() const { return tiles_x_; }
  int tiles_y() const { return tiles_y_; }
  const std::vector<TileBounds>& tiles() const { return tiles_; }

  // The distorted pixel a camera-frame point images to; false behind the camera.
  bool project(const Vec3& p_camera, double& u, double& v) const;
  // Normalised undistorted coordinates of image point (u, v) (the inverse of the distortion,
  // iterated to convergence).
  void undistort(double u, double v, double& x, double& y) const;

 private:
  int width_, height_;
  double fx_, fy_, cx_, cy_;
  std::array<double, 4> distortion_;
  Pose3 in_robot_;
  std::vector<float> ray_x_, ray_y_;
  int tiles_x_ = 0, tiles_y_ = 0;
  std::vector<TileBounds> tiles_;
};

}  // namespace pmesh::sim
