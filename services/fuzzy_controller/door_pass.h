// DoorPass: goal mode's optional way through a narrow doorway on the planned route (an extension,
// off unless asked for). The benchmark's doorways are 0.7-1.2 m wide and the P3-AT is 0.50 m: a
// door under 0.8 m leaves less than 0.15 m beside the body. The route follower steers for a
// waypoint 0.8 m on, so it meets such a door at whatever slant the route's bends give; the frame
// then lies in the strip ahead, the follower hands the wheels to the rule base, and the rules turn
// away from the door. Of the benchmark's 40 worlds whose roomiest way narrows under 0.8 m, the
// arms of 25 Dec 2026 reached 10-18; one of them (goal.ffC) reached 121 of the other 160.
//
// So when the route ahead passes a gap in the sonar map narrower than narrow_m (the narrowest line
// through a route point between obstacle cells that go on as walls beyond it; the wall's line is
// then fitted to the cells either side; the sonars must have seen free cells through it), and the
// robot is at least start_min_m before it and at most start_max_off_m off its axis, DoorPass drives
// the way a person pushing a trolley would:
//   1. to the point approach_m before the gap's middle on its axis (the wall's normal), turning
//      on the spot towards it first;
//   2. turns on the spot to face along the axis, and looks: both middle sonars (3 and 4) must
//      see through the opening. The map and the pose share a frame, so the door's place relative
//      to the robot is as good as the map's 0.1 m cells and the drift since the frames were
//      drawn. A middle sonar that sees the wall moves the door's middle shift_m the other way,
//      and the robot steps across to the new axis (at most max_shifts times);
//   3. drives through slowly, holding the axis by the pose and steering away from a frame the
//      diagonal sonars find near on one side, until its centre is beyond_m past the door's
//      middle.
// It gives the wheels back when something is in the way (an echo of the two middle sonars nearer
// than blocked_m: a robot on the axis does not see a door frame there; on the way to the axis,
// an echo in the body's path), when the core's emergency stop fires (abort), when a stage
// stalls, or when the pass takes too long; the door is then left alone for retry_s. The emergency
// stop and the turn clearance act on its output as on the follower's. No DDS; the controller core
// asks it each step, before the route follower.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "services/fuzzy_controller/drive_command.h"
#include "services/fuzzy_controller/echo_points.h"
#include "services/fuzzy_controller/goal_tracker.h"
#include "services/fuzzy_controller/route_planner.h"
#include "services/fuzzy_controller/sensor_snapshot.h"
#include "services/fuzzy_controller/sonar_map.h"

namespace pmesh::fuzzy {

struct DoorPassConfig {
  double narrow_m = 0.8;          // a gap narrower than this is passed squarely (the follower
                                  // passed 0.8 m and wider in 20-23 of 25 doorways worlds)
  double min_width_m = 0.6;       // narrower: no way for the 0.50 m body; in the benchmark's
                                  // maps, mostly a hole in a wall the sonars drew sparsely
  double look_ahead_m = 2.0;      // gaps this far along the route are looked for
  double search_m = 0.6;          // a gap's sides: obstacle cells this far from a route point
  double wall_m = 0.25;           // which go on along the line this long, in this share of its
  double wall_share = 0.5;        // cells: a wall's line (not a corner's two walls)
  double wall_spread_m = 0.07;    // the cells either side within this of one line: a doorway
  double seen_free_below = -0.3;  // beyond the gap, cells under this log-odds: seen through
  double approach_m = 0.7;        // the point before the door, on its axis
  double start_min_m = 0.45;      // nearer the door than this a pass does not begin (turns sweep)
  double start_max_off_m = 0.6;   // nor farther off its axis (the route is still on its way)
  double strip_margin_m = 0.03;   // driving to the axis: the path strip beside the body
  double half_length_m = 0.26;    // the body about its centre (508 x 497 mm)
  double half_width_m = 0.25;
  double sidestep_m = 0.15;      // a robot this near the axis, nearer than approach_m: step across
  double sonar_ahead_m = 0.245;  // the middle sonars before the centre
  double see_through_m = 0.2;    // squared up, a middle sonar reading this beyond the wall sees
                                 // through the opening
  double shift_m = 0.08;         // one that sees the wall moves the door's middle this far
  int max_shifts = 3;
  double beyond_m = 0.45;  // the pass ends with the centre this far past the door's middle
  double position_tolerance_m = 0.04;
  double align_rad = 0.06;
  double approach_mps = 0.2;
  double pass_mps = 0.15;
  double turn_mps = 0.15;      // wheel speed of the turns on the spot
  double axis_gain = 2.0;      // driving through: the heading back to the axis, rad per metre off
  double heading_gain = 0.2;   // per-wheel turn speed per radian off that heading
  double max_turn_mps = 0.05;  // the most correction while driving through
  double frame_near_m = 0.35;  // a diagonal sonar this near: steer away from that side,
  double frame_gain = 1.0;     // rad of heading per metre of difference between the sides
  double blocked_m = 0.35;     // an echo of sonars 3-4 this near, not the frames: blocked
  double stall_s = 3.0;        // no 3 cm of progress in this long: give up
  double max_s = 25.0;         // a whole pass at most this long
  double retry_s = 8.0;        // a door given up is left alone this long
  double max_reading_age_s = 1.0;       // the fusion's (the core sets it)
  std::vector<int> ahead_sonars{3, 4};  // the left one first
  std::vector<int> left_sonars{1, 2};   // the diagonal ones, for the frames
  std::vector<int> right_sonars{5, 6};
};

// A gap on the route: its middle, the unit normal of its wall pointing the route's way, and its
// width (map frame).
struct Doorway {
  RoutePoint middle;
  double axis_x = 1, axis_y = 0;
  double width_m = 0;
};

// The narrowest gap narrower than config.narrow_m (and not under min_width_m) along `route`
// from its point `from` up to config.look_ahead_m on, as the map's obstacle cells bound it.
std::optional<Doorway> find_doorway(const SonarMap& map, const std::vector<RoutePoint>& route,
                                    size_t from, const DoorPassConfig& config);

class DoorPass {
 public:
  enum class Stage { Idle, Approach, Align, Pass };

