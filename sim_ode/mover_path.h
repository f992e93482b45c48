// MoverPath: where a moving obstacle (MoverSpec) is at a simulated time: it waits start_delay_s at
// the first point, then walks its polyline at its speed, back and forth (or round, when it loops).
// Plain geometry; World moves the kinematic body to it every step.
#pragma once

#include "sim_ode/world_spec.h"

namespace pmesh::sim {

struct MoverState {
  double x = 0, y = 0;    // footprint centre, metres
  double vx = 0, vy = 0;  // m/s
};

class MoverPath {
 public:
  explicit MoverPath(const MoverSpec& spec);
  MoverState at(double time_s) const;
  double length() const { return length_; }

 private:
  MoverState along(double s, double direction) const;  // s in [0, length]

  MoverSpec spec_;
  double length_ = 0;
};

}  // namespace pmesh::sim
