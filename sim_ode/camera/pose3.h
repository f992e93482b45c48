// Pose3: a rigid transform in 3D (rotation matrix and translation, doubles) taking points from
// a child frame into its parent: p_parent = R p_child + t. The camera model and the renderer
// chain robot, rig and camera frames with it.
#pragma once

#include <array>
#include <cmath>

namespace pmesh::sim {

using Vec3 = std::array<double, 3>;

struct Pose3 {
  std::array<double, 9> R = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major
  Vec3 t = {0, 0, 0};

  Vec3 rotate(const Vec3& v) const {
    return {R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
            R[6] * v[0] + R[7] * v[1] + R[8] * v[2]};
  }
  Vec3 apply(const Vec3& p) const {
    const Vec3 r = rotate(p);
    return {r[0] + t[0], r[1] + t[1], r[2] + t[2]};
  }
  Pose3 inverse() const {
    Pose3 out;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        out.R[i * 3 + j] = R[j * 3 + i];
    const Vec3 r = out.rotate(t);
    out.t = {-r[0], -r[1], -r[2]};
    return out;
  }
  // this * child: first `child`, then this.
  Pose3 operator*(const Pose3& child) const {
    Pose3 out;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        out.R[i * 3 + j] =
            R[i * 3] * child.R[j] + R[i * 3 + 1] * child.R[3 + j] + R[i * 3 + 2] * child.R[6 + j];
    out.t = apply(child.t);
    return out;
  }

  // Rotation by `angle` radians about a unit axis (Rodrigues).
  static Pose3 rotation(const Vec3& axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle), k = 1 - c;
    const double x = axis[0], y = axis[1], z = axis[2];
    Pose3 p;
    p.R = {c + x * x * k,     x * y * k - z * s, x * z * k + y * s,  //
           y * x * k + z * s, c + y * y * k,     y * z * k - x * s,  //
           z * x * k - y * s, z * y * k + x * s, c + z * z * k};
    return p;
  }
  static Pose3 translation(const Vec3& t) {
    Pose3 p;
    p.t = t;
    return p;
  }
};

}  // namespace pmesh::sim
