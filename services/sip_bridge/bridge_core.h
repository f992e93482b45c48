// BridgeCore: everything sip-bridge does, without DDS. It runs the Session over a ByteLink, turns
// each SIP into a sonar scan and a robot state (SI units, the core's own types, bridge_types.h),
// passes WheelCommands through the CommandGate to the robot as VEL2, stops the robot when commands
// go stale, and on shutdown stops the robot and sends CLOSE. The DDS adapter (SipBridge) only moves
// samples between the mesh and this class.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "services/sip_bridge/bridge_types.h"
#include "services/sip_bridge/command_gate.h"
#include "services/sip_bridge/odometry.h"
#include "services/sip_bridge/robot_parameters.h"
#include "services/sip_bridge/session.h"
#include "services/sip_bridge/sonar_tracker.h"

namespace pmesh::sip_bridge {

struct BridgeConfig {
  RobotParameters robot;
  SessionConfig session;
  CommandGateConfig commands;
  // While the link is down, RobotState is republished this often (the link status changes are
  // published at once).
  std::chrono::milliseconds idle_state_period{500};
};

// Where the core's output goes: the adapter writes it to DDS, tests record it. The samples are
// valid only during the call.
class BridgeSink {
 public:
  virtual ~BridgeSink() = default;
  virtual void publish_sonar(const SonarScanData& scan) = 0;
  virtual void publish_state(const RobotStateData& state) = 0;
};

class BridgeCore {
 public:
  using Clock = std::chrono::steady_clock;
  enum class LogLevel { Info, Warn };
  using LogFn = std::function<void(LogLevel, const std::string&)>;

  BridgeCore(ByteLink& link, BridgeConfig config, BridgeSink& sink, LogFn log = {});

  // Runs the session (reads, timers, reconnects) and the command watchdog. `wall_ns` is the
  // mesh's clock (ns since the epoch), used for sample stamps and command ages.
  void tick(Clock::time_point now, int64_t wall_ns);

  // When tick() next has something to do on its own (a sync retry, PULSE, a silent link, the
  // command watchdog, the idle RobotState), bytes from the link and commands aside: the adapter
  // sleeps until then. Clock::time_point::max() when nothing is due (after shutdown).
  Clock::time_point next_deadline() const;

  // A WheelCommand from the mesh.
  void command(const WheelRequest& request, Clock::time_point now, int64_t wall_ns);

  // Stops the robot (VEL2 0 0), sends CLOSE, publishes a last RobotState (link disconnected).
  void shutdown(Clock::time_point now, int64_t wall_ns);

  const RobotStateData& state() const { return state_; }
  const Session& session() const { return session_; }
  const CommandGate& gate() const { return gate_; }
  int fd() const { return session_.fd(); }

 private:
  void on_connected(Clock::time_point now);
  void on_sip(const arcos::StandardSip& sip, Clock::time_point now);
  void send_vel2(const Vel2& v, Clock::time_point now);
  void refresh_state();
  void publish_state();
  void log(LogLevel level, const std::string& line);
  bool throttle(Clock::time_point& last, Clock::time_point now);

  BridgeConfig config_;
  BridgeSink& sink_;
  LogFn log_;
  Session session_;
  CommandGate gate_;
  Odometry odometry_;
  SonarTracker sonar_;
  RobotStateData state_{};
  SonarScanData scan_;   // reused for every SIP
  int64_t wall_ns_ = 0;  // the wall clock of the current tick
  LinkStatus published_link_ = LinkStatus::Disconnected;
  Clock::time_point last_state_publish_{};
  Clock::time_point last_reject_log_{}, last_stale_log_{}, last_clamp_log_{};
  bool shut_down_ = false;
};

}  // namespace pmesh::sip_bridge
