#include "services/sip_bridge/command_gate.h"

#include <cmath>
#include <cstdio>

namespace pmesh::sip_bridge {

CommandGate::CommandGate(CommandGateConfig config, const RobotParameters& params)
    : config_(config), params_(params) {}

void CommandGate::start(Clock::time_point now) {
  last_forwarded_ = now;
  timed_out_ = false;
  last_sent_ = Vel2{};
}

CommandDecision CommandGate::accept(const WheelRequest& request, Clock::time_point now,
                                    int64_t wall_now_ns) {
  CommandDecision d;
  const bool finite = std::isfinite(request.left_mps) && std::isfinite(request.right_mps);
  if (!finite || std::fabs(request.left_mps) > config_.absurd_mps ||
      std::fabs(request.right_mps) > config_.absurd_mps) {
    d.verdict = CommandDecision::Verdict::Rejected;
    char buf[160];
    std::snprintf(buf, sizeof buf, "wheel speeds left=%g right=%g m/s are %s (limit %g m/s)",
                  request.left_mps, request.right_mps, finite ? "absurd" : "not finite",
                  config_.absurd_mps);
    d.reason = buf;
    d.vel2 = Vel2{};
    last_sent_ = d.vel2;
    ++counters_.rejected;
    return d;
  }
  const int64_t age_ns = wall_now_ns - request.stamp_ns;
  const int64_t lifespan_ns = config_.lifespan.count();
  if (age_ns > lifespan_ns || age_ns < -lifespan_ns) {
    d.verdict = CommandDecision::Verdict::Stale;
    char buf[120];
    std::snprintf(buf, sizeof buf, "command stamped %.3f s %s is beyond its lifespan of %.3f s",
                  std::fabs(age_ns) * 1e-9, age_ns > 0 ? "ago" : "in the future",
                  lifespan_ns * 1e-9);
    d.reason = buf;
    ++counters_.stale;
    return d;
  }
  d.verdict = CommandDecision::Verdict::Forward;
  d.vel2 = pack_vel2(request.left_mps, request.right_mps, params_);
  if (d.vel2.clamped) ++counters_.clamped;
  ++counters_.forwarded;
  last_sent_ = d.vel2;
  last_forwarded_ = now;
  timed_out_ = false;
  return d;
}

bool CommandGate::watchdog_expired(Clock::time_point now) {
  if (timed_out_ || now - last_forwarded_ < config_.timeout) return false;
  timed_out_ = true;
  last_sent_ = Vel2{};
  ++counters_.timeouts;
  return true;
}

}  // namespace pmesh::sip_bridge
