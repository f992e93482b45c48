// The simulated robot's true 3D pose (pitch and roll included) as the robot frame in the world:
// origin on the floor below the chassis' centre when the robot stands level, x forward, y left,
// z up. The camera rides on this frame.
#pragma once

#include "sim_ode/camera/pose3.h"
#include "sim_ode/pioneer3at.h"

namespace pmesh::sim {

Pose3 robot_frame_in_world(const Pioneer3at& robot);

}  // namespace pmesh::sim
