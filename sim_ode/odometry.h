// Odometry: dead reckoning from the two sides' measured wheel speeds, as the robot's
// microcontroller does from its encoders: whatever the wheels slip shows up as drift. Units are
// the SIP's (mm, radians); the 15-bit wrap of the SIP's x and y is the codec's business, not this.
#pragma once

namespace pmesh::sim {

class Odometry {
 public:
  // `effective_track_mm`: the differential-drive track this skid-steer robot turns like.
  explicit Odometry(double effective_track_mm, double x_mm = 0, double y_mm = 0,
                    double theta_rad = 0);

  void integrate(double left_mm_s, double right_mm_s, double dt);
  // With a gyro (rate_gyro.h): the heading turns by the gyro's rate, the wheels give the speed.
  void integrate_with_gyro(double left_mm_s, double right_mm_s, double gyro_rad_s, double dt);
  void reset(double x_mm = 0, double y_mm = 0, double theta_rad = 0);
  // Takes the pose as given and counts the way to it (the simulator's --true-odometry).
  void follow(double x_mm, double y_mm, double theta_rad);

  double x_mm() const { return x_; }
  double y_mm() const { return y_; }
  double theta_rad() const { return theta_; }       // wrapped to (-pi, pi]
  double distance_mm() const { return distance_; }  // path length since construction

 private:
  void advance(double v_mm_s, double w_rad_s, double dt);

  double track_mm_;
  double x_ = 0, y_ = 0, theta_ = 0;
  double distance_ = 0;
};

}  // namespace pmesh::sim
