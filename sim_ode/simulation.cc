#include "sim_ode/simulation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim_ode/front_distance_truth.h"

namespace pmesh::sim {
namespace {
// Pose-based truth (clearance, distance, the trajectory) is refreshed every 10 simulated ms.
constexpr std::chrono::nanoseconds kTruthPeriod = std::chrono::milliseconds(10);
}  // namespace

Simulation::Simulation(const WorldSpec& spec, SimConfig config)
    : config_(config),
      start_(config.start_pose.value_or(spec.start)),
      world_(spec, config.contact),
      robot_(world_, start_, config.robot),
      controller_(config.effective_track_m * 1000, config.limits),
      odometry_(config.effective_track_m * 1000),
      odometry_world_(config.effective_track_m * 1000, start_.x * 1000, start_.y * 1000,
                      start_.theta),
      gyro_([&]() -> std::optional<RateGyro> {
        if (!config.gyro) return std::nullopt;
        RateGyroConfig g = *config.gyro;
        g.seed = config.seed ^ 0x9e3779b97f4a7c15ULL;  // its own stream, not the sonar's
        return RateGyro(g);
      }()),
      odometry_origin_(start_),
      sonar_([&] {
        SonarConfig s = config.sonar;
        s.seed = config.seed;
        return s;
      }()),
      bumpers_(BumperGeometry{config.robot.body_length, config.robot.body_width}),
      truth_(spec, config.truth),
      trajectory_(config.trajectory_period_s),
      motors_enabled_(config.motors_enabled_at_start),
      truth_every_steps_(std::max<int64_t>(1, kTruthPeriod / config.step)) {
  // ODE's quick-step solver shuffles constraints with its global generator: seed it so the same
  // seed and commands give the same trajectory.
  dRandSetSeed(static_cast<unsigned long>(config.seed));
  truth_.on_pose(robot_.pose());
  trajectory_.record(0, robot_.pose(), start_,
                     {0, truth_.clearance(), 0, 0, front_distance_now(robot_.pose())});
}

void Simulation::step() {
  const double dt = std::chrono::duration<double>(config_.step).count();
  if (motors_enabled_) {
    // HEAD/DHEAD/MOVE steer through the velocity set points, from the odometry the SIPs report.
    const PositionSetPoints p = position_.update(odometry_pose(), controller_.limits());
    if (p.vel_mm_s) controller_.set_velocity(*p.vel_mm_s);
    if (p.rot_deg_s) controller_.set_rotational_velocity(*p.rot_deg_s);
    targets_ = controller_.tick(dt);
  }
  // Park a robot that stands still with nothing to do (see Pioneer3at::set_parked); wake it the
  // moment a wheel has a target again.
  const bool no_targets = targets_.left_mm_s == 0 && targets_.right_mm_s == 0;
  // A moving obstacle pushing a parked robot must move it: its contact wakes the robot as a
  // command does (a wall's does not: the robot would creep along it).
  const bool pushed =
      std::any_of(world_.body_contacts().begin(), world_.body_contacts().end(),
                  [&](const BodyContact& c) { return world_.is_mover(c.obstacle); });
  if (!no_targets || pushed) {
    at_rest_s_ = 0;
    robot_.set_parked(false);
  } else if (!robot_.parked()) {
    const bool still = std::abs(left_measured_) < 1 && std::abs(right_measured_) < 1 &&
                       std::abs(robot_.forward_speed()) < 0.002 &&
                       std::abs(robot_.yaw_rate()) < 0.005;
    at_rest_s_ = still ? at_rest_s_ + dt : 0;
    if (at_rest_s_ >= 0.2) robot_.set_parked(true);
  }
  robot_.set_wheel_targets(targets_.left_mm_s / 1000, targets_.right_mm_s / 1000, motors_enabled_);
  world_.step(dt, sim_seconds());
  ++steps_;
  const double now = sim_seconds();

  left_measured_ = robot_.left_wheel_speed() * 1000;
  right_measured_ = robot_.right_wheel_speed() * 1000;
  update_odometry(dt);
  left_stall_.update(motors_enabled_ ? targets_.left_mm_s : 0, left_measured_, now);
  right_stall_.update(motors_enabled_ ? targets_.right_mm_s : 0, right_measured_, now);

  truth_.on_contacts(now, world_.body_contacts(), world_.obstacle_names());
  const Pose2D pose = robot_.pose();
  bumpers_.on_contacts(world_.body_contacts(), pose);
  if (steps_ % truth_every_steps_ == 0) {
    truth_.set_mover_states(world_.mover_states());
    truth_.on_pose(pose);
    trajectory_.record(
        now, pose,
        {odometry_world_.x_mm() / 1000, odometry_world_.y_mm() / 1000, odometry_world_.theta_rad()},
        {robot_.forward_speed(), truth_.clearance(),
         truth_.collision_count() - truth_.moving_collision_count(),
         truth_.moving_collision_count(), front_distance_now(pose)});
  }
  sonar_.update(world_, pose, now);
}

void Simulation::update_odometry(double dt) {
  if (config_.true_odometry) {
    const Pose2D p = robot_.pose();
    const Pose2D& o = odometry_origin_;
    const double dx = p.x - o.x, dy = p.y - o.y, c = std::cos(o.theta), s = std::sin(o.theta);
    odometry_.follow((c * dx + s * dy) * 1000, (-s * dx + c * dy) * 1000, p.theta - o.theta);
    odometry_world_.follow(p.x * 1000, p.y * 1000, p.theta);
  } else if (gyro_) {
    // At rest the firmware holds the heading (it recalibrates the gyro's zero there) rather than
    // integrating the bias and noise of a robot that does not turn.
    const double rate = robot_.parked() ? 0.0 : gyro_->measure(robot_.yaw_rate(), dt);
    odometry_.integrate_with_gyro(left_measured_, right_measured_, rate, dt);
    odometry_world_.integrate_with_gyro(left_measured_, right_measured_, rate, dt);
  } else {
    odometry_.integrate(left_measured_, right_measured_, dt);
    odometry_world_.integrate(left_measured_, right_measured_, dt);
  }
}

void Simulation::record_final_sample() {
  const Pose2D pose = robot_.pose();
  truth_.set_mover_states(world_.mover_states());
  truth_.on_pose(pose);
  trajectory_.record(
      sim_seconds(), pose,
      {odometry_world_.x_mm() / 1000, odometry_world_.y_mm() / 1000, odometry_world_.theta_rad()},
      {robot_.forward_speed(), truth_.clearance(),
       truth_.collision_count() - truth_.moving_collision_count(), truth_.moving_collision_count(),
       front_distance_now(pose)},
      true);
}

void Simulation::run_for(double seconds) {
  const auto until = sim_time() + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                      std::chrono::duration<double>(seconds));
  while (sim_time() < until)
    step();
}

