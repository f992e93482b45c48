#include "sim_ode/world_validity.h"

#include <cmath>
#include <cstdio>

#include "sim_ode/mover_path.h"
#include "sim_ode/start_pose_check.h"

namespace pmesh::sim {

Validity WorldValidity::check(const WorldSpec& spec) const {
  Validity v;
  v.problem = start_pose_problem(spec, spec.start);
  if (!v.problem.empty()) return v;
  for (const MoverSpec& m : spec.movers) {
    const MoverState at = MoverPath(m).at(0);
    const double extent = m.radius > 0 ? m.radius : std::hypot(m.size_x, m.size_y) / 2;
    // The robot's half-diagonal (0.355 m) and a margin: the mover must not start on the robot.
    if (std::hypot(at.x - spec.start.x, at.y - spec.start.y) < extent + 0.6) {
      v.problem = "moving obstacle '" + m.name + "' starts on the robot's start pose";
      return v;
    }
  }
  if (!spec.goal) {
    v.ok = true;
    return v;
  }
  const FreeSpaceGrid grid(spec, options_);
  if (!grid.free_at(spec.goal->x, spec.goal->y)) {
    char text[96];
    std::snprintf(text, sizeof text, "the goal (%.2f, %.2f) is not free", spec.goal->x,
                  spec.goal->y);
    v.problem = text;
    return v;
  }
  const auto length = grid.route_length({spec.start.x, spec.start.y}, *spec.goal);
  if (!length) {
    char text[128];
    std::snprintf(text, sizeof text, "no route %.2f m wide or wider from the start to the goal",
                  2 * options_.inflation_m);
    v.problem = text;
    return v;
  }
  v.route_length_m = *length;
  v.ok = true;
  return v;
}

}  // namespace pmesh::sim
