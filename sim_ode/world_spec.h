// WorldSpec: a simulated world described as plain data (what a world YAML file says): gravity,
// floor friction, walls, boxes and cylinders with names, where the robot starts and its stereo
// camera. No ODE here; World builds the bodies from it and TruthMonitor and the plotter read its
// 2D footprint.
#pragma once

#include <string>
#include <vector>

#include "sim_ode/stereo_rig_spec.h"

namespace pmesh::sim {

struct Pose2D {
  double x = 0;  // metres, world frame
  double y = 0;
  double theta = 0;  // radians, counter-clockwise from world x
};

// A static box: a wall or an obstacle. Walls are boxes too; the flag only changes how they are
// drawn and what the error messages call them.
struct BoxSpec {
  std::string name;
  double x = 0, y = 0;            // centre of the footprint, metres
  double size_x = 0, size_y = 0;  // footprint, metres, in the box's own frame
  double height = 0.5;            // metres, standing on the floor
  double yaw = 0;                 // radians
  bool is_wall = false;
};

struct CylinderSpec {
  std::string name;
  double x = 0, y = 0;
  double radius = 0;
  double height = 0.5;
};

struct WorldSpec {
  std::string name;
  std::string source;  // the file it came from ("" when built in code)
  double gravity[3] = {0, 0, -9.81};
  double floor_friction = 1.0;  // Coulomb mu along the wheels' rolling direction
  Pose2D start;
  std::vector<BoxSpec> boxes;  // walls first, then boxes, in file order
  std::vector<CylinderSpec> cylinders;
  StereoRigSpec camera;  // the `camera:` section, or its defaults
};

}  // namespace pmesh::sim