  explicit DoorPass(DoorPassConfig config = {}) : config_(config) {}

  // One step: the pose in the map's frame, the map and its route, the route's point nearest the
  // pose, the scan and its echoes where the map explains them (map_echo_points). nullopt: not
  // at a narrow door, the rest of the controller decides.
  std::optional<DriveCommand> step(const OdometrySnapshot& pose, const SonarMap& map,
                                   const std::vector<RoutePoint>& route, size_t nearest,
                                   const SonarSnapshot& sonar, const std::vector<EchoPoint>& echoes,
                                   int64_t now_ns);

  // Something the core saw ends a pass under way (the emergency stop fired: the door is not
  // where the map has it); the door is left alone for retry_s. Nothing when idle.
  void abort(const std::string& why, int64_t now_ns);

  Stage stage() const { return stage_; }
  const std::string& event() const { return event_; }  // what changed at the last step, or ""
  const DoorPassConfig& config() const { return config_; }

 private:
  struct InDoor {  // a pose's place along the door's axis and across it (left positive)
    double along_m = 0, across_m = 0, heading_rad = 0;
  };
  InDoor in_door(const OdometrySnapshot& pose) const;
  std::optional<DriveCommand> begin(const OdometrySnapshot& pose, const SonarMap& map,
                                    const std::vector<RoutePoint>& route, size_t nearest,
                                    const SonarSnapshot& sonar,
                                    const std::vector<EchoPoint>& echoes, int64_t now_ns);
  std::optional<DriveCommand> approach(const OdometrySnapshot& pose, const SonarSnapshot& sonar,
                                       const std::vector<EchoPoint>& echoes, int64_t now_ns);
  std::optional<DriveCommand> align(const OdometrySnapshot& pose, const SonarSnapshot& sonar,
                                    const std::vector<EchoPoint>& echoes, int64_t now_ns);
  std::optional<DriveCommand> confirm(const InDoor& r, const OdometrySnapshot& pose,
                                      const SonarSnapshot& sonar,
                                      const std::vector<EchoPoint>& echoes, int64_t now_ns);
  std::optional<DriveCommand> pass(const OdometrySnapshot& pose, const SonarSnapshot& sonar,
                                   int64_t now_ns);
  std::optional<DriveCommand> give_up(const std::string& why, int64_t now_ns);
  DriveCommand turn_towards(double error_rad, const char* why) const;
  bool blocked_ahead(const SonarSnapshot& sonar) const;
  // The nearest fresh echo of the group's transducers (infinity: none).
  double nearest(const SonarSnapshot& sonar, const std::vector<int>& group) const;
  // Progress towards the stage's end, for the stall check; restarted with each stage.
  void restart_progress();
  bool stalled(double progress_m, int64_t now_ns);

  DoorPassConfig config_;
  Stage stage_ = Stage::Idle;
  Doorway door_;
  double target_along_m_ = 0, target_across_m_ = 0;  // the approach's point, in the door's frame
  int64_t started_ns_ = 0;
  int shifts_ = 0;
  bool approach_turning_ = false;
  double best_progress_m_ = 0;
  int64_t progress_ns_ = 0;
  struct LeftAlone {
    RoutePoint middle;
    int64_t until_ns = 0;
  };
  std::vector<LeftAlone> left_alone_;  // doors passed or given up, not begun again for a while
  std::string event_;
};

}  // namespace pmesh::fuzzy
