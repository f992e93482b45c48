#include "services/sip_bridge/bridge_core.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "services/arcos/command.h"

namespace pmesh::sip_bridge {

BridgeCore::BridgeCore(ByteLink& link, BridgeConfig config, BridgeSink& sink, LogFn log)
    : config_(config),
      sink_(sink),
      log_(std::move(log)),
      session_(link, config.session,
               Session::Listener{
                   .connected = [this](const arcos::RobotIdentity&,
                                       Clock::time_point now) { on_connected(now); },
                   .sip = [this](const arcos::StandardSip& sip,
                                 Clock::time_point now) { on_sip(sip, now); },
                   .link_lost = [this](const std::string&, Clock::time_point) { publish_state(); },
                   .log = [this](const std::string& line) { this->log(LogLevel::Info, line); },
               }),
      gate_(config.commands, config.robot),
      odometry_(config.robot),
      sonar_(config.robot) {
  state_.link = LinkStatus::Connecting;
  scan_.readings.resize(config.robot.sonars.size());
}

void BridgeCore::log(LogLevel level, const std::string& line) {
  if (log_) log_(level, line);
}

// True (and `last` moved to now) at most once a second: repeated bad commands give one line
// a second, not one per command.
bool BridgeCore::throttle(Clock::time_point& last, Clock::time_point now) {
  if (last != Clock::time_point{} && now - last < std::chrono::seconds(1)) return false;
  last = now;
  return true;
}

void BridgeCore::tick(Clock::time_point now, int64_t wall_ns) {
  if (shut_down_) return;
  wall_ns_ = wall_ns;
  if (last_state_publish_ == Clock::time_point{}) {
    gate_.start(now);
    last_state_publish_ = now;
  }
  session_.tick(now);
  if (gate_.watchdog_expired(now)) {
    log(LogLevel::Warn, "no fresh WheelCommand for " +
                            std::to_string(config_.commands.timeout.count() / 1000000) +
                            " ms: stopping the robot");
    send_vel2(Vel2{}, now);
  }
  // Link status changes are published at once; while the link is down RobotState goes out
  // periodically, since no SIP drives it.
  if (session_.link_status() != published_link_ ||
      (session_.link_status() != LinkStatus::Connected &&
       now - last_state_publish_ >= config_.idle_state_period)) {
    last_state_publish_ = now;
    publish_state();
  }
}

BridgeCore::Clock::time_point BridgeCore::next_deadline() const {
  if (shut_down_) return Clock::time_point::max();
  // Before the first tick, and after a link status change tick() has yet to publish: now.
  if (last_state_publish_ == Clock::time_point{} || session_.link_status() != published_link_) {
    return Clock::time_point{};
  }
  Clock::time_point next = session_.next_deadline();
  if (!gate_.timed_out()) next = std::min(next, gate_.deadline());
  if (session_.link_status() != LinkStatus::Connected)
    next = std::min(next, last_state_publish_ + config_.idle_state_period);
  return next;
}

void BridgeCore::command(const WheelRequest& request, Clock::time_point now, int64_t wall_ns) {
  if (shut_down_) return;
  wall_ns_ = wall_ns;
  const bool was_timed_out = gate_.timed_out();
  const CommandDecision d = gate_.accept(request, now, wall_ns);
  switch (d.verdict) {
    case CommandDecision::Verdict::Rejected:
      if (throttle(last_reject_log_, now)) {
        log(LogLevel::Warn, "rejected WheelCommand: " + d.reason + "; stopping the robot (" +
                                std::to_string(gate_.counters().rejected) + " rejected so far)");
      }
      break;
    case CommandDecision::Verdict::Stale:
      if (throttle(last_stale_log_, now)) {
        log(LogLevel::Warn, "ignored stale WheelCommand: " + d.reason + " (" +
                                std::to_string(gate_.counters().stale) + " so far)");
      }
      break;
    case CommandDecision::Verdict::Forward:
      if (d.vel2.clamped && throttle(last_clamp_log_, now)) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "WheelCommand %.3f %.3f m/s clamped to %.3f %.3f m/s (%llu clamped so far)",
                      request.left_mps, request.right_mps, d.vel2.left_mps, d.vel2.right_mps,
                      static_cast<unsigned long long>(gate_.counters().clamped));
        log(LogLevel::Warn, buf);
      }
      if (was_timed_out) log(LogLevel::Info, "fresh WheelCommands again: driving");
      break;
  }
  if (d.send()) send_vel2(d.vel2, now);
}

void BridgeCore::send_vel2(const Vel2& v, Clock::time_point now) {
  session_.send(arcos::command_payload(arcos::Cmd::Vel2, v.argument()), now);
}

