// BoundaryFollower: the goal-seeking mode's way out of dead ends (an extension; the published
// controller has no goal at all). A purely reactive goal seeker has two failure modes that the
// avoidance benchmark shows: it turns away from a wall that stands between it and the goal and is
// pulled straight back (a limit cycle in front of the wall, blind to the doorway a metre aside),
// and it circles between obstacles. The classic answer is a Bug algorithm (Lumelsky and Stepanov;
// the leave rule here is DistBug's, Kamon and Rivlin): when the way to the goal is blocked, follow
// the obstacle's boundary with it on one side until the goal can be headed for again.
//
// It works through the rule base's fourth input, never on the wheels: while following, the
// bearing it hands the rule base is not the goal's but a virtual one that keeps the wall on the
// followed side at about wall_distance_m: proportional to the side distance's error, turning
// towards the wall when it falls away (round a corner, into a doorway) and away when too near. The
// rule base's avoidance rows and the turn hold still decide near obstacles, so following cannot
// drive into anything the published rules avoid.
//
//   seeking -> following  the front is blocked with the goal ahead (the hit point), or no
//                         progress_m of progress towards the goal for stall_s (circling);
//                         the wall is kept on the side nearer the obstacle (the turn goes the
//                         other way); on a stall, each time the other side than the time before
//   following -> seeking  DistBug's rule: distance to goal minus the usable free space towards
//                         it (the nearest range within goal_cone_rad of the goal's bearing, less
//                         blocked_front_m) is below the hit point's distance by leave_margin_m,
//                         after min_follow_s at least; or after max_follow_s (a
//                         boundary that leads nowhere is given up; the next follow takes the
//                         other side)
// No DDS; the controller core feeds it each step.
#pragma once

#include <cstdint>
#include <string>

#include "services/fuzzy_controller/sensor_snapshot.h"

namespace pmesh::fuzzy {

struct BoundaryFollowConfig {
  bool on_hit = true;                // false: follow only after a stall, never at a hit point
  double blocked_front_m = 0.7;      // front nearer than this with the goal ahead: a hit point
  double goal_ahead_rad = 1.2;       // |bearing| within this counts as "ahead"
  double stall_s = 15.0;             // no progress for this long: follow (0 = never on a stall)
  double progress_m = 0.3;           // that much nearer the goal is progress
  double wall_distance_m = 0.6;      // the followed wall is kept about this far
  double wall_gain_rad_per_m = 2.0;  // virtual bearing per metre off that distance
  double towards_wall_rad = 0.9;     // the largest bearing back to a wall that fell away
  double away_from_wall_rad = 0.6;   // the largest bearing away from a wall too near
  double min_follow_s = 2.0;         // a follow lasts at least this long
  double leave_margin_m = 0.3;       // DistBug's step: leave when that much better than the hit
  double goal_cone_rad = 0.35;       // sonars within this of the goal's bearing measure free space
  double trusted_free_m = 2.0;       // free space beyond this is not counted (sonar misses)
  double max_follow_s = 40.0;        // a follow lasting longer is given up
};

struct BoundaryStep {
  double bearing_rad = 0;  // what the rule base gets as goal_bearing this step
  int wall_side = 0;       // following: +1 wall on the left, -1 on the right; 0 seeking
  std::string event;       // a transition at this step ("" none), for the decision's reason
};

class BoundaryFollower {
 public:
  explicit BoundaryFollower(BoundaryFollowConfig config) : config_(config) {}

  // One step: the goal's bearing and distance (from the odometry pose), the fused front
  // distance, the scan (side and goal-direction ranges) and the time.
  BoundaryStep step(double goal_bearing_rad, double goal_distance_m, double front_m,
                    const SonarSnapshot& sonar, double max_reading_age_s, int64_t now_ns);

  bool following() const { return wall_side_ != 0; }
  int follows() const { return follows_; }
  const BoundaryFollowConfig& config() const { return config_; }

  // Nearest fresh range among the sonars pointing within half_cone_rad of direction_rad
  // (robot frame, left positive); the sonars' maximum range when none echoes; 0 when no fresh
  // sonar points that way (unknown is not free).
  static double range_towards(const SonarSnapshot& sonar, double direction_rad,
                              double half_cone_rad, double max_reading_age_s);
  // The wall's perpendicular distance on a side (+1 left, -1 right): the ranges of the sonars
  // 30 to 150 degrees off the heading on that side, projected onto the side's normal.
  static double side_distance(const SonarSnapshot& sonar, int side, double max_reading_age_s);

 private:
  void start_follow(int side, double goal_distance_m, int64_t now_ns);
  double virtual_bearing(const SonarSnapshot& sonar, double max_reading_age_s) const;

  BoundaryFollowConfig config_;
  int wall_side_ = 0;
  double hit_distance_m_ = 0;
  int64_t follow_since_ns_ = 0;
  double best_distance_m_ = -1;  // seeking: the nearest to the goal since progress_since_ns_
  int64_t progress_since_ns_ = -1;
  int last_stall_side_ = +1;  // a stall follows the other side than the last stall did
  int follows_ = 0;
};

}  // namespace pmesh::fuzzy
