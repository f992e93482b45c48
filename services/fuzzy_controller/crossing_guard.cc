#include "services/fuzzy_controller/crossing_guard.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "services/fuzzy_controller/robot_frame.h"

namespace pmesh::fuzzy {
namespace {

DriveCommand stand(std::string why) {
  return {0, 0, std::move(why)};
}

}  // namespace

CrossingGuard::CrossingGuard(CrossingGuardConfig config)
    : config_(std::move(config)), watch_(config_.watch) {}

CrossingGuard::Frame CrossingGuard::in_anchor(const OdometrySnapshot& pose) const {
  const double dx = pose.x_m - anchor_.x_m, dy = pose.y_m - anchor_.y_m;
  const double c = std::cos(anchor_.theta_rad), s = std::sin(anchor_.theta_rad);
  return {c * dx + s * dy, -s * dx + c * dy,
          std::remainder(pose.theta_rad - anchor_.theta_rad, 2 * M_PI)};
}

std::optional<DriveCommand> CrossingGuard::step(const SonarSnapshot& sonar,
                                                const OdometrySnapshot& pose,
                                                double way_bearing_rad, bool rear_clear,
                                                int64_t now_ns,
                                                const std::optional<std::vector<int>>& on_route) {
  if (last_pose_)
    if (const std::optional<double> v = forward_speed_mps(*last_pose_, pose)) speed_mps_ = *v;
  last_pose_ = pose;
  event_.clear();
  watch_.update(sonar, pose);
  switch (phase_) {
    case Phase::Idle:
      return idle(sonar, pose, way_bearing_rad, now_ns, on_route);
    case Phase::Look:
      return look(sonar, pose, rear_clear, now_ns);
    case Phase::Wait:
      return wait(sonar, pose, rear_clear, now_ns);
    case Phase::Sidestep:
      return sidestep(sonar, pose);
    case Phase::Cross:
      return cross(sonar, pose, now_ns);
  }
  return std::nullopt;
}

std::vector<EchoPoint> CrossingGuard::path_echoes(
    const SonarSnapshot& sonar, const std::optional<std::vector<int>>& only) const {
  const double half_path = config_.half_width_m + config_.path_margin_m;
  std::vector<EchoPoint> in_path;
  for (const EchoPoint& e : axis_echo_points(sonar, config_.watch.max_reading_age_s)) {
    if (!in_group(config_.middle_sonars, e.sonar) || (only && !in_group(*only, e.sonar))) continue;
    if (e.x_m > 0 && std::abs(e.y_m) <= half_path) in_path.push_back(e);
  }
  return in_path;
}

bool CrossingGuard::echo_in_path(const SonarSnapshot& sonar, double gap_m,
                                 const std::optional<std::vector<int>>& only) const {
  const std::vector<EchoPoint> in_path = path_echoes(sonar, only);
  return std::any_of(in_path.begin(), in_path.end(),
                     [&](const EchoPoint& e) { return e.x_m - config_.half_length_m <= gap_m; });
}

std::optional<DriveCommand> CrossingGuard::idle(const SonarSnapshot& sonar,
                                                const OdometrySnapshot& pose,
                                                double way_bearing_rad, int64_t now_ns,
                                                const std::optional<std::vector<int>>& on_route) {
  if (cooling_) {
    const double moved = std::hypot(pose.x_m - cooldown_from_.x_m, pose.y_m - cooldown_from_.y_m);
    const double turned =
        std::abs(std::remainder(pose.theta_rad - cooldown_from_.theta_rad, 2 * M_PI));
    if (moved < config_.cooldown_m && turned < config_.cooldown_rad) return std::nullopt;
    cooling_ = false;
  }
  // With a route, only an echo on it: the route keeps clear of what the map has drawn, so an echo
  // on it is something new there; a wall beside a bend is the rest of the controller's.
  if (speed_mps_ < config_.trigger_speed_mps ||
      !echo_in_path(sonar, config_.trigger_gap_m, on_route))
    return std::nullopt;
  phase_ = Phase::Look;
  // The way on lies along the route: the lane is crossed, and stepped aside from, along it.
  anchor_ = pose;
  anchor_.theta_rad = std::remainder(pose.theta_rad + way_bearing_rad, 2 * M_PI);
  look_since_ns_ = now_ns;
  lane_points_.clear();
  first_path_m_ = nearest_in_path_along(sonar, pose);
  in_band_readings_ = 0;
  reach_left_m_ = -INFINITY;
  reach_right_m_ = INFINITY;
  mover_side_ = 0;
  sidesteps_ = 0;
  aligning_ = false;
  event_ = "crossing guard: an echo in the path: looking whether it moves";
  return stand("crossing guard: an echo in the path: standing to see whether it moves");
}

std::optional<DriveCommand> CrossingGuard::back_to_idle(const OdometrySnapshot& pose,
                                                        const std::string& why) {
  phase_ = Phase::Idle;
  cooling_ = true;
  cooldown_from_ = pose;
  event_ = "crossing guard: " + why + ": the controller drives";
  return std::nullopt;
}

std::optional<DriveCommand> CrossingGuard::look(const SonarSnapshot& sonar,
                                                const OdometrySnapshot& pose, bool rear_clear,
                                                int64_t now_ns) {
  if (watch_.still()) collect_lane_points(sonar, pose);
  if (comes_this_way(sonar, pose)) return back_to_idle(pose, "the echo comes this way");
  bool moved = false;  // in front: what moves behind or beside is not in the way
  for (int k : config_.lane_sonars)
    moved = moved || watch_.motions(k) > 0;
  if (watch_.still() && moved) {
    phase_ = Phase::Wait;
    event_ = "crossing guard: something in front moves: waiting for it to cross";
    return wait(sonar, pose, rear_clear, now_ns);
  }
  bool looked = watch_.still();
  for (int k : config_.middle_sonars)
    looked = looked && watch_.readings(k) >= config_.look_readings;
  if (looked) return back_to_idle(pose, "nothing in front moved");
  if (static_cast<double>(now_ns - look_since_ns_) * 1e-9 > config_.max_look_s)
    return back_to_idle(pose, "could not stand still to look");
  return stand("crossing guard: an echo in the path: standing to see whether it moves");
}

std::vector<double> CrossingGuard::sightings(const SonarSnapshot& sonar,
                                             const OdometrySnapshot& pose, double lane) const {
  // A sonar says how far the mover is, not where in its 30-degree cone. But the mover walks its
  // lane: the point of the lane at that range, within the cone, is where it is.
  std::vector<double> across;
  const Frame robot = in_anchor(pose);
  const double c = std::cos(robot.heading_rad), sn = std::sin(robot.heading_rad);
  const double half_beam = drawn_half_beam_rad(sonar);
  for (const SonarRange& r : sonar.readings) {
    if (!in_group(config_.lane_sonars, r.index) || !watch_.occluded(r.index)) continue;
    const double range = watch_.range_m(r.index);
    const double a0 = robot.along_m + c * r.x_m - sn * r.y_m;
    const double c0 = robot.across_m + sn * r.x_m + c * r.y_m;
    const double heading = robot.heading_rad + r.heading_rad;
    const double ahead = lane - a0;
    double best_off = INFINITY, best = 0;
    if (std::abs(ahead) < range) {
      const double side = std::sqrt(range * range - ahead * ahead);
      for (const double d : {side, -side}) {
        const double off = std::abs(std::remainder(std::atan2(d, ahead) - heading, 2 * M_PI));
        if (off < best_off) best_off = off, best = c0 + d;
      }
    }
    // Not on the lane within the cone (nearer than the lane, or off it): on the axis.
    if (best_off > half_beam) best = c0 + range * std::sin(heading);
    across.push_back(best);
  }
  return across;
}

void CrossingGuard::collect_lane_points(const SonarSnapshot& sonar, const OdometrySnapshot& pose) {
  const RobotFrame frame(pose);
  for (const SonarRange& r : sonar.readings) {
    if (!in_group(config_.middle_sonars, r.index) || !watch_.occluded(r.index)) continue;
    const EchoPoint e = on_axis(r, watch_.range_m(r.index));
    if (e.x_m <= 0) continue;
    const FramePoint p = frame.to_odometry(e.x_m, e.y_m);
    lane_points_.push_back({p.x_m, p.y_m});
  }
  const size_t keep = static_cast<size_t>(std::max(1, config_.lane_points));
  if (lane_points_.size() > keep)
    lane_points_.erase(lane_points_.begin(),
                       lane_points_.begin() + static_cast<long>(lane_points_.size() - keep));
}

std::optional<double> CrossingGuard::nearest_in_path_along(const SonarSnapshot& sonar,
                                                           const OdometrySnapshot& pose) const {
  const Frame robot = in_anchor(pose);
  const double c = std::cos(robot.heading_rad), sn = std::sin(robot.heading_rad);
  std::optional<double> nearest;
  for (const EchoPoint& e : path_echoes(sonar)) {
    const double along = robot.along_m + c * e.x_m - sn * e.y_m;
    if (!nearest || along < *nearest) nearest = along;
  }
  return nearest;
}

bool CrossingGuard::comes_this_way(const SonarSnapshot& sonar, const OdometrySnapshot& pose) const {
  // Along the anchor's heading a wall stays where it is however the robot moves; an echo in the
  // path that comes nearer than where it was first seen is walking at the robot, not across its
  // way. Standing in its path is the worst answer: the rest of the controller takes over.
  const std::optional<double> now = nearest_in_path_along(sonar, pose);
  return now && first_path_m_ && *now < *first_path_m_ - config_.approach_m;
}

std::optional<double> CrossingGuard::lane_along_m() const {
  // The lane's near edge: the nearest of the mover's echoes, along the anchor's heading.
  std::optional<double> nearest;
  const double c = std::cos(anchor_.theta_rad), sn = std::sin(anchor_.theta_rad);
  for (const MapPoint& p : lane_points_) {
    const double along = c * (p.x_m - anchor_.x_m) + sn * (p.y_m - anchor_.y_m);
    if (!nearest || along < *nearest) nearest = along;
  }
  return nearest;
}

double CrossingGuard::side_room_m(const SonarSnapshot& sonar, int side) const {
  const int k = side > 0 ? config_.left_side_sonar : config_.right_side_sonar;
  for (const SonarRange& r : sonar.readings) {
    if (r.index != k) continue;
    const double range = watch_.readings(k) > 0 ? watch_.background_m(k) : sonar.max_range_m;
    return std::abs(r.y_m + range * std::sin(r.heading_rad));
  }
  return sonar.max_range_m;
}

std::optional<DriveCommand> CrossingGuard::wait(const SonarSnapshot& sonar,
                                                const OdometrySnapshot& pose, bool rear_clear,
                                                int64_t now_ns) {
  if (watch_.still()) collect_lane_points(sonar, pose);
  if (comes_this_way(sonar, pose)) return back_to_idle(pose, "the mover comes this way");
  const Frame robot = in_anchor(pose);
  const std::optional<double> lane = lane_along_m();
  // Out of the mover's lane: the front at least standoff_m before the nearest of its echoes.
  if (lane && *lane - robot.along_m - config_.half_length_m < config_.standoff_m) {
    if (rear_clear)
      return DriveCommand{-config_.reverse_mps, -config_.reverse_mps,
                          "crossing guard: the front is in a mover's lane: backing off"};
    return stand("crossing guard: the front is in a mover's lane, the rear not clear: standing");
  }
  // Face the way on, so that the middle sonars watch the lane the robot will cross.
  if (std::abs(robot.heading_rad) > config_.align_rad) {
    aligning_ = true;
    return turn_towards(-robot.heading_rad, "crossing guard: facing the way across the lane");
  }
  if (aligning_ && std::abs(robot.heading_rad) > config_.align_rad / 3)
    return turn_towards(-robot.heading_rad, "crossing guard: facing the way across the lane");
  aligning_ = false;
  if (!watch_.still()) return stand("crossing guard: coming to a stand to watch the mover");
  if (!lane) return stand("crossing guard: waiting for the mover to cross the path");
  // Where the mover is across the way, and how far out it has been seen to go.
  const double band = config_.half_width_m + config_.margin_m;
  double sum = 0;
  int seen = 0;
  bool outside = false;
  for (const double y : sightings(sonar, pose, *lane)) {
    sum += y - robot.across_m;
    ++seen;
    outside = outside || std::abs(y - robot.across_m) > band;
    reach_left_m_ = std::max(reach_left_m_, y);
    reach_right_m_ = std::min(reach_right_m_, y);
  }
  // A mover that never leaves the robot's band goes along the way (a trolley ahead, a person
  // coming down the corridor), not across it: nothing to wait for.
  if (outside)
    in_band_readings_ = 0;
  else if (seen > 0)
    ++in_band_readings_;
  if (in_band_readings_ >= config_.along_readings)
    return back_to_idle(pose, "the mover keeps to the way, not across it");
  // The mover passing the middle of the path, from one side to the other, is the moment to go:
  // by the time the robot's front reaches the lane the mover has left the band, and it does not
  // come back before it has been to its wall and back.
  if (seen > 0) {
    const double middle = sum / seen;
    const int side = middle > config_.pass_margin_m ? +1 : middle < -config_.pass_margin_m ? -1 : 0;
    if (side != 0 && side == -mover_side_) {
      mover_side_ = side;
      if (auto decided = on_pass(sonar, pose, side, now_ns)) return decided;
    }
    if (side != 0) mover_side_ = side;
  }
  int quiet = config_.quiet_readings;
  for (int k : config_.middle_sonars)
    quiet = std::min(quiet, watch_.readings_since_motion(k));
  if (quiet >= config_.quiet_readings) return back_to_idle(pose, "the mover stopped moving");
  return stand("crossing guard: waiting for the mover to cross the path");
}

double CrossingGuard::crossing_time_s(double distance_m) const {
  // From standing, at accel_mps2 up to cross_mps.
  const CrossingGuardConfig& c = config_;
  const double ramp_m = c.cross_mps * c.cross_mps / (2 * c.accel_mps2);
  if (distance_m <= ramp_m) return std::sqrt(2 * distance_m / c.accel_mps2);
  return c.cross_mps / c.accel_mps2 + (distance_m - ramp_m) / c.cross_mps;
}

std::optional<DriveCommand> CrossingGuard::on_pass(const SonarSnapshot& sonar,
                                                   const OdometrySnapshot& pose, int side,
                                                   int64_t now_ns) {
  const CrossingGuardConfig& c = config_;
  const Frame robot = in_anchor(pose);
  const double band = c.half_width_m + c.margin_m;
  // How far past the robot's band the mover goes on a side before it turns back: as far as it
  // has been seen to go, else to the wall the side sonar sees (less its size and a gap).
  auto beyond_m = [&](int s) {
    const double reach = s > 0 ? reach_left_m_ : reach_right_m_;
    const double seen = s * (reach - robot.across_m) - band;
    const double walls = side_room_m(sonar, s) - c.wall_gap_m - 2 * c.walker_radius_m - band;
    return std::max(0.0, std::isfinite(reach) && seen > 0 ? seen : walls);
  };
  // From the middle the mover leaves the band (its far edge past the band's), goes out and back.
  auto window_s = [&](int s) {
    return (band + c.walker_radius_m + 2 * beyond_m(s)) / c.walker_mps;
  };
  const double lane = lane_along_m().value_or(robot.along_m + c.half_length_m);
  const double gap = std::max(0.0, lane - robot.along_m - c.half_length_m);
  const double distance = gap + 2 * c.walker_radius_m + 2 * c.half_length_m + c.margin_m;
  const double need_s = crossing_time_s(distance) + c.spare_s;
  char why[160];
  if (window_s(side) >= need_s) {
    phase_ = Phase::Cross;
    cross_to_m_ = robot.along_m + distance;
    cross_best_m_ = robot.along_m;
    cross_progress_ns_ = now_ns;
    std::snprintf(
        why, sizeof why,
        "crossing guard: the mover passed to the %s (%.1f s off the path, %.1f s needed): "
        "crossing",
        side > 0 ? "left" : "right", window_s(side), need_s);
    event_ = why;
    return DriveCommand{c.cross_mps, c.cross_mps, why};
  }
  std::snprintf(why, sizeof why,
                "crossing guard: the mover passed to the %s (%.1f s off the path, %.1f s needed): "
                "waiting",
                side > 0 ? "left" : "right", window_s(side), need_s);
  event_ = why;
  if (sidesteps_ >= c.max_sidesteps) return std::nullopt;
  // Step towards the nearer wall, so that the far side leaves the mover long enough away.
  const int near_side = side_room_m(sonar, +1) < side_room_m(sonar, -1) ? +1 : -1;
  // As far as it takes, or as the wall lets (the next passes tell whether that was enough).
  const double possible = side_room_m(sonar, near_side) - c.half_width_m - c.wall_clearance_m;
  const double shift =
      std::min(possible, (need_s - window_s(-near_side)) * c.walker_mps / 2 + 0.05);
  if (shift < c.min_sidestep_m) return std::nullopt;
  phase_ = Phase::Sidestep;
  ++sidesteps_;
  sidestep_side_ = near_side;
  sidestep_stage_ = 0;
  sidestep_to_m_ = robot.across_m + near_side * shift;
  std::snprintf(why, sizeof why, "crossing guard: stepping %.2f m %s, for room to cross", shift,
                near_side > 0 ? "left" : "right");
  event_ = why;
  return sidestep(sonar, pose);
}

DriveCommand CrossingGuard::turn_towards(double heading_error_rad, const std::string& why) const {
  return turn_on_the_spot(heading_error_rad, config_.turn_mps, 0.25, why);
}

std::optional<DriveCommand> CrossingGuard::sidestep(const SonarSnapshot& sonar,
                                                    const OdometrySnapshot& pose) {
  const Frame robot = in_anchor(pose);
  const double out_heading = sidestep_side_ * M_PI / 2;
  if (sidestep_stage_ == 0) {
    const double error = std::remainder(out_heading - robot.heading_rad, 2 * M_PI);
    if (std::abs(error) > 0.1)
      return turn_towards(error, "crossing guard: stepping aside: turning out");
    sidestep_stage_ = 1;
  }
  if (sidestep_stage_ == 1) {
    const double left = sidestep_side_ * (sidestep_to_m_ - robot.across_m);
    if (left > 0.02 && !echo_in_path(sonar, config_.blocked_gap_m)) {
      const double error = std::remainder(out_heading - robot.heading_rad, 2 * M_PI);
      const double w = std::clamp(0.3 * error, -0.05, 0.05);
      return DriveCommand{config_.sidestep_mps - w, config_.sidestep_mps + w,
                          "crossing guard: stepping aside"};
    }
    sidestep_stage_ = 2;
  }
  const double error = std::remainder(-robot.heading_rad, 2 * M_PI);
  if (std::abs(error) > 0.05)
    return turn_towards(error, "crossing guard: stepping aside: turning back");
  phase_ = Phase::Wait;
  mover_side_ = 0;
  event_ = "crossing guard: stepped aside: waiting for the mover to cross";
  return stand("crossing guard: stepped aside; waiting for the mover to cross the path");
}

std::optional<DriveCommand> CrossingGuard::cross(const SonarSnapshot& sonar,
                                                 const OdometrySnapshot& pose, int64_t now_ns) {
  const Frame robot = in_anchor(pose);
  if (robot.along_m >= cross_to_m_) return back_to_idle(pose, "crossed the lane");
  // Something standing in the way across: the rest of the controller knows what to do with it.
  if (echo_in_path(sonar, config_.blocked_gap_m))
    return back_to_idle(pose, "the way across is blocked");
  if (robot.along_m > cross_best_m_ + 0.05) {
    cross_best_m_ = robot.along_m;
    cross_progress_ns_ = now_ns;
  } else if (static_cast<double>(now_ns - cross_progress_ns_) * 1e-9 > config_.stall_s) {
    return back_to_idle(pose, "the crossing stalled");
  }
  const double w = std::clamp(-0.5 * robot.heading_rad, -0.08, 0.08);
  return DriveCommand{config_.cross_mps - w, config_.cross_mps + w,
                      "crossing guard: crossing the mover's lane"};
}

}  // namespace pmesh::fuzzy
