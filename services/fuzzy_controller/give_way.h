// GiveWay: goal mode's optional answer to a person coming down the way towards the robot (an
// extension, off unless asked for; the published controller treats every echo as a wall). In
// the benchmark's offices a walker comes down the corridor at 0.5 m/s. The rule base and the
// route follower swerve late, and the walker touched the robot in nearly every such office. The
// shove moves the robot where its wheels do not feel it, so the odometry then puts the goal
// 0.3-2 m off and the goal is missed. With the simulator's true pose as the odometry, the same
// offices reached 49 goals of 50.
//
// So the guard follows each middle sonar's echo in the odometry frame. A static thing's echo stays
// put or slides away as the robot comes on: the nearest point of the cone moves forward with it.
// A mover's echo comes nearer. Two running intervals of one transducer at a walker's pace towards
// the robot (approach_min_m to approach_max_m a sonar cycle; more is a nearer thing entering the
// cone), alike, straight along the way and with the heading steady, say that someone is coming
// this way. A corridor's wall seen at a grazing angle fools that: a wobble of 0.03 rad slides the
// cone's edge 0.15 m along it. With a sonar map, an echo the map explains (a wall drawn there
// before) is therefore no mover. The robot then:
//   - steps aside, no nearer the wall than wall_clearance_m (the side sonars give the walls).
//     Seen by an outer transducer (2 or 5), the mover is on that side: the robot goes to the side
//     with more room beside it, as far as it needs and spare_step_m over. Seen nearest by the
//     middle ones (3 and 4), whose cones both cover the way's middle, it could be on either side:
//     the robot goes as far as it can to the side with more room (the right on a tie, as people
//     keep), which leaves the mover the most room whichever side it is on;
//   - faces the way again;
//   - stands until the mover has had time to pass (its distance at walker_mps, plus the two
//     bodies);
//   - hands the wheels back, and stays quiet until it has moved cooldown_m.
// When neither side leaves the mover room it does nothing, and the rest of the controller
// decides. No DDS; the core asks it each step, after the emergency stop, before the other
// behaviours.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "services/fuzzy_controller/drive_command.h"
#include "services/fuzzy_controller/goal_tracker.h"
#include "services/fuzzy_controller/sensor_snapshot.h"

namespace pmesh::fuzzy {

struct GiveWayConfig {
  std::vector<int> watch_sonars{2, 3, 4, 5};  // see the way ahead
  // Their cones both cover the middle of the way: an echo of these says only that the mover is
  // within about half a metre of the middle, not on which side.
  std::vector<int> middle_sonars{3, 4};
  double detect_m = 3.5;     // echoes this near the transducer are followed
  double min_range_m = 0.4;  // nearer, the emergency stop and the rule base answer
  // Between two readings of a transducer (a sonar cycle: 0.32 s on the robot's clock) the echo
  // comes this much nearer, beyond the robot's own travel: a walker's 0.5 m/s is 0.16 m. Counted
  // in readings, not in the stamps, so it holds in a simulation run faster than real time.
  double approach_min_m = 0.08;
  double approach_max_m = 0.4;      // more is a jump: a nearer thing entered the cone
  double approach_spread_m = 0.15;  // the two approaches differ by at most this
  double drift_across_m = 0.15;     // and the echo moves at most this far across in each
  double steady_rad = 0.05;         // the heading turned less than this over the three readings
  double mover_radius_m = 0.25;     // the mover, as the step aside assumes it
  double walker_mps = 0.5;          // and its pace, for how long to stand
  double scan_period_s = 0.1;  // a scan each SIP cycle: the guard counts steps as the robot's time
  double wall_clearance_m = 0.15;  // the step aside keeps the body this far from the wall
  double open_room_m = 1.5;        // a side sonar without an echo: this much room that way
  double pass_clearance_m = 0.1;   // the mover passes at least this far from the body, or no step
  double spare_step_m = 0.15;      // the step goes this much farther than the mover needs
  double min_step_m = 0.05;        // a shorter step is not worth the turns: stand
  double out_rad = 1.0;            // the step aside's heading off the way
  double step_mps = 0.3;
  double steer_gain = 0.3;  // wheel speed difference (m/s) a radian of heading error
  double turn_mps = 0.3;    // wheel speed of the turns on the spot
  double max_step_s = 6.0;  // stepping longer: face the way where it is
  double max_wait_s = 15.0;
  // The front ring's transducers that look out to each side, for blocked_m.
  std::vector<int> left_out_sonars{1, 2, 3};
  std::vector<int> right_out_sonars{4, 5, 6};
  double blocked_m = 0.2;      // an echo this near, stepping that way: face the way there
  double cooldown_m = 1.0;     // after giving way, quiet until the robot has moved this far
  double half_width_m = 0.25;  // the body about its centre (508 x 497 mm)
  double half_length_m = 0.26;
  int left_side_sonar = 0;
  int right_side_sonar = 7;
  double max_reading_age_s = 1.0;
};

class GiveWay {
 public:
  enum class Phase { Idle, Step, Wait };

