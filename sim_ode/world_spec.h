// WorldSpec: a simulated world described as plain data (what a world YAML file says): gravity,
// floor friction, walls, boxes and cylinders with names, where the robot starts and its stereo
// camera. No ODE here; World builds the bodies from it and TruthMonitor and the plotter read its
// 2D footprint. Generated worlds (world_generator.h) add a goal, moving obstacles and doorways.
#pragma once

#include <cstdint>
#include <optional>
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

struct Point2D {
  double x = 0, y = 0;  // metres, world frame
};

// An obstacle that moves (a person walking, a trolley pushed): a kinematic body that follows its
// path at a set speed, back and forth along it (or round it when `loop`), never pushed by the
// robot. Its footprint is a box (size_x, size_y, yaw fixed) or, with radius > 0, a cylinder.
struct MoverSpec {
  std::string name;
  double size_x = 0, size_y = 0;  // box footprint, metres (when radius is 0)
  double radius = 0;              // cylinder, metres
  double height = 1.7;
  double yaw = 0;             // radians, of the box footprint
  std::vector<Point2D> path;  // at least two points; it starts at the first
  double speed = 0.5;         // m/s along the path
  bool loop = false;          // false: back and forth; true: last point back to the first
  double start_delay_s = 0;   // stands still at the first point this long
};

// A doorway: the opening between two points, for the benchmark's "doors passed" count (the robot's
// centre crossing the segment). It is not a body: the walls around it are.
struct DoorSpec {
  std::string name;
  Point2D a, b;
};

struct WorldSpec {
  std::string name;
  std::string source;  // the file it came from ("" when built in code)
  double gravity[3] = {0, 0, -9.81};
  double floor_friction = 1.0;  // Coulomb mu along the wheels' rolling direction
  Pose2D start;
  std::vector<BoxSpec> boxes;  // walls first, then boxes, in file order
  std::vector<CylinderSpec> cylinders;
  StereoRigSpec camera;         // the `camera:` section, or its defaults
  std::optional<Point2D> goal;  // where a goal-seeking run should go; none: just avoid
  std::vector<MoverSpec> movers;
  std::vector<DoorSpec> doors;
  std::string kind;   // the generator's kind (corridor, room, ...) or "" for a drawn world
  uint64_t seed = 0;  // the generator's seed
};

}  // namespace pmesh::sim