double Simulation::front_distance_now(const Pose2D& pose) const {
  const StereoRigSpec& cam = spec().camera;
  const auto d = true_front_distance(
      spec(), pose, {cam.front_min_forward, cam.front_max_range, cam.front_half_width});
  return d ? *d : -1;
}

TruthState Simulation::truth_state() const {
  TruthState t;
  t.time_s = sim_seconds();
  t.pose = robot_.pose();
  robot_.world_velocity(t.vx, t.vy);
  t.forward_speed = robot_.forward_speed();
  t.yaw_rate = robot_.yaw_rate();
  t.clearance = truth_.clearance();
  t.distance_travelled = truth_.distance_travelled();
  t.collisions = truth_.collision_count();
  t.in_contact = truth_.in_contact();
  const StereoRigSpec& cam = spec().camera;
  t.front_distance = true_front_distance(
      spec(), t.pose, {cam.front_min_forward, cam.front_max_range, cam.front_half_width});
  return t;
}

void Simulation::StallDetector::update(double target, double measured, double now_s) {
  // A motor that cannot get near its set point for half a second is stalled: pushing into
  // something, the wheels either stop or spin at what the floor's grip allows, far below target.
  const bool blocked =
      std::abs(target) > 50 && std::abs(target - measured) > 0.3 * std::abs(target);
  if (!blocked) {
    since_s = -1;
    stalled = false;
    return;
  }
  if (since_s < 0) since_s = now_s;
  stalled = now_s - since_s >= 0.5;
}

