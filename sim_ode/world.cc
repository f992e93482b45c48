#include "sim_ode/world.h"

#include <algorithm>
#include <cmath>

namespace pmesh::sim {
namespace {
constexpr int kMaxContacts = 8;

GeomTag* tag_of(dGeomID g) {
  return static_cast<GeomTag*>(dGeomGetData(g));
}
}  // namespace

World::World(const WorldSpec& spec, ContactParams params) : spec_(spec), params_(params) {
  world_ = dWorldCreate();
  dWorldSetGravity(world_, spec.gravity[0], spec.gravity[1], spec.gravity[2]);
  dWorldSetERP(world_, 0.2);
  dWorldSetCFM(world_, 1e-5);
  dWorldSetQuickStepNumIterations(world_, 20);
  // Sleeping bodies would make a parked robot ignore a new command for a step; keep it awake.
  dWorldSetAutoDisableFlag(world_, 0);
  static_space_ = dSimpleSpaceCreate(nullptr);
  robot_space_ = dSimpleSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);

  auto add = [&](dGeomID g, GeomTag::Kind kind, int obstacle) {
    tags_.push_back(std::make_unique<GeomTag>(GeomTag{kind, obstacle, nullptr}));
    dGeomSetData(g, tags_.back().get());
  };
  add(dCreatePlane(static_space_, 0, 0, 1, 0), GeomTag::Kind::Floor, -1);
  for (const BoxSpec& b : spec.boxes) {
    dGeomID g = dCreateBox(static_space_, b.size_x, b.size_y, b.height);
    dGeomSetPosition(g, b.x, b.y, b.height / 2);
    dMatrix3 r;
    dRFromAxisAndAngle(r, 0, 0, 1, b.yaw);
    dGeomSetRotation(g, r);
    names_.push_back(b.name);
    add(g, GeomTag::Kind::Obstacle, static_cast<int>(names_.size()) - 1);
  }
  for (const CylinderSpec& c : spec.cylinders) {
    dGeomID g = dCreateCylinder(static_space_, c.radius, c.height);  // ODE cylinders stand along z
    dGeomSetPosition(g, c.x, c.y, c.height / 2);
    names_.push_back(c.name);
    add(g, GeomTag::Kind::Obstacle, static_cast<int>(names_.size()) - 1);
  }
  first_mover_ = static_cast<int>(names_.size());
  mover_space_ = dSimpleSpaceCreate(nullptr);
  for (const MoverSpec& m : spec.movers) {
    dBodyID body = dBodyCreate(world_);
    dBodySetKinematic(body);
    dGeomID g = m.radius > 0 ? dCreateCylinder(mover_space_, m.radius, m.height)
                             : dCreateBox(mover_space_, m.size_x, m.size_y, m.height);
    dGeomSetBody(g, body);
    dMatrix3 r;
    dRFromAxisAndAngle(r, 0, 0, 1, m.radius > 0 ? 0 : m.yaw);
    dBodySetRotation(body, r);
    names_.push_back(m.name);
    add(g, GeomTag::Kind::Obstacle, static_cast<int>(names_.size()) - 1);
    mover_paths_.emplace_back(m);
    mover_bodies_.push_back(body);
    mover_states_.push_back({});
  }
  place_movers(0);
  ray_ = dCreateRay(nullptr, 1.0);
}

void World::place_movers(double time_s) {
  for (size_t i = 0; i < mover_paths_.size(); ++i) {
    const MoverState s = mover_paths_[i].at(time_s);
    mover_states_[i] = s;
    dBodySetPosition(mover_bodies_[i], s.x, s.y, spec_.movers[i].height / 2);
    dBodySetLinearVel(mover_bodies_[i], s.vx, s.vy, 0);
  }
}

World::~World() {
  dGeomDestroy(ray_);
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(robot_space_);  // destroys the robot's geoms with it (cleanup mode on)
  dSpaceDestroy(static_space_);
  dSpaceDestroy(mover_space_);
  dWorldDestroy(world_);
}

void World::tag_robot_geom(dGeomID geom, GeomTag::Kind kind, dBodyID forward_body) {
  tags_.push_back(std::make_unique<GeomTag>(GeomTag{kind, -1, forward_body}));
  dGeomSetData(geom, tags_.back().get());
}

