// Pioneer3at: the robot's rigid bodies in an ODE World: a chassis box covering the body's
// footprint and four 215 mm wheels on hinge joints, each driven by a velocity motor with a torque
// limit, left pair and right pair steered together (skid steer). It takes wheel surface-speed
// targets and reports the measured wheel speeds the odometry integrates, and the true pose.
#pragma once

#include <ode/ode.h>

#include <array>

#include "sim_ode/world.h"
#include "sim_ode/world_spec.h"

namespace pmesh::sim {

struct Pioneer3atParams {
  // Published P3-AT figures (services/arcos/README.md): body 508 x 497 x 277 mm, 215 mm wheels,
  // about 12 kg.
  double body_length = 0.508;
  double body_width = 0.497;
  double body_height = 0.277;
  double body_ground_clearance = 0.06;
  double wheel_radius = 0.1075;
  double wheel_base = 0.268;   // front to rear axle
  double wheel_track = 0.394;  // left to right wheel centres
  double chassis_mass = 10.0;
  double wheel_mass = 0.5;
  // Motor torque limit per wheel, N m: enough to accelerate and turn in place, too little to
  // spin the wheels against a wall (so pushing into one stalls, as on the real robot).
  double motor_max_torque = 2.5;
  double brake_torque = 0.2;  // motors disabled: the gearbox's drag
};

class Pioneer3at {
 public:
  Pioneer3at(World& world, const Pose2D& start, Pioneer3atParams params = {});

  // Wheel surface speed targets, m/s (positive drives forward). `powered` false leaves the wheels
  // to the gearbox drag only.
  void set_wheel_targets(double left_mps, double right_mps, bool powered);

  // Measured wheel surface speeds from the hinge rates, m/s (average of each side's pair).
  double left_wheel_speed() const;
  double right_wheel_speed() const;

  // Parks the robot (its bodies stop being integrated) or wakes it. The solver's motor rows never
  // hold a wheel perfectly still, so a robot told to stand would creep by a fraction of a
  // millimetre per second; a real P3-AT's motor controller holds position instead.
  void set_parked(bool parked);
  bool parked() const { return parked_; }

  Pose2D pose() const;           // true planar pose of the chassis
  double forward_speed() const;  // m/s along the chassis x axis
  void world_velocity(double& vx, double& vy) const;
  double yaw_rate() const;  // rad/s
  double tilt_cos() const;  // cos of the angle between chassis z and world z (1 = upright)

  dBodyID chassis() const { return chassis_; }
  const Pioneer3atParams& params() const { return params_; }

 private:
  Pioneer3atParams params_;
  dBodyID chassis_ = nullptr;
  std::array<dBodyID, 4> wheels_{};  // front-left, rear-left, front-right, rear-right
  std::array<dJointID, 4> hinges_{};
  bool parked_ = false;
};

}  // namespace pmesh::sim
