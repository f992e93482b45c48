// CrossingGuard: goal mode's optional care for people crossing its path (an extension, off unless
// asked for; the published controller treats every echo as a wall). The benchmark's walker crosses
// a corridor at 0.5 m/s, to and fro between the walls. The rule base and the route follower slow
// for it while it is in front and drive on once it has passed, into its lane as it comes back: in
// 22 of 25 such corridors the robot was hit (mostly standing or creeping, its nose in the lane)
// and shoved into the walls after, and 24 of the 25 goals were missed.
//
// So when an echo appears in the path ahead while the robot drives (with a planned route, one on
// the route: a wall beside a bend is not), the guard stops it and looks (MotionWatch: a standing
// robot's sonars tell a mover from a wall). Nothing moved: the guard hands the wheels back and
// stays quiet until the robot has moved on. Something moved:
//   - the robot keeps out of the mover's lane: it backs off while its front is within standoff_m
//     of the nearest echo of the mover, and turns to face the way on (the route some metres on);
//   - each of the mover's echoes is laid on its lane within the sonar's cone, which says where
//     across the way it is; when it passes the middle of the path, the robot crosses behind it at
//     cross_mps if the mover stays off the robot's band long enough: out to as far as it has been
//     seen to go (or to the wall the side sonar sees) and back, at walker_mps, with spare_s over;
//   - if it would not, the robot first steps aside towards the nearer wall, which lengthens the
//     mover's absence on the far side; if even that cannot make room, it waits.
// It gives the wheels back when the mover stops moving (quiet_readings), keeps to the way (seen
// only within the robot's band for along_readings steps: a trolley ahead) or comes this way (its
// echo approach_m nearer than first seen: standing in an oncoming walker's path is the worst
// answer). No DDS; the controller core asks it each step, after the emergency stop, before the
// route follower and the rule base.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "services/fuzzy_controller/drive_command.h"
#include "services/fuzzy_controller/echo_points.h"
#include "services/fuzzy_controller/goal_tracker.h"
#include "services/fuzzy_controller/motion_watch.h"
#include "services/fuzzy_controller/sensor_snapshot.h"
#include "services/fuzzy_controller/sonar_map.h"

namespace pmesh::fuzzy {

struct CrossingGuardConfig {
  MotionWatchConfig watch;
  double trigger_gap_m = 1.0;      // an echo this near the front, in the path: stop and look
  double way_ahead_m = 2.0;        // the way on: the route this far ahead (the core reads it)
  double on_route_m = 0.3;         // an echo this near the route ahead lies on it (the core)
  double path_margin_m = 0.1;      // the path: the body's width and this much each side
  double trigger_speed_mps = 0.1;  // only while driving at least this fast
  int look_readings = 5;           // readings of each front sonar, standing, before deciding
  double max_look_s = 5.0;         // looking longer (the robot cannot stand still): give up
  double standoff_m = 0.3;         // back off while a mover's echo is nearer the front than this
  double walker_radius_m = 0.25;   // the mover, as the crossing time assumes it
  double walker_mps = 0.5;
  double wall_gap_m = 0.1;      // how near a wall the mover turns back
  double margin_m = 0.1;        // kept between the body and the mover when crossing
  double cross_mps = 0.6;       // the crossing's speed
  double blocked_gap_m = 0.2;   // an echo this near the front ends a crossing or a sidestep
  double stall_s = 2.0;         // a crossing that gains no 5 cm in this long has ended
  int lane_points = 60;         // the mover's latest echoes kept for its lane
  double approach_m = 0.45;     // the echo this much nearer than first seen: it comes this way
  int along_readings = 40;      // steps seeing the mover only in the band: it keeps to the way
  double accel_mps2 = 0.3;      // the P3-AT's (ARCOS's default 300 mm/s^2)
  double spare_s = 1.0;         // the crossing must fit in the mover's absence with this over
  double pass_margin_m = 0.05;  // the mover's echoes this far off the middle: on that side
  double sidestep_mps = 0.2;
  double wall_clearance_m = 0.2;  // a sidestep keeps the body this far from the wall
  double min_sidestep_m = 0.1;    // a shorter one is not worth the turns
  int max_sidesteps = 3;          // per look: the later ones as the mover is seen farther out
  double turn_mps = 0.2;          // wheel speed of the guard's turns in place
  double align_rad = 0.15;        // waiting, the robot turns to face the way on beyond this
  double reverse_mps = 0.1;       // backing off
  int quiet_readings = 30;        // a middle sonar's readings with no motion: the mover is gone
  double cooldown_m = 0.5;        // after a look or a crossing, quiet until moved this far
  double cooldown_rad = 0.6;      // or turned this far
  double half_length_m = 0.26;    // the body about its centre (508 x 497 mm)
  double half_width_m = 0.25;
  std::vector<int> middle_sonars{2, 3, 4, 5};      // see the path ahead
  std::vector<int> lane_sonars{1, 2, 3, 4, 5, 6};  // whose echoes place the mover on its lane
  int left_side_sonar = 0;                         // beside the robot, for the walls' distances
  int right_side_sonar = 7;
};

class CrossingGuard {
 public:
  enum class Phase { Idle, Look, Wait, Sidestep, Cross };

  explicit CrossingGuard(CrossingGuardConfig config = {});

