// MotionWatch: whether anything round a standing robot moves. Between two readings of one
// transducer a static world changes only as the robot moves, and on a moving robot that change
// cannot be told from an obstacle's own motion by sonar alone (a box at a cone's edge comes into
// it as the robot drives by). A robot that stands still has no such doubt: a reading that differs
// from its transducer's last one by moved_m or more was something moving in the cone. And the
// farthest a transducer read while the robot stood is the static scene behind (a walker only ever
// comes nearer than the wall behind it), so a reading nearer than that is the mover itself:
// occluded(). While the robot moves, the watch forgets, and begins again when it stands.
// No DDS; CrossingGuard feeds it each step.
#pragma once

#include <array>
#include <cstdint>

#include "services/fuzzy_controller/goal_tracker.h"
#include "services/fuzzy_controller/new_firings.h"
#include "services/fuzzy_controller/sensor_snapshot.h"

namespace pmesh::fuzzy {

struct MotionWatchConfig {
  double still_m = 0.02;       // the robot moved less than this and
  double still_rad = 0.03;     // turned less than this since the watch began: it stands still
  double moved_m = 0.15;       // a reading this much off its transducer's last: something moved
  double watch_range_m = 3.0;  // readings are watched out to this far
  double max_reading_age_s = 1.0;
};

class MotionWatch {
 public:
  static constexpr int kSonars = 16;

  explicit MotionWatch(MotionWatchConfig config = {}) : config_(config) {}

  // The scan's new readings, from the robot at `pose` (any fixed frame). Returns whether the robot
  // stands still: within still_m and still_rad of where the watch began. A robot beyond them is
  // moving: the watch forgets what it saw and begins again from this pose.
  bool update(const SonarSnapshot& sonar, const OdometrySnapshot& pose);

  bool still() const { return still_; }
  // Readings of transducer k taken since the robot stood still (0 for a transducer it lacks).
  int readings(int k) const { return valid(k) ? sonars_[k].readings : 0; }
  // Readings that differed from the one before by moved_m or more, since the watch began: of
  // every transducer, or of transducer k.
  int motions() const { return motions_; }
  int motions(int k) const { return valid(k) ? sonars_[k].motions : 0; }
  // Readings of transducer k since the last motion anywhere (how long the scene has been still).
  int readings_since_motion(int k) const { return valid(k) ? sonars_[k].since_motion : 0; }
  // Transducer k's latest range now reads moved_m or more nearer than the farthest it read since
  // the robot stood still: something stands in its cone before the static scene.
  bool occluded(int k) const;
  double range_m(int k) const { return valid(k) ? sonars_[k].range_m : 0; }
  // The farthest transducer k read while the robot stood (its max range when it had no echo).
  double background_m(int k) const { return valid(k) ? sonars_[k].background_m : 0; }
  const MotionWatchConfig& config() const { return config_; }

 private:
  struct Sonar {
    int readings = 0;
    int since_motion = 0;
    int motions = 0;
    double range_m = 0;
    double background_m = 0;
  };
  static bool valid(int k) { return k >= 0 && k < kSonars; }

  MotionWatchConfig config_;
  NewFirings new_;
  bool started_ = false;
  bool still_ = false;
  OdometrySnapshot origin_;
  int64_t origin_ns_ = 0;  // the stamp of the scan the watch began at
  std::array<Sonar, kSonars> sonars_{};
  int motions_ = 0;
};

}  // namespace pmesh::fuzzy