  explicit GiveWay(GiveWayConfig config = {}) : config_(std::move(config)) {}

  // One step, once a scan: the scan and the odometry pose (any fixed frame). With a sonar map,
  // `explained` names the transducers whose echo the map explains (a wall drawn there already),
  // and those are not movers. nullopt: the guard does not act.
  std::optional<DriveCommand> step(const SonarSnapshot& sonar, const OdometrySnapshot& pose,
                                   const std::vector<int>& explained = {});

  Phase phase() const { return phase_; }
  // What changed at the last step ("" nothing): a mover seen coming, the wheels handed back.
  const std::string& event() const { return event_; }
  const GiveWayConfig& config() const { return config_; }

 private:
  struct Sighting {  // one reading of a watched sonar, its echo in the odometry frame
    double range_m = 0, x_m = 0, y_m = 0, heading_rad = 0;
    bool explained = false;  // the map has a wall there
  };
  struct Track {
    double last_reading_s = -1;
    std::vector<Sighting> sightings;  // the latest three, oldest first
  };
  struct Oncoming {
    double range_m = 0;   // the nearest echo of it
    double across_m = 0;  // robot frame, where the nearest transducers point
    bool placed = false;  // seen nearest by an outer transducer: on that side; else near the middle
  };
  // Follows each watched sonar's new reading; a mover coming this way, else nullopt.
  std::optional<Oncoming> oncoming(const SonarSnapshot& sonar, const OdometrySnapshot& pose,
                                   const std::vector<int>& explained);
  // The track's last three readings: its echo came nearer at a walker's pace twice running,
  // straight along the heading, with the heading steady.
  bool approaching(const Track& track) const;
  double side_room_m(const SonarSnapshot& sonar, int side) const;  // centre line to the wall
  bool blocked(const SonarSnapshot& sonar, int side) const;
  std::optional<DriveCommand> begin(const SonarSnapshot& sonar, const OdometrySnapshot& pose,
                                    const Oncoming& mover);
  std::optional<DriveCommand> step_aside(const SonarSnapshot& sonar, const OdometrySnapshot& pose);
  std::optional<DriveCommand> wait(const OdometrySnapshot& pose);
  double across_m(const OdometrySnapshot& pose) const;  // from the anchor, towards the side

  GiveWayConfig config_;
  std::string event_;
  Phase phase_ = Phase::Idle;
  std::array<Track, 16> tracks_{};
  std::optional<OdometrySnapshot> last_pose_;  // for the robot's speed
  bool cooling_ = false;
  OdometrySnapshot cooldown_from_;
  OdometrySnapshot anchor_;   // the pose where the mover was seen: the way is its heading
  int side_ = 0;              // +1 steps to the left, -1 to the right
  double shift_m_ = 0;        // how far across
  bool facing_back_ = false;  // the step is over: turning to face the way
  int steps_ = 0;             // scans since the mover was seen
  int stand_steps_ = 0;       // stand until then
};

}  // namespace pmesh::fuzzy
