#include "sim_ode/pioneer3at.h"

#include <cmath>

namespace pmesh::sim {
namespace {
constexpr bool kLeft[4] = {true, true, false, false};
}

Pioneer3at::Pioneer3at(World& world, const Pose2D& start, Pioneer3atParams params)
    : params_(params) {
  const Pioneer3atParams& p = params_;
  const double c = std::cos(start.theta), s = std::sin(start.theta);
  auto to_world = [&](double bx, double by, double& wx, double& wy) {
    wx = start.x + c * bx - s * by;
    wy = start.y + s * bx + c * by;
  };
  dMatrix3 rot;
  dRFromAxisAndAngle(rot, 0, 0, 1, start.theta);

  const double box_h = p.body_height - p.body_ground_clearance;
  const double box_z = p.body_ground_clearance + box_h / 2;
  chassis_ = dBodyCreate(world.world());
  dMass m;
  // The chassis' mass sits lower than its box (batteries at the bottom): a box half as tall.
  dMassSetBoxTotal(&m, p.chassis_mass, p.body_length, p.body_width - 0.2, box_h / 2);
  dBodySetMass(chassis_, &m);
  dBodySetPosition(chassis_, start.x, start.y, box_z);
  dBodySetRotation(chassis_, rot);
  dGeomID box = dCreateBox(world.robot_space(), p.body_length, p.body_width, box_h);
  dGeomSetBody(box, chassis_);
  world.tag_robot_geom(box, GeomTag::Kind::RobotBody);

  const double wx[4] = {p.wheel_base / 2, -p.wheel_base / 2, p.wheel_base / 2, -p.wheel_base / 2};
  const double wy[4] = {p.wheel_track / 2, p.wheel_track / 2, -p.wheel_track / 2,
                        -p.wheel_track / 2};
  for (int i = 0; i < 4; ++i) {
    double x = 0, y = 0;
    to_world(wx[i], wy[i], x, y);
    wheels_[i] = dBodyCreate(world.world());
    dMass wm;
    dMassSetSphereTotal(&wm, p.wheel_mass, p.wheel_radius);
    dBodySetMass(wheels_[i], &wm);
    dBodySetPosition(wheels_[i], x, y, p.wheel_radius);
    dBodySetRotation(wheels_[i], rot);
    // A sphere touches the floor at one point whatever the wheel's roll, which keeps the skid
    // steer contact stable; the geom collides with the floor only (World::handle_pair).
    dGeomID g = dCreateSphere(world.robot_space(), p.wheel_radius);
    dGeomSetBody(g, wheels_[i]);
    world.tag_robot_geom(g, GeomTag::Kind::RobotWheel, chassis_);

    hinges_[i] = dJointCreateHinge(world.world(), nullptr);
    dJointAttach(hinges_[i], wheels_[i], chassis_);
    dJointSetHingeAnchor(hinges_[i], x, y, p.wheel_radius);
    dJointSetHingeAxis(hinges_[i], -s, c, 0);  // the chassis' y axis
    dJointSetHingeParam(hinges_[i], dParamFMax, p.brake_torque);
    dJointSetHingeParam(hinges_[i], dParamVel, 0);
  }
}

void Pioneer3at::set_wheel_targets(double left_mps, double right_mps, bool powered) {
  for (int i = 0; i < 4; ++i) {
    const double v = powered ? (kLeft[i] ? left_mps : right_mps) : 0.0;
    // The wheel body is body1 and the hinge axis points left (+y): a positive rate about +y
    // rolls the wheel forward.
    dJointSetHingeParam(hinges_[i], dParamVel, v / params_.wheel_radius);
    dJointSetHingeParam(hinges_[i], dParamFMax,
                        powered ? params_.motor_max_torque : params_.brake_torque);
  }
}

void Pioneer3at::set_parked(bool parked) {
  if (parked == parked_) return;
  parked_ = parked;
  std::array<dBodyID, 5> bodies{chassis_, wheels_[0], wheels_[1], wheels_[2], wheels_[3]};
  for (dBodyID b : bodies) {
    if (parked) {
      dBodySetLinearVel(b, 0, 0, 0);
      dBodySetAngularVel(b, 0, 0, 0);
      dBodyDisable(b);
    } else {
      dBodyEnable(b);
    }
  }
}

double Pioneer3at::left_wheel_speed() const {
  return (dJointGetHingeAngleRate(hinges_[0]) + dJointGetHingeAngleRate(hinges_[1])) / 2 *
         params_.wheel_radius;
}

double Pioneer3at::right_wheel_speed() const {
  return (dJointGetHingeAngleRate(hinges_[2]) + dJointGetHingeAngleRate(hinges_[3])) / 2 *
         params_.wheel_radius;
}

Pose2D Pioneer3at::pose() const {
  const dReal* p = dBodyGetPosition(chassis_);
  const dReal* r = dBodyGetRotation(chassis_);
  return {p[0], p[1], std::atan2(r[4], r[0])};
}

double Pioneer3at::forward_speed() const {
  const dReal* v = dBodyGetLinearVel(chassis_);
  const dReal* r = dBodyGetRotation(chassis_);
  return v[0] * r[0] + v[1] * r[4] + v[2] * r[8];
}

void Pioneer3at::world_velocity(double& vx, double& vy) const {
  const dReal* v = dBodyGetLinearVel(chassis_);
  vx = v[0];
  vy = v[1];
}

double Pioneer3at::yaw_rate() const {
  return dBodyGetAngularVel(chassis_)[2];
}

double Pioneer3at::tilt_cos() const {
  return dBodyGetRotation(chassis_)[10];
}

}  // namespace pmesh::sim
