// RunMetrics: how well one avoidance run went, computed afterwards from what the run recorded
// (the trajectory: true pose, speed, clearance, collisions, trajectory_csv.h) and its world file.
// No DDS, no simulation: the benchmark's judge, unit-tested on hand-made trajectories.
//   collisions       static and moving, the simulator's contact episodes (a moving obstacle's
//                    count whoever hit whom)
//   clearance        the minimum over the run (moving obstacles included)
//   speed            mean = distance / time; p95 of the speed between samples; "clear" = the mean
//                    over the samples where the way is clear (nothing in the front region nearer
//                    than clear_front_m, nothing at all nearer than clear_clearance_m)
//   stuck            time inside windows of stuck_window_s in which the robot never got
//                    stuck_progress_m away from where the window began
//   visited          share of the reachable free area (FreeSpaceGrid from the start) that came
//                    within coverage_radius_m of the robot's centre (meaningful in open worlds)
//   doors            doorways (WorldSpec::doors) whose segment the robot's centre crossed, and
//                    among them those at least wide_door_m wide
//   goal             reached when the centre came within goal_radius_m; the time it first did
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim_ode/free_space_grid.h"
#include "sim_ode/trajectory_recorder.h"
#include "sim_ode/world_spec.h"

namespace pmesh::sim {

struct MetricsOptions {
  double stuck_window_s = 10;
  double stuck_progress_m = 0.2;
  double clear_front_m = 1.5;      // the way is clear: nothing static ahead this near ...
  double clear_clearance_m = 0.4;  // ... and nothing at all this near
  double coverage_radius_m = 0.5;
  double goal_radius_m = 0.3;
  double wide_door_m = 0.8;  // doors at least this wide are counted apart (the goal: all passed)
  GridOptions grid{0.1, 0.26};
};

struct RunMetrics {
  double duration_s = 0;
  uint32_t static_collisions = 0;
  uint32_t moving_collisions = 0;
  double min_clearance_m = 0;
  double mean_speed_mps = 0;
  double p95_speed_mps = 0;
  double clear_mean_speed_mps = -1;  // -1: no sample with the way clear
  double clear_time_s = 0;           // time with the way clear
  double distance_m = 0;
  double stuck_s = 0;
  double stuck_share = 0;
  double visited_share = 0;
  int doors = 0;         // in the world
  int doors_passed = 0;  // distinct doors crossed
  int door_crossings = 0;
  int wide_doors = 0;  // at least wide_door_m wide
  int wide_doors_passed = 0;
  bool has_goal = false;
  bool goal_reached = false;
  double time_to_goal_s = -1;  // -1: not reached
  double final_goal_distance_m = -1;
};

RunMetrics compute_run_metrics(const WorldSpec& world, const std::vector<TrajectorySample>& samples,
                               const MetricsOptions& options = {});

// One line of JSON with every field, names as in RunMetrics (without the unit suffixes' change).
std::string metrics_json(const RunMetrics& m);

}  // namespace pmesh::sim