void Simulation::enable_motors(bool on) {
  if (!on) {
    position_.cancel();
    controller_.halt();
    targets_ = {};
  } else if (!motors_enabled_) {
    controller_.halt();  // a fresh enable starts from standstill set points
  }
  motors_enabled_ = on;
}

void Simulation::enable_sonar(bool on) {
  sonar_.set_enabled(on);
}
void Simulation::reset_odometry() {
  // A MOVE measures from where it began, in the old frame: it ends here, stopping. A heading goal
  // is a number in the odometry frame and stays one.
  if (position_.moving()) {
    position_.cancel_translation();
    controller_.set_velocity(0);
  }
  odometry_.reset();
  odometry_origin_ = robot_.pose();
}
void Simulation::set_velocity(double mm_s) {
  position_.cancel_translation();
  controller_.set_velocity(mm_s);
}
void Simulation::set_rotational_velocity(double deg_s) {
  position_.cancel_rotation();
  controller_.set_rotational_velocity(deg_s);
}
void Simulation::set_wheel_velocities(double l, double r) {
  position_.cancel();
  controller_.set_wheel_velocities(l, r);
}
void Simulation::set_heading(double deg) {
  position_.head(deg);
}
void Simulation::turn_by(double deg) {
  position_.turn_by(deg, odometry_pose());
}
void Simulation::move_distance(double mm) {
  position_.move(mm, odometry_pose());
}
OdometryPose Simulation::odometry_pose() const {
  return {odometry_.x_mm(), odometry_.y_mm(), odometry_.theta_rad()};
}
MotionSettings Simulation::motion_settings() const {
  const MotionLimits& l = controller_.limits();
  return {l.trans_vel_max, l.trans_accel, l.trans_decel,   l.rot_vel_max,
          l.rot_accel,     l.rot_decel,   l.trans_vel_top, l.rot_vel_top};
}
void Simulation::set_translational_accel(double mm_s2) {
  controller_.set_translational_accel(mm_s2);
}
void Simulation::set_max_velocity(double mm_s) {
  controller_.set_max_velocity(mm_s);
}
void Simulation::set_max_rotational_velocity(double deg_s) {
  controller_.set_max_rotational_velocity(deg_s);
}
void Simulation::set_rotational_accel(double deg_s2) {
  controller_.set_rotational_accel(deg_s2);
}
void Simulation::emergency_stop() {
  position_.cancel();
  controller_.halt();  // wheel targets zero at once; the motors brake as hard as they can
}
void Simulation::stop() {
  position_.cancel();
  controller_.stop();
}

RobotTelemetry Simulation::take_telemetry() {
  RobotTelemetry t;
  t.odom_x_mm = odometry_.x_mm();
  t.odom_y_mm = odometry_.y_mm();
  t.odom_theta_rad = odometry_.theta_rad();
  t.left_mm_s = left_measured_;
  t.right_mm_s = right_measured_;
  t.rot_vel_deg_s = (right_measured_ - left_measured_) / (config_.effective_track_m * 1000) *
                    180.0 / std::numbers::pi;
  t.battery_v = 12.8;
  t.left_stalled = left_stall_.stalled;
  t.right_stalled = right_stall_.stalled;
  t.motors_enabled = motors_enabled_;
  t.sonar_enabled = sonar_.enabled();
  t.moving = std::abs(left_measured_) > 5 || std::abs(right_measured_) > 5;
  t.heading_goal_rad = position_.heading_goal_rad();
  const BumperState bumped = bumpers_.take();
  t.front_bumpers = bumped.front;
  t.rear_bumpers = bumped.rear;
  for (const SonarReading& r : sonar_.take_readings()) {
    t.sonars_fired.push_back({static_cast<uint8_t>(r.index), r.range_m * 1000});
  }
  return t;
}

}  // namespace pmesh::sim
