#include "sim_ode/trajectory_recorder.h"

namespace pmesh::sim {

void TrajectoryRecorder::record(double time_s, const Pose2D& truth, const Pose2D& odometry_world,
                                const TruthExtras& extras, bool force) {
  if (!samples_.empty() && time_s <= samples_.back().time_s) return;
  if (!force && !samples_.empty() && time_s - samples_.back().time_s < period_s_) return;
  samples_.push_back({time_s, truth, odometry_world, extras});
}

}  // namespace pmesh::sim
