// VelocityController: the microcontroller's motion control, in robot units. VEL and RVEL set the
// translational (mm/s) and rotational (deg/s) set points, VEL2 sets both through the two wheel
// speeds; every tick the actual velocities move toward their set points no faster than the
// acceleration limits and never beyond the speed limits, and come out as left/right wheel
// speed targets. The limits are the P3-AT's defaults and change with SETA/SETV/SETRA/SETRV.
#pragma once

namespace pmesh::sim {

struct MotionLimits {
  // ARIA's p3at.p leaves these to the robot's flash; the figures are the P3-AT's usual ones.
  double trans_vel_max = 700;   // mm/s, SETV changes it, up to trans_vel_top
  double trans_accel = 300;     // mm/s^2
  double trans_decel = 300;     // mm/s^2
  double rot_vel_max = 100;     // deg/s, SETRV, up to rot_vel_top
  double rot_accel = 100;       // deg/s^2
  double rot_decel = 100;       // deg/s^2
  double trans_vel_top = 1200;  // absolute maxima (p3at.p MaxVelocity, MaxRVelocity)
  double rot_vel_top = 300;
};

struct WheelTargets {
  double left_mm_s = 0;
  double right_mm_s = 0;
};

class VelocityController {
 public:
  // `effective_track_mm`: how far apart wheels would be on a differential robot turning like
  // this skid-steer one; converts rotation to a wheel speed difference.
  explicit VelocityController(double effective_track_mm, MotionLimits limits = {});

  void set_velocity(double mm_s);
  void set_rotational_velocity(double deg_s);
  void set_wheel_velocities(double left_mm_s, double right_mm_s);
  void set_translational_accel(double mm_s2);  // > 0 acceleration, < 0 deceleration
  void set_max_velocity(double mm_s);
  void set_max_rotational_velocity(double deg_s);
  void set_rotational_accel(double deg_s2);  // > 0 acceleration, < 0 deceleration
  void stop();                               // set points to zero; ramps down
  void halt();                               // everything to zero at once (motors disabled)

  // Advances the ramps by dt seconds and returns the wheel targets.
  WheelTargets tick(double dt);

  double velocity() const { return vel_; }             // mm/s, the ramped value
  double rotational_velocity() const { return rot_; }  // deg/s
  double velocity_setpoint() const { return vel_set_; }
  double rotational_setpoint() const { return rot_set_; }
  const MotionLimits& limits() const { return limits_; }

 private:
  double track_mm_;
  MotionLimits limits_;
  double vel_set_ = 0, rot_set_ = 0;
  double vel_ = 0, rot_ = 0;
};

}  // namespace pmesh::sim