void World::step(double dt, double time_s) {
  body_contacts_.clear();
  if (!mover_paths_.empty()) place_movers(time_s);
  dSpaceCollide2(reinterpret_cast<dGeomID>(robot_space_), reinterpret_cast<dGeomID>(static_space_),
                 this, &World::near_callback);
  if (!mover_paths_.empty())
    dSpaceCollide2(reinterpret_cast<dGeomID>(robot_space_), reinterpret_cast<dGeomID>(mover_space_),
                   this, &World::near_callback);
  dWorldQuickStep(world_, dt);
  dJointGroupEmpty(contacts_);
}

void World::near_callback(void* data, dGeomID a, dGeomID b) {
  static_cast<World*>(data)->handle_pair(a, b);
}

void World::handle_pair(dGeomID a, dGeomID b) {
  GeomTag* ta = tag_of(a);
  GeomTag* tb = tag_of(b);
  if (!ta || !tb) return;
  // Order the pair: robot geom first, world geom second.
  if (ta->kind == GeomTag::Kind::Floor || ta->kind == GeomTag::Kind::Obstacle) {
    std::swap(a, b);
    std::swap(ta, tb);
  }
  const bool wheel = ta->kind == GeomTag::Kind::RobotWheel;
  const bool floor = tb->kind == GeomTag::Kind::Floor;
  // Wheels touch only the floor: the body's box covers the whole footprint, wheels included.
  if (wheel && !floor) return;

  dContact contact[kMaxContacts];
  const int n = dCollide(a, b, kMaxContacts, &contact[0].geom, sizeof(dContact));
  if (n == 0) return;
  const dBodyID body = dGeomGetBody(a);
  for (int i = 0; i < n; ++i) {
    dSurfaceParameters& s = contact[i].surface;
    s.mode = dContactSoftCFM | dContactSoftERP | dContactApprox1;
    s.soft_cfm = params_.soft_cfm;
    s.soft_erp = params_.soft_erp;
    if (wheel) {
      // Skid steering needs the wheels to grip along their rolling direction and to slide
      // sideways when the robot turns: anisotropic friction, fdir1 = the chassis' forward axis
      // projected onto the contact plane.
      const dReal* rot = dBodyGetRotation(ta->forward_body);
      dVector3 fwd = {rot[0], rot[4], rot[8], 0};
      const dReal* nrm = contact[i].geom.normal;
      const dReal dot = fwd[0] * nrm[0] + fwd[1] * nrm[1] + fwd[2] * nrm[2];
      for (int k = 0; k < 3; ++k)
        fwd[k] -= dot * nrm[k];
      const dReal len = std::sqrt(fwd[0] * fwd[0] + fwd[1] * fwd[1] + fwd[2] * fwd[2]);
      if (len > 1e-6) {
        s.mode |= dContactMu2 | dContactFDir1;
        for (int k = 0; k < 3; ++k)
          contact[i].fdir1[k] = fwd[k] / len;
        s.mu = spec_.floor_friction;
        s.mu2 = spec_.floor_friction * params_.wheel_mu_lateral_factor;
      } else {
        s.mu = spec_.floor_friction;
      }
    } else {
      s.mu = floor ? spec_.floor_friction : params_.body_mu;
      if (!floor)
        body_contacts_.push_back({contact[i].geom.pos[0], contact[i].geom.pos[1], tb->obstacle});
    }
    dJointID j = dJointCreateContact(world_, contacts_, &contact[i]);
    dJointAttach(j, body, dGeomGetBody(b));
  }
}

std::optional<double> World::cast_ray(const double origin[3], const double direction[3],
                                      double max_range) {
  dGeomRaySetLength(ray_, max_range);
  dGeomRaySet(ray_, origin[0], origin[1], origin[2], direction[0], direction[1], direction[2]);
  ray_best_ = max_range + 1;
  dSpaceCollide2(ray_, reinterpret_cast<dGeomID>(static_space_), this, &World::ray_callback);
  if (!mover_paths_.empty())
    dSpaceCollide2(ray_, reinterpret_cast<dGeomID>(mover_space_), this, &World::ray_callback);
  if (ray_best_ > max_range) return std::nullopt;
  return ray_best_;
}

void World::ray_callback(void* data, dGeomID a, dGeomID b) {
  World* self = static_cast<World*>(data);
  dGeomID other = a == self->ray_ ? b : a;
  GeomTag* tag = tag_of(other);
  if (!tag || tag->kind != GeomTag::Kind::Obstacle) return;
  dContactGeom hits[4];
  const int n = dCollide(self->ray_, other, 4, hits, sizeof(dContactGeom));
  for (int i = 0; i < n; ++i)
    self->ray_best_ = std::min<double>(self->ray_best_, hits[i].depth);
}

}  // namespace pmesh::sim
