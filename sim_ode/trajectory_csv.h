// The run's trajectory as a CSV file (pioneer-sim --trajectory-csv): one row per recorded sample,
// true pose, odometry pose (world frame), forward speed, clearance and the collisions so far, so
// that a run's metrics can be computed afterwards from the file and the world (run_metrics.h).
//   t_s,x_m,y_m,theta_rad,odom_x_m,odom_y_m,odom_theta_rad,speed_mps,clearance_m,
//   static_collisions,moving_collisions,front_distance_m (-1: no static obstacle in the front
//   region)
#pragma once

#include <string>
#include <vector>

#include "sim_ode/trajectory_recorder.h"

namespace pmesh::sim {

// Throws std::runtime_error naming the file when it cannot be written.
void write_trajectory_csv(const std::string& path, const std::vector<TrajectorySample>& samples);
// Throws std::runtime_error naming the file and line when a row is malformed.
std::vector<TrajectorySample> read_trajectory_csv(const std::string& path);

}  // namespace pmesh::sim
