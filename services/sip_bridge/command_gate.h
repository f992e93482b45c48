// CommandGate: decides what happens to each WheelCommand before it reaches the robot, and stops
// the robot when commands stop coming. A command is
//   rejected  when a speed is NaN, infinite or absurd (|v| > absurd_mps): the robot is stopped;
//   ignored   when it is stale: its stamp is older than the lifespan (or that far in the future,
//             a clock gone wrong), whatever DDS's own lifespan QoS let through;
//   forwarded otherwise, packed into VEL2 (clamped to the robot's limits and counted if needed).
// The watchdog: when no command was forwarded for `timeout` the gate asks once for a stop and
// reports command_timeout until the next forwarded command.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "services/sip_bridge/robot_parameters.h"
#include "services/sip_bridge/vel2.h"

namespace pmesh::sip_bridge {

struct CommandGateConfig {
  std::chrono::nanoseconds timeout = std::chrono::milliseconds(500);
  std::chrono::nanoseconds lifespan = std::chrono::milliseconds(500);
  double absurd_mps = 10.0;
};

struct WheelRequest {
  double left_mps = 0;
  double right_mps = 0;
  int64_t stamp_ns = 0;  // source time, ns since the epoch (CLOCK_REALTIME)
};

struct CommandDecision {
  enum class Verdict { Forward, Stale, Rejected } verdict = Verdict::Stale;
  // Forward: the command to send; Rejected: a stop (zeros) to send. Stale: nothing to send.
  Vel2 vel2;
  std::string reason;  // why it was rejected or ignored
  bool send() const { return verdict != Verdict::Stale; }
};

struct CommandCounters {
  uint64_t forwarded = 0;
  uint64_t clamped = 0;
  uint64_t rejected = 0;
  uint64_t stale = 0;
  uint64_t timeouts = 0;  // watchdog stops
};

class CommandGate {
 public:
  using Clock = std::chrono::steady_clock;

  CommandGate(CommandGateConfig config, const RobotParameters& params);

  // Starts (or restarts) the watchdog at `now`, as if a stop had just been forwarded.
  void start(Clock::time_point now);

  CommandDecision accept(const WheelRequest& request, Clock::time_point now, int64_t wall_now_ns);

  // True exactly once per episode when the watchdog expires: the caller sends a stop.
  bool watchdog_expired(Clock::time_point now);

  bool timed_out() const { return timed_out_; }
  const Vel2& last_sent() const { return last_sent_; }  // what the robot was last asked for
  const CommandCounters& counters() const { return counters_; }
  const CommandGateConfig& config() const { return config_; }

  // When the watchdog will next expire (for the caller's sleep), if it is armed.
  Clock::time_point deadline() const { return last_forwarded_ + config_.timeout; }

 private:
  CommandGateConfig config_;
  RobotParameters params_;
  Clock::time_point last_forwarded_{};
  bool timed_out_ = false;
  Vel2 last_sent_;
  CommandCounters counters_;
};

}  // namespace pmesh::sip_bridge
