// ArcSlipCorrection: the skid steer's sideways slide in arcs, put back into the odometry (goal
// mode's option, off unless asked for; the published controller uses no pose). The firmware
// reckons the pose as a differential drive would move: in an arc, its centre goes along its
// heading. A skid-steer P3-AT turns by dragging its wheels sideways, and the simulated one, in an
// arc, moves as if it turned about a point ahead_m ahead of its centre: each turn by dtheta
// carries the centre ahead_m * dtheta to the outside of the turn, which no encoder and no gyro
// sees. Turning on the spot (a radius under min_radius_m) it turns about its centre near enough,
// as reckoned (replays with a shift there too fitted worse). So each odometry step that turns
// along an arc is shifted sideways by that much, and the shifts add up from the first pose on.
// No DDS; the controller core applies it to every odometry pose before anything reads it.
#pragma once

#include <optional>

#include "services/fuzzy_controller/goal_tracker.h"

namespace pmesh::fuzzy {

struct ArcSlipConfig {
  double ahead_m = 0.09;      // the simulated P3-AT's, fitted to the benchmark's trajectories
  double min_radius_m = 0.1;  // a step turning tighter than this is a turn on the spot
};

class ArcSlipCorrection {
 public:
  explicit ArcSlipCorrection(ArcSlipConfig config = {}) : config_(config) {}

  // The pose with the slide of every arc since the first pose added.
  OdometrySnapshot apply(const OdometrySnapshot& raw);
  // The sum of the shifts so far, odometry frame (for the log).
  double shift_x_m() const { return shift_x_m_; }
  double shift_y_m() const { return shift_y_m_; }
  const ArcSlipConfig& config() const { return config_; }

 private:
  ArcSlipConfig config_;
  std::optional<OdometrySnapshot> last_raw_;
  double shift_x_m_ = 0, shift_y_m_ = 0;
};

}  // namespace pmesh::fuzzy
