// InputFusion: turns a sonar scan and the latest stereo result into the engine's three inputs
// (left front, right front, front), recording which sensor fed each one.
//
// Fusion rules (README.md, "Input fusion"):
//   left_front  = min over the left group's sonars (default 0 and 1; y > 0 is left), fresh readings
//   only right_front = min over the right group's sonars (default 6 and 7) front       = the stereo
//   front distance when the stereo result is fresh (age <= its deadline),
//                 reports an obstacle (obstacle flag set, finite distance within
//                 [stereo_blind_zone_m, stereo_max_range_m]) and the forward sonars see nothing
//                 inside the camera's blind zone; otherwise min over the forward sonars (default
//                 2..5) whose echo can lie in the robot's path: the beam's cone at the measured
//                 range overlaps the band |y| <= front_path_half_width_m ahead of the robot.
//                 (In a 2 m corridor the +-30 degree sonars see the side walls at about 1.3 m;
//                 those echoes are beside the robot, not in front of it, and are left to the
//                 side inputs and the emergency stop. 0 turns the filter off: the plain minimum.)
//                 Fresh forward readings with no echo in the path mean the front is clear. Stereo
//                 that is stale, reports nothing in range, or whose obstacle may be hidden in its
//                 blind zone never feeds the front: the sonars do. A fresh stereo result that
//                 is "too near to measure" makes the front near: the smaller of the camera's
//                 blind zone and the forward sonars' minimum.
// A sonar reading counts when its age is at most max_reading_age_s; a reading without echo is the
// scan's max range. Every value is clamped to the universe [0, universe_max_m]. An input with no
// usable reading has source NONE (the safety policy then stops the robot).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "services/fuzzy_controller/sensor_snapshot.h"

namespace pmesh::fuzzy {

enum class Source { None, Sonar, Stereo };

const char* to_string(Source source);

struct FusionConfig {
  std::vector<int> left_sonars{0, 1};
  std::vector<int> right_sonars{6, 7};
  std::vector<int> front_sonars{2, 3, 4, 5};
  double max_reading_age_s = 1.0;        // older sonar readings are ignored
  double stereo_max_age_s = 0.5;         // StereoObstacle's deadline (2.5 periods of 200 ms)
  double stereo_blind_zone_m = 0.4;      // the camera cannot see obstacles nearer than this
  double stereo_max_range_m = 3.0;       // contours are reliable to about 3 m
  double front_path_half_width_m = 0.2;  // sonar front: see above (tuned in the corridor world)
  double universe_max_m = 3.0;           // the rule base's input range is [0, this]
};

struct FusedInput {
  double value_m = 0;
  Source source = Source::None;
};

struct FusedInputs {
  FusedInput left_front;
  FusedInput right_front;
  FusedInput front;
  uint64_t stereo_seq = 0;  // the stereo result used for front, 0 when none
  std::string note;         // why stereo was not used, when it was offered but not used
};

class InputFusion {
 public:
  explicit InputFusion(FusionConfig config = {});

  // `now_ns` is the time of the step, for the stereo result's age.
  FusedInputs fuse(const SonarSnapshot& sonar, const std::optional<StereoSnapshot>& stereo,
                   int64_t now_ns) const;

  const FusionConfig& config() const { return config_; }

 private:
  FusedInput sonar_min(const SonarSnapshot& sonar, const std::vector<int>& group,
                       bool path_only) const;
  bool echo_in_path(const SonarSnapshot& sonar, const SonarRange& r) const;
  double clamp(double v) const;

  FusionConfig config_;
};

}  // namespace pmesh::fuzzy
