// World: the ODE rigid-body world built from a WorldSpec: gravity, the floor, and the static walls,
// boxes and cylinders, each geom tagged with what it is. It steps the physics with a fixed step,
// resolves contacts (wheels on the floor with direction-dependent friction, the robot's body
// against obstacles) and reports the body's contacts of the last step, and it ray-casts against
// the obstacles for the sonar model. Moving obstacles are kinematic bodies: they follow their
// paths whatever touches them, and the robot's body collides with them like with a wall.
#pragma once

#include <ode/ode.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim_ode/mover_path.h"
#include "sim_ode/ode_library.h"
#include "sim_ode/world_spec.h"

namespace pmesh::sim {

// What a geom is, for the contact callback; stored in the geom's user data.
struct GeomTag {
  enum class Kind { Floor, Obstacle, RobotBody, RobotWheel };
  Kind kind = Kind::Obstacle;
  int obstacle = -1;               // index into World::obstacle_names() for obstacles
  dBodyID forward_body = nullptr;  // wheels: the body whose x axis is the rolling direction
};

struct BodyContact {
  double x = 0, y = 0;  // world frame, metres
  int obstacle = -1;    // index into World::obstacle_names()
};

struct ContactParams {
  double wheel_mu_lateral_factor = 0.5;  // lateral friction = this x the floor's friction
  double soft_cfm = 1e-4;
  double soft_erp = 0.2;
  double body_mu = 0.4;  // the robot's body sliding along an obstacle
};

class World {
 public:
  explicit World(const WorldSpec& spec, ContactParams params = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  dWorldID world() const { return world_; }
  // The robot's geoms go in this space; tag each with tag_robot_geom().
  dSpaceID robot_space() const { return robot_space_; }
  void tag_robot_geom(dGeomID geom, GeomTag::Kind kind, dBodyID forward_body = nullptr);

  // One fixed physics step: collide, build contact joints, integrate. Moving obstacles are first
  // placed where their paths have them at `time_s` (the step's start).
  void step(double dt, double time_s = 0);

  // Moving obstacles (WorldSpec::movers): obstacle indices from first_mover() on, in file order.
  int first_mover() const { return first_mover_; }
  bool is_mover(int obstacle) const { return obstacle >= first_mover_; }
  const std::vector<MoverState>& mover_states() const { return mover_states_; }
  void place_movers(double time_s);

  // The robot body's contacts with obstacles during the last step (never the floor).
  const std::vector<BodyContact>& body_contacts() const { return body_contacts_; }

  // Distance along a horizontal or any ray to the nearest obstacle, or nullopt within max_range.
  std::optional<double> cast_ray(const double origin[3], const double direction[3],
                                 double max_range);

  const std::vector<std::string>& obstacle_names() const { return names_; }
  const WorldSpec& spec() const { return spec_; }

 private:
  static void near_callback(void* data, dGeomID a, dGeomID b);
  void handle_pair(dGeomID a, dGeomID b);
  static void ray_callback(void* data, dGeomID a, dGeomID b);

  OdeLibrary::Handle ode_;
  WorldSpec spec_;
  ContactParams params_;
  dWorldID world_ = nullptr;
  dSpaceID static_space_ = nullptr;
  dSpaceID robot_space_ = nullptr;
  dSpaceID mover_space_ = nullptr;
  std::vector<MoverPath> mover_paths_;
  std::vector<dBodyID> mover_bodies_;
  std::vector<MoverState> mover_states_;
  int first_mover_ = 0;
  dJointGroupID contacts_ = nullptr;
  dGeomID ray_ = nullptr;
  std::vector<std::unique_ptr<GeomTag>> tags_;
  std::vector<std::string> names_;
  std::vector<BodyContact> body_contacts_;
  double ray_best_ = 0;
};

}  // namespace pmesh::sim
