#include "sim_ode/camera/robot_body_pose.h"

namespace pmesh::sim {

Pose3 robot_frame_in_world(const Pioneer3at& robot) {
  const Pioneer3atParams& p = robot.params();
  // The chassis body's origin is its box's centre (Pioneer3at's constructor): this high above
  // the floor at rest.
  const double rest_z = p.body_ground_clearance + (p.body_height - p.body_ground_clearance) / 2;
  const dReal* pos = dBodyGetPosition(robot.chassis());
  const dReal* r = dBodyGetRotation(robot.chassis());  // 3x4, row-major
  Pose3 chassis;
  chassis.R = {r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10]};
  chassis.t = {pos[0], pos[1], pos[2]};
  return chassis * Pose3::translation({0, 0, -rest_z});
}

}  // namespace pmesh::sim
