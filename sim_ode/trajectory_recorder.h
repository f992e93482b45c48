// TrajectoryRecorder: the run's true path and odometry path, sampled sparsely in simulated time,
// for the top-down picture at exit. The odometry path is kept in the world frame: the robot's
// own odometry (which SETO may reset) aligned to the start pose, so the two paths share an origin.
#pragma once

#include <cstdint>
#include <vector>

#include "sim_ode/world_spec.h"

namespace pmesh::sim {

// What the truth said at a sample besides the pose (the benchmark's metrics read it).
struct TruthExtras {
  double forward_speed = 0;        // m/s
  double clearance = 0;            // metres, moving obstacles included
  uint32_t static_collisions = 0;  // so far
  uint32_t moving_collisions = 0;
  double front_distance = -1;  // the nearest static obstacle ahead (front_distance_truth); -1 none
};

struct TrajectorySample {
  double time_s = 0;
  Pose2D truth;
  Pose2D odometry;  // world frame, aligned to the start pose
  TruthExtras extras;
};

class TrajectoryRecorder {
 public:
  explicit TrajectoryRecorder(double period_s = 0.05) : period_s_(period_s) {}

  // Keeps the sample if `period_s` passed since the previous kept one, or if `force` (the run's
  // last instant: a run that ends at its goal must have the sample that reached it).
  void record(double time_s, const Pose2D& truth, const Pose2D& odometry_world,
              const TruthExtras& extras = {}, bool force = false);
  const std::vector<TrajectorySample>& samples() const { return samples_; }

 private:
  double period_s_;
  std::vector<TrajectorySample> samples_;
};

}  // namespace pmesh::sim