void BridgeCore::on_connected(Clock::time_point now) {
  odometry_.reset();
  sonar_.reset(now);
}

void BridgeCore::on_sip(const arcos::StandardSip& sip, Clock::time_point now) {
  const RobotParameters& p = config_.robot;
  const Pose2 pose = odometry_.update(sip.x, sip.y, sip.heading);
  sonar_.update(sip.sonars, now);

  state_.x_m = pose.x_m;
  state_.y_m = pose.y_m;
  state_.theta_rad = pose.theta_rad;
  const double left = sip.left_vel * p.vel_conv_factor / 1000.0;
  const double right = sip.right_vel * p.vel_conv_factor / 1000.0;
  state_.v_left_mps = static_cast<float>(left);
  state_.v_right_mps = static_cast<float>(right);
  state_.v_mps = static_cast<float>((left + right) / 2);
  state_.omega_radps = sip.rot_vel
                           ? static_cast<float>(*sip.rot_vel * 0.1 * M_PI / 180.0)
                           : static_cast<float>((sip.right_vel - sip.left_vel) * p.vel_conv_factor /
                                                2.0 * p.diff_conv_factor);
  // The optional real-voltage field (tenths of a volt, 16 bits) is not capped at 25.5 V like
  // the byte; prefer it when the robot sends it.
  const double battery_tenths =
      sip.battery_x10 && *sip.battery_x10 > 0 ? *sip.battery_x10 : sip.battery;
  state_.battery_v = static_cast<float>(battery_tenths / 10.0);
  state_.stalled_left = (sip.stall_bumpers & 0x0001) != 0;
  state_.stalled_right = (sip.stall_bumpers & 0x0100) != 0;
  state_.motors_enabled = (sip.flags & 0x0001) != 0;
  state_.sonar_enabled = (sip.flags & 0x001E) != 0;

  SonarScanData& scan = scan_;
  scan.stamp_ns = wall_ns_;
  scan.min_range_m = static_cast<float>(p.sonar_min_range_m);
  scan.max_range_m = static_cast<float>(p.sonar_max_range_m);
  scan.beam_width_rad = static_cast<float>(p.sonar_beam_width_rad);
  const auto ring = sonar_.scan(now);
  scan.readings.resize(ring.size());
  for (std::size_t i = 0; i < ring.size(); ++i) {
    SonarReadingData& r = scan.readings[i];
    r.index = ring[i].index;
    r.range_m = static_cast<float>(ring[i].range_m);
    r.echo = ring[i].echo;
    r.age_s = static_cast<float>(ring[i].age_s);
    r.x_m = static_cast<float>(ring[i].pose.x_m);
    r.y_m = static_cast<float>(ring[i].pose.y_m);
    r.heading_rad = static_cast<float>(ring[i].pose.heading_rad);
  }
  sink_.publish_sonar(scan);
  last_state_publish_ = now;
  publish_state();
}

void BridgeCore::refresh_state() {
  const CommandCounters& c = gate_.counters();
  const SessionStats& s = session_.stats();
  state_.link = shut_down_ ? LinkStatus::Disconnected : session_.link_status();
  state_.command_timeout = gate_.timed_out();
  state_.commanded_left_mps = static_cast<float>(gate_.last_sent().left_mps);
  state_.commanded_right_mps = static_cast<float>(gate_.last_sent().right_mps);
  state_.commands_clamped = static_cast<uint32_t>(c.clamped);
  state_.commands_rejected = static_cast<uint32_t>(c.rejected);
  state_.bad_packets = static_cast<uint32_t>(session_.bad_packets());
  state_.sips_received = static_cast<uint32_t>(s.sips);
  state_.reconnects = static_cast<uint32_t>(s.reconnects);
  if (session_.link_status() != LinkStatus::Connected) {
    // Nothing measured: do not let a stale speed look like motion.
    state_.v_left_mps = state_.v_right_mps = state_.v_mps = state_.omega_radps = 0;
  }
}

void BridgeCore::publish_state() {
  refresh_state();
  published_link_ = shut_down_ ? LinkStatus::Disconnected : session_.link_status();
  RobotStateData out = state_;
  out.stamp_ns = wall_ns_;
  sink_.publish_state(out);
}

void BridgeCore::shutdown(Clock::time_point now, int64_t wall_ns) {
  if (shut_down_) return;
  wall_ns_ = wall_ns;
  if (session_.is_open()) {
    send_vel2(Vel2{}, now);
    log(LogLevel::Info, "shutting down: robot stopped, closing the session");
  }
  session_.close();
  shut_down_ = true;
  publish_state();
}

}  // namespace pmesh::sip_bridge
