#include "services/fuzzy_controller/give_way.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "services/fuzzy_controller/echo_points.h"
#include "services/fuzzy_controller/robot_frame.h"

namespace pmesh::fuzzy {
namespace {

const char* side_name(int side) {
  return side > 0 ? "left" : "right";
}

}  // namespace

std::optional<DriveCommand> GiveWay::step(const SonarSnapshot& sonar, const OdometrySnapshot& pose,
                                          const std::vector<int>& explained) {
  event_.clear();
  const std::optional<Oncoming> mover = oncoming(sonar, pose, explained);
  last_pose_ = pose;
  ++steps_;
  switch (phase_) {
    case Phase::Step:
      return step_aside(sonar, pose);
    case Phase::Wait:
      return wait(pose);
    case Phase::Idle:
      break;
  }
  if (cooling_) {
    if (std::hypot(pose.x_m - cooldown_from_.x_m, pose.y_m - cooldown_from_.y_m) <
        config_.cooldown_m)
      return std::nullopt;
    cooling_ = false;
  }
  if (!mover) return std::nullopt;
  return begin(sonar, pose, *mover);
}

std::optional<GiveWay::Oncoming> GiveWay::oncoming(const SonarSnapshot& sonar,
                                                   const OdometrySnapshot& pose,
                                                   const std::vector<int>& explained) {
  const GiveWayConfig& c = config_;
  // The robot's speed along its heading, to put each echo where the robot was when it came back
  // (a reading is up to a SIP cycle old when the scan first carries it).
  const double speed_mps = last_pose_ ? forward_speed_mps(*last_pose_, pose).value_or(0.0) : 0.0;
  const RobotFrame frame(pose);
  const double scan_s = static_cast<double>(sonar.stamp_ns) * 1e-9;
  struct Seen {
    double range_m, across_m;
    bool middle;
  };
  std::vector<Seen> seen;
  for (const SonarRange& r : sonar.readings) {
    if (r.index < 0 || r.index >= static_cast<int>(tracks_.size()) ||
        !in_group(c.watch_sonars, r.index) || !fresh_reading(r, c.max_reading_age_s))
      continue;
    Track& track = tracks_[static_cast<size_t>(r.index)];
    const double reading_s = scan_s - r.age_s;
    if (std::abs(reading_s - track.last_reading_s) > 0.005) {  // a new reading
      track.last_reading_s = reading_s;
      if (!fresh_echo(r, sonar, c.max_reading_age_s) || r.range_m > c.detect_m ||
          r.range_m < c.min_range_m) {
        track.sightings.clear();
        continue;
      }
      const EchoPoint e = on_axis(r, r.range_m);
      const FramePoint p = frame.to_odometry(e.x_m - speed_mps * r.age_s, e.y_m);
      track.sightings.push_back(
          {r.range_m, p.x_m, p.y_m, pose.theta_rad, in_group(explained, r.index)});
      if (track.sightings.size() > 3) track.sightings.erase(track.sightings.begin());
    }
    if (!approaching(track)) continue;
    const Sighting& last = track.sightings.back();
    seen.push_back(
        {last.range_m, frame.to_robot(last.x_m, last.y_m).y_m, in_group(c.middle_sonars, r.index)});
  }
  // One transducer's echo coming nearer twice running. Once is not enough: a post entering the
  // cones in front of the wall they saw moves every middle echo 0.3-0.6 m nearer in one reading.
  if (seen.empty()) return std::nullopt;
  // Across, the mover is put on the axis of the transducer that reads it nearest (of those within
  // 2 cm of that, their mean): a guess within the cone, which begin() trusts only for the outer
  // transducers.
  double nearest_m = INFINITY;
  for (const Seen& s : seen)
    nearest_m = std::min(nearest_m, s.range_m);
  Oncoming mover;
  mover.range_m = nearest_m;
  int n = 0;
  for (const Seen& s : seen) {
    if (s.range_m > nearest_m + 0.02) continue;
    mover.across_m += s.across_m;
    mover.placed = mover.placed || !s.middle;
    ++n;
  }
  mover.across_m /= n;
  return mover;
}

bool GiveWay::approaching(const Track& track) const {
  const GiveWayConfig& c = config_;
  const std::vector<Sighting>& s = track.sightings;
  if (s.size() < 3 || s[1].explained || s[2].explained) return false;
  if (std::abs(std::remainder(s.back().heading_rad - s.front().heading_rad, 2 * M_PI)) >
      c.steady_rad)
    return false;
  // Along and across the robot's heading at the latest reading.
  const double ux = std::cos(s.back().heading_rad), uy = std::sin(s.back().heading_rad);
  double approach[2];
  for (size_t k = 1; k < 3; ++k) {
    const double dx = s[k].x_m - s[k - 1].x_m, dy = s[k].y_m - s[k - 1].y_m;
    approach[k - 1] = -(ux * dx + uy * dy);
    const double across = -uy * dx + ux * dy;
    if (approach[k - 1] < c.approach_min_m || approach[k - 1] > c.approach_max_m ||
        std::abs(across) > c.drift_across_m)
      return false;
  }
  return std::abs(approach[1] - approach[0]) <= c.approach_spread_m;
}

double GiveWay::side_room_m(const SonarSnapshot& sonar, int side) const {
  const int k = side > 0 ? config_.left_side_sonar : config_.right_side_sonar;
  for (const SonarRange& r : sonar.readings) {
    if (r.index != k || !fresh_reading(r, config_.max_reading_age_s)) continue;
    // No echo: an open door or a room beside; as much room as any corridor needs.
    return std::abs(r.y_m) +
           (fresh_echo(r, sonar, config_.max_reading_age_s) ? r.range_m : config_.open_room_m);
  }
  return 0;  // no reading: no room known
}

bool GiveWay::blocked(const SonarSnapshot& sonar, int side) const {
  const std::vector<int>& that_side = side > 0 ? config_.left_out_sonars : config_.right_out_sonars;
  return nearest_echo_m(sonar, that_side, config_.max_reading_age_s) < config_.blocked_m;
}

std::optional<DriveCommand> GiveWay::begin(const SonarSnapshot& sonar, const OdometrySnapshot& pose,
                                           const Oncoming& mover) {
  const GiveWayConfig& c = config_;
  const double range_m = mover.range_m;
  // Near the middle, on no known side: reckon with it in the middle.
  const double mover_across_m = mover.placed ? mover.across_m : 0.0;
  // Already out of the mover's way: it passes beside the body.
  if (mover.placed &&
      std::abs(mover_across_m) - c.mover_radius_m - c.half_width_m >= c.pass_clearance_m)
    return std::nullopt;
  // Each side: how far the body can go towards its wall, and then how far the mover passes from
  // it (across, counted towards that side).
  int best_side = 0;
  double best_clearance = -INFINITY, best_shift = 0;
  // Right first: on a tie the robot keeps to the right, as people do.
  for (const int side : {-1, +1}) {
    const double shift =
        std::max(0.0, side_room_m(sonar, side) - c.wall_clearance_m - c.half_width_m);
    const double clearance = (shift - c.half_width_m) - (side * mover_across_m + c.mover_radius_m);
    if (clearance > best_clearance) {
      best_clearance = clearance;
      best_side = side;
      // Placed: no farther than the mover needs, and a little over (every metre across is a
      // metre back). Not placed: as far as the wall allows.
      const double needed =
          side * mover_across_m + c.mover_radius_m + c.half_width_m + c.pass_clearance_m;
      best_shift = mover.placed ? std::min(shift, std::max(0.0, needed + c.spare_step_m)) : shift;
    }
  }
  char where[48], what[192];
  if (mover.placed)
    std::snprintf(where, sizeof where, "%+.2f m across", mover_across_m);
  else
    std::snprintf(where, sizeof where, "near the middle");
  // Placed, the mover must pass pass_clearance_m off the body; near the middle, where it could be
  // a little to either side, the body need only clear the middle's mover.
  if (best_clearance < (mover.placed ? c.pass_clearance_m : 0.0)) {
    std::snprintf(what, sizeof what,
                  "give way: a mover comes this way %.1f m ahead, %s; no room beside it (%.2f m "
                  "at best)",
                  range_m, where, best_clearance);
    event_ = what;
    cooling_ = true;
    cooldown_from_ = pose;
    return std::nullopt;
  }
  anchor_ = pose;
  side_ = best_side;
  shift_m_ = best_shift;
  steps_ = 0;
  const double wait_s = std::min(
      c.max_wait_s, (range_m + 2 * c.half_length_m + 2 * c.mover_radius_m) / c.walker_mps + 1.0);
  stand_steps_ = static_cast<int>(std::lround(wait_s / c.scan_period_s));
  std::snprintf(what, sizeof what,
                "give way: a mover comes this way %.1f m ahead, %s; stepping %.2f m to the %s, "
                "then standing up to %.0f s",
                range_m, where, shift_m_, side_name(side_), wait_s);
  event_ = what;
  if (shift_m_ < c.min_step_m) {
    phase_ = Phase::Wait;
    return wait(pose);
  }
  phase_ = Phase::Step;
  facing_back_ = false;
  return step_aside(sonar, pose);
}

double GiveWay::across_m(const OdometrySnapshot& pose) const {
  return side_ * RobotFrame(anchor_).to_robot(pose.x_m, pose.y_m).y_m;
}

std::optional<DriveCommand> GiveWay::step_aside(const SonarSnapshot& sonar,
                                                const OdometrySnapshot& pose) {
  const GiveWayConfig& c = config_;
  const double to_way = std::remainder(anchor_.theta_rad - pose.theta_rad, 2 * M_PI);
  const bool too_long = steps_ * c.scan_period_s > c.max_step_s;
  if (!facing_back_ && blocked(sonar, side_)) {
    event_ += std::string(event_.empty() ? "" : "; ") + "give way: something near on the " +
              side_name(side_) + ": facing the way where it is";
    facing_back_ = true;
  }
  if (facing_back_ || across_m(pose) >= shift_m_ - 0.03 || too_long) {
    // At the side (or blocked, or out of time): face the way again, then stand.
    facing_back_ = true;
    if (std::abs(to_way) < 0.1) {
      phase_ = Phase::Wait;
      return wait(pose);
    }
    return turn_on_the_spot(to_way, c.turn_mps, 0.3, "give way: facing the way again");
  }
  const double out =
      std::remainder(anchor_.theta_rad + side_ * c.out_rad - pose.theta_rad, 2 * M_PI);
  char why[96];
  if (std::abs(out) > 0.35) {
    std::snprintf(why, sizeof why, "give way: turning out to the %s", side_name(side_));
    return turn_on_the_spot(out, c.turn_mps, 0.3, why);
  }
  std::snprintf(why, sizeof why, "give way: stepping to the %s (%.2f m to go)", side_name(side_),
                shift_m_ - across_m(pose));
  const double w = c.steer_gain * out;
  return DriveCommand{c.step_mps - w, c.step_mps + w, why};
}

std::optional<DriveCommand> GiveWay::wait(const OdometrySnapshot& pose) {
  if (steps_ >= stand_steps_) {
    phase_ = Phase::Idle;
    cooling_ = true;
    cooldown_from_ = pose;
    event_ = "give way: the mover has had time to pass; wheels handed back";
    return std::nullopt;
  }
  char why[96];
  std::snprintf(why, sizeof why, "give way: standing aside for the mover (%.0f s more)",
                (stand_steps_ - steps_) * config_.scan_period_s);
  return DriveCommand{0, 0, why};
}

}  // namespace pmesh::fuzzy