  // One step: the scan, the odometry pose (any fixed frame), the bearing of the way on (the
  // route's waypoint, or the goal) and whether the rear is clear for backing off; with a planned
  // route, `on_route` names the transducers whose echo lies on it, and only those begin a look.
  // nullopt: the guard does not act, the rest of the controller decides.
  std::optional<DriveCommand> step(const SonarSnapshot& sonar, const OdometrySnapshot& pose,
                                   double way_bearing_rad, bool rear_clear, int64_t now_ns,
                                   const std::optional<std::vector<int>>& on_route = {});

  Phase phase() const { return phase_; }
  // What changed at the last step ("" nothing): a look begun, a mover seen, a crossing, the wheels
  // handed back. For the log.
  const std::string& event() const { return event_; }
  const CrossingGuardConfig& config() const { return config_; }

 private:
  struct Frame {  // a pose's place along and across the anchor's heading
    double along_m = 0, across_m = 0, heading_rad = 0;
  };
  Frame in_anchor(const OdometrySnapshot& pose) const;
  // The fresh echoes of the middle sonars (of the transducers `only` names, when given), on their
  // axes, ahead of the body's centre and within its path (robot frame).
  std::vector<EchoPoint> path_echoes(const SonarSnapshot& sonar,
                                     const std::optional<std::vector<int>>& only = {}) const;
  // A middle sonar's echo, on its axis, within the body's path and gap_m of the front (of the
  // transducers `only` names, when given).
  bool echo_in_path(const SonarSnapshot& sonar, double gap_m,
                    const std::optional<std::vector<int>>& only = {}) const;
  // The mover's echoes (occluded middle sonars, on their axes) kept in the odometry frame.
  void collect_lane_points(const SonarSnapshot& sonar, const OdometrySnapshot& pose);
  bool comes_this_way(const SonarSnapshot& sonar, const OdometrySnapshot& pose) const;
  // The nearest fresh middle echo in the body's path, along the anchor's heading.
  std::optional<double> nearest_in_path_along(const SonarSnapshot& sonar,
                                              const OdometrySnapshot& pose) const;
  // The lane's near edge along the anchor's heading; nullopt before any echo of the mover.
  std::optional<double> lane_along_m() const;
  double side_room_m(const SonarSnapshot& sonar, int side) const;  // centre line to the wall
  // Where the mover's echoes put it across the anchor's heading: each occluded lane sonar's
  // range laid on the lane (`lane` along the heading) within its cone.
  std::vector<double> sightings(const SonarSnapshot& sonar, const OdometrySnapshot& pose,
                                double lane) const;

  std::optional<DriveCommand> idle(const SonarSnapshot& sonar, const OdometrySnapshot& pose,
                                   double way_bearing_rad, int64_t now_ns,
                                   const std::optional<std::vector<int>>& on_route);
  std::optional<DriveCommand> look(const SonarSnapshot& sonar, const OdometrySnapshot& pose,
                                   bool rear_clear, int64_t now_ns);
  std::optional<DriveCommand> wait(const SonarSnapshot& sonar, const OdometrySnapshot& pose,
                                   bool rear_clear, int64_t now_ns);
  std::optional<DriveCommand> sidestep(const SonarSnapshot& sonar, const OdometrySnapshot& pose);
  std::optional<DriveCommand> cross(const SonarSnapshot& sonar, const OdometrySnapshot& pose,
                                    int64_t now_ns);
  // The mover has passed the path's middle towards `side`: cross, step aside, or wait on.
  std::optional<DriveCommand> on_pass(const SonarSnapshot& sonar, const OdometrySnapshot& pose,
                                      int side, int64_t now_ns);
  double crossing_time_s(double distance_m) const;
  std::optional<DriveCommand> back_to_idle(const OdometrySnapshot& pose, const std::string& why);
  DriveCommand turn_towards(double heading_error_rad, const std::string& why) const;

  CrossingGuardConfig config_;
  MotionWatch watch_;
  std::string event_;
  Phase phase_ = Phase::Idle;
  std::optional<OdometrySnapshot> last_pose_;
  double speed_mps_ = 0;  // along the odometry, between the last two poses
  bool cooling_ = false;
  OdometrySnapshot cooldown_from_;
  // Where the look began, turned to face the way on: the lane lies ahead along its heading.
  OdometrySnapshot anchor_;
  int64_t look_since_ns_ = 0;
  std::vector<MapPoint> lane_points_;   // the mover's echoes, odometry frame
  std::optional<double> first_path_m_;  // the echo in the path that began the look, along
  int in_band_readings_ = 0;            // steps the mover was seen only within the robot's band
  double reach_left_m_ = -INFINITY;     // the farthest the mover was seen each way, across
  double reach_right_m_ = INFINITY;
  int mover_side_ = 0;  // where the mover was last seen off the middle: +1 left, -1 right
  int sidesteps_ = 0;   // since the look began
  bool aligning_ = false;
  int sidestep_side_ = 0;     // +1 towards the left wall
  int sidestep_stage_ = 0;    // 0 turning out, 1 driving, 2 turning back
  double sidestep_to_m_ = 0;  // across the anchor's heading
  double cross_to_m_ = 0;     // along it
  double cross_best_m_ = 0;   // the crossing's progress so far, along it
  int64_t cross_progress_ns_ = 0;
};

}  // namespace pmesh::fuzzy
