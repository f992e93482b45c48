// The P3-AT's optional rate gyro, as ARCOS uses it when the robot's gyro type is 2 ("used by the
// microcontroller"): the firmware integrates the gyro's yaw rate into the SIP's heading instead of
// the wheels' difference, and advances x and y along that heading by the wheels' mean. A skid-steer
// robot's heading from its wheels is poor (it turns by skidding them, so their difference tells
// only roughly how far it turned, and a push the wheels do not feel turns it unseen); the gyro
// sees the body's turn however it comes about. It does not see the body sliding sideways.
//
// The model is a MEMS rate gyro after the firmware's calibration at rest: a residual constant
// bias, a scale-factor error, and white rate noise (angle random walk: the integrated heading's
// noise grows with the square root of time). Deterministic for its seed.
#pragma once

#include <cstdint>
#include <random>

namespace pmesh::sim {

struct RateGyroConfig {
  double bias_deg_s = 0.01;           // what is left after calibrating at rest (36 deg/h)
  double noise_deg_per_sqrt_s = 0.1;  // angle random walk, a datasheet figure of the class
  double scale_error = 0.003;         // the reading is (1 + this) times the true rate
  uint64_t seed = 1;
};

class RateGyro {
 public:
  explicit RateGyro(RateGyroConfig config);

  // The gyro's reading, rad/s, of a body turning at true_rate_rad_s, averaged over a step of dt s.
  double measure(double true_rate_rad_s, double dt);

  const RateGyroConfig& config() const { return config_; }

 private:
  RateGyroConfig config_;
  std::mt19937_64 random_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

}  // namespace pmesh::sim
