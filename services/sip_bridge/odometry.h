// Odometry: the robot's SIP pose (x and y as 15-bit counters that wrap, heading in 4096ths of a
// turn) made into a continuous pose in metres and radians. Each new reading moves the pose by the
// shortest wrapped difference from the last one, so the robot can drive past the counters'
// +-7.6 m range (32768 x 0.465 mm) without the pose jumping.
#pragma once

#include <cstdint>
#include <optional>

#include "services/sip_bridge/robot_parameters.h"

namespace pmesh::sip_bridge {

struct Pose2 {
  double x_m = 0;
  double y_m = 0;
  double theta_rad = 0;  // in (-pi, pi]
};

class Odometry {
 public:
  explicit Odometry(const RobotParameters& params) : params_(params) {}

  // Takes the raw SIP fields and returns the continuous pose.
  Pose2 update(uint16_t raw_x, uint16_t raw_y, int16_t raw_heading);

  // Forgets the previous reading (after a reconnect: the robot may have restarted its odometry).
  // The next reading starts from the robot's own value, read as a signed 15-bit number.
  void reset() { last_.reset(); }

  const Pose2& pose() const { return pose_; }

 private:
  struct Raw {
    uint16_t x, y;
  };
  RobotParameters params_;
  std::optional<Raw> last_;
  int64_t x_ticks_ = 0;
  int64_t y_ticks_ = 0;
  Pose2 pose_;
};

// The signed difference b - a of two 15-bit counter values, in [-16384, 16383].
int32_t wrapped_delta15(uint16_t a, uint16_t b);

// An angle in (-pi, pi].
double normalize_angle(double rad);

}  // namespace pmesh::sip_bridge
