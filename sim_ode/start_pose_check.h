// Where the robot may start: its footprint clear of every obstacle and wall, and its centre
// inside the rectangle spanned by the walls and obstacles when the world has walls (a world
// without walls is open).
// A start inside a box would have ODE push the robot out at an arbitrary speed, or leave it
// stuck, so it is refused before the simulation is built.
#pragma once

#include <string>

#include "sim_ode/world_spec.h"

namespace pmesh::sim {

// Empty when the robot (the P3-AT's 0.508 x 0.497 m body) may start at `pose` in `spec`; else
// why not, e.g. "the robot's footprint at (1.00, 0.00) overlaps obstacle 'box0'".
std::string start_pose_problem(const WorldSpec& spec, const Pose2D& pose);

}  // namespace pmesh::sim
