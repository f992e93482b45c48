#include "sim_ode/camera/pinhole_camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pmesh::sim {

PinholeCamera::PinholeCamera(int width, int height, double fx, double fy, double cx, double cy,
                             std::array<double, 4> distortion, Pose3 in_robot)
    : width_(width),
      height_(height),
      fx_(fx),
      fy_(fy),
      cx_(cx),
      cy_(cy),
      distortion_(distortion),
      in_robot_(in_robot) {
  if (width <= 0 || height <= 0 || !(fx > 0) || !(fy > 0))
    throw std::invalid_argument("PinholeCamera: size and focal lengths must be positive");
  tiles_x_ = (width + kTile - 1) / kTile;
  tiles_y_ = (height + kTile - 1) / kTile;
  const int stride = ray_stride();
  ray_x_.resize(static_cast<std::size_t>(stride) * height);
  ray_y_.resize(static_cast<std::size_t>(stride) * height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < stride; ++u) {
      double x = 0, y = 0;
      undistort(std::min(u, width - 1), v, x, y);
      ray_x_[static_cast<std::size_t>(v) * stride + u] = static_cast<float>(x);
      ray_y_[static_cast<std::size_t>(v) * stride + u] = static_cast<float>(y);
    }
  }
  tiles_.resize(static_cast<std::size_t>(tiles_x_) * tiles_y_);
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      TileBounds b{1e30f, -1e30f, 1e30f, -1e30f};
      for (int v = ty * kTile; v < std::min(height, (ty + 1) * kTile); ++v) {
        for (int u = tx * kTile; u < std::min(width, (tx + 1) * kTile); ++u) {
          const std::size_t i = static_cast<std::size_t>(v) * stride + u;
          b.x0 = std::min(b.x0, ray_x_[i]);
          b.x1 = std::max(b.x1, ray_x_[i]);
          b.y0 = std::min(b.y0, ray_y_[i]);
          b.y1 = std::max(b.y1, ray_y_[i]);
        }
      }
      tiles_[static_cast<std::size_t>(ty) * tiles_x_ + tx] = b;
    }
  }
}

bool PinholeCamera::project(const Vec3& p, double& u, double& v) const {
  if (p[2] <= 1e-9) return false;
  const double x = p[0] / p[2], y = p[1] / p[2];
  const auto [k1, k2, p1, p2] = distortion_;
  const double r2 = x * x + y * y;
  const double radial = 1 + k1 * r2 + k2 * r2 * r2;
  const double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
  const double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
  u = fx_ * xd + cx_;
  v = fy_ * yd + cy_;
  return true;
}

void PinholeCamera::undistort(double u, double v, double& x, double& y) const {
  const auto [k1, k2, p1, p2] = distortion_;
  const double xd = (u - cx_) / fx_, yd = (v - cy_) / fy_;
  x = xd;
  y = yd;
  // Fixed-point iteration: for the mild distortion of these lenses it contracts by a factor of
  // ten or more per step; it stops when a step changes nothing.
  for (int i = 0; i < 30; ++i) {
    const double r2 = x * x + y * y;
    const double radial = 1 + k1 * r2 + k2 * r2 * r2;
    const double dx = 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
    const double dy = p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
    const double nx = (xd - dx) / radial, ny = (yd - dy) / radial;
    const bool converged = std::abs(nx - x) < 1e-15 && std::abs(ny - y) < 1e-15;
    x = nx;
    y = ny;
    if (converged) break;
  }
}

}  // namespace pmesh::sim
