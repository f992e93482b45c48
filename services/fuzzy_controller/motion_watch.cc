#include "services/fuzzy_controller/motion_watch.h"

#include <algorithm>
#include <cmath>

namespace pmesh::fuzzy {

bool MotionWatch::update(const SonarSnapshot& sonar, const OdometrySnapshot& pose) {
  if (started_) {
    const double moved = std::hypot(pose.x_m - origin_.x_m, pose.y_m - origin_.y_m);
    const double turned = std::abs(std::remainder(pose.theta_rad - origin_.theta_rad, 2 * M_PI));
    still_ = moved < config_.still_m && turned < config_.still_rad;
  }
  if (!started_ || !still_) {
    // Moving (or the first pose): what was seen no longer holds. The watch begins again here.
    sonars_ = {};
    motions_ = 0;
    origin_ = pose;
    origin_ns_ = sonar.stamp_ns;
    still_ = !started_;
    started_ = true;
  }
  // Readings are still taken once each while moving, so that a watch begun later does not see an
  // old reading as new.
  for (const SonarRange& r : sonar.readings) {
    if (!fresh_reading(r, config_.max_reading_age_s) || !std::isfinite(r.range_m)) continue;
    if (!new_.take(r, sonar) || !still_ || !valid(r.index)) continue;
    // A reading fired before the robot stood was measured from somewhere else.
    if (fired_at_ns(r, sonar) < origin_ns_) continue;
    // Beyond watch_range_m all is alike: a far wall that echoes one time in two does not move.
    const double far = std::min(config_.watch_range_m, sonar.max_range_m);
    const double range = r.echo ? std::min(r.range_m, far) : far;
    Sonar& s = sonars_[r.index];
    const bool moved = s.readings > 0 && std::abs(range - s.range_m) >= config_.moved_m;
    s.background_m = s.readings == 0 ? range : std::max(s.background_m, range);
    s.range_m = range;
    ++s.readings;
    if (moved) {
      ++motions_;
      ++s.motions;
      for (Sonar& other : sonars_)
        other.since_motion = 0;
    } else {
      ++s.since_motion;
    }
  }
  return still_;
}

bool MotionWatch::occluded(int k) const {
  if (!valid(k) || sonars_[k].readings == 0) return false;
  return sonars_[k].range_m <= sonars_[k].background_m - config_.moved_m;
}

}  // namespace pmesh::fuzzy
