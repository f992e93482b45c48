// PositionController: the microcontroller's position commands, HEAD (turn to an absolute heading
// of the odometry frame), DHEAD (turn by an angle) and MOVE (translate a distance, then stop). Each
// holds one axis: every tick it turns the remaining error, measured on the robot's own odometry
// (what the SIPs report), into a velocity set point for the VelocityController, on a profile
// that reaches zero speed at the goal: the speed limit (SETV/SETRV), then the largest speed from
// which the deceleration limit (SETA/SETRA) still stops in the remaining distance, then a linear
// approach for the last few degrees or millimetres, so the goal is met without overshoot. The
// latest command of an axis wins: the owner cancels an axis when a velocity command for it comes.
#pragma once

#include <optional>

#include "sim_ode/velocity_controller.h"

namespace pmesh::sim {

// The odometry pose the goals refer to (SIP units before the wire's wrap: mm, radians).
struct OdometryPose {
  double x_mm = 0;
  double y_mm = 0;
  double theta_rad = 0;
};

struct PositionTuning {
  // Fraction of the deceleration limit the profile plans with: the wheels and the odometry lag
  // the set point by a few physics steps, the margin absorbs that.
  double decel_margin = 0.7;
  double rot_gain = 3.0;          // 1/s: the linear approach near the heading goal, deg/s per deg
  double trans_gain = 3.0;        // 1/s: mm/s per mm near the distance goal
  double heading_band_deg = 0.2;  // within this the heading is held with zero rotation
  double distance_band_mm = 2.0;  // within this a MOVE is finished
};

// Velocity set points for the axes under position control; nullopt leaves an axis to VEL/RVEL.
struct PositionSetPoints {
  std::optional<double> vel_mm_s;
  std::optional<double> rot_deg_s;
};

class PositionController {
 public:
  explicit PositionController(PositionTuning tuning = {}) : tuning_(tuning) {}

  void head(double heading_deg);                      // HEAD: absolute, odometry frame
  void turn_by(double deg, const OdometryPose& now);  // DHEAD: from the current heading
  void move(double mm, const OdometryPose& now);      // MOVE: along the current heading
  void cancel_rotation() { heading_goal_.reset(); }
  void cancel_translation() { move_.reset(); }
  void cancel() {
    cancel_rotation();
    cancel_translation();
  }

  // The set points for this tick. A finished MOVE gives a last zero and frees its axis; a heading
  // goal is held (zero rotation inside its band) until cancelled, as the firmware does.
  PositionSetPoints update(const OdometryPose& now, const MotionLimits& limits);

  std::optional<double> heading_goal_rad() const { return heading_goal_; }
  bool moving() const { return move_.has_value(); }
  // What a MOVE still has to go, mm (signed, along its direction); 0 when none.
  double move_remaining_mm(const OdometryPose& now) const;

 private:
  struct Move {
    OdometryPose start;
    double distance_mm = 0;
  };
  // The profile: the speed toward the goal for `error` left to go (signed).
  double profile(double error, double vmax, double decel, double gain, double band) const;

  PositionTuning tuning_;
  std::optional<double> heading_goal_;  // radians, (-pi, pi]
  std::optional<Move> move_;
};

}  // namespace pmesh::sim
