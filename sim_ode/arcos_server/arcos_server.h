// ArcosServer: the simulator's robot microcontroller, as an ARCOS server on TCP (default
// 127.0.0.1:8101, like MobileSim) and optionally on a pseudo-terminal (a serial robot). It runs
// on the simulator's clock: the simulation loop calls poll() with simulated time, and SIPs go out
// every 100 simulated ms, the watchdog counts simulated seconds. Non-blocking; never throws on
// what a client sends.
//
// Sessions: one TCP client at a time; a second one is accepted and closed at once (counted in
// refused_connections), so it sees end-of-file and can retry. Each link (the TCP client, the pty)
// has its own sync state: SYNC0, SYNC1, SYNC2 (answered with name, type, subtype), then OPEN
// starts SIPs, CLOSE stops them and the robot and wants a new sync. A TCP client that goes away
// stops the robot and ends its session. A pty peer that hangs up stops the robot too, but the
// session stays open, as a real robot's does when its serial cable is pulled: the next peer sees
// SIPs and must CLOSE and resync. Commands other than sync and OPEN/CLOSE act only while open.
//
// A quiet TCP client cannot hold the robot: one that sends no valid packet for idle_timeout
// before OPEN, or no command (PULSE counts) for open_idle_timeout after it, is dropped (the
// robot stopped, the event logged and counted in idle_drops), so the next client can connect.
// These two run on the wall clock, not the simulated one: they judge a network peer, which
// talks in wall time whatever the simulation speed (the bridge pulses every wall second).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "services/arcos/p3at.h"
#include "sim_ode/robot_port.h"

namespace pmesh::sim {

struct ArcosServerConfig {
  std::string bind_address = "127.0.0.1";
  uint16_t port = 8101;  // 0: pick a free port (tests); see ArcosServer::port()
  std::string pty_link;  // non-empty: also serve on a pty, symlinked at this path
  std::string robot_name = "pioneer-sim";
  std::string robot_type = "Pioneer";
  std::string robot_subtype = "p3at";
  std::string serial_number = "SIM";  // in the CONFIG reply; ARIA takes "SIM" for a simulator
  std::chrono::nanoseconds sip_period = std::chrono::milliseconds(100);
  std::chrono::nanoseconds watchdog = std::chrono::seconds(2);
  // TCP session timeouts on the wall clock (0: never): before OPEN, no valid packet; after OPEN,
  // no command, for this long.
  std::chrono::nanoseconds idle_timeout = std::chrono::seconds(5);
  std::chrono::nanoseconds open_idle_timeout = std::chrono::seconds(2);  // the watchdog time
  std::function<std::chrono::nanoseconds()> wall_clock;    // empty: steady_clock; tests inject one
  double dist_conv_factor = arcos::p3at::kDistConvFactor;  // SIP x/y units per mm is 1/this
  double vel2_divisor = arcos::p3at::kVel2DivisorMmS;      // mm/s per VEL2 unit
  // The CONFIG reply's gyro type: 2 (the firmware corrects the SIP's heading with the gyro) when
  // the simulated robot has one, else 0.
  bool has_gyro = false;
  // Called once per command number the server does not implement, the first time it comes, with
  // a line naming it (the program logs it); may be empty.
  std::function<void(const std::string&)> log;
};

struct ArcosServerStats {
  uint64_t connections = 0;
  uint64_t commands = 0;                // well-formed commands handled
  uint64_t unknown_commands = 0;        // accepted and ignored
  std::map<uint8_t, uint64_t> ignored;  // the same, by command number
  uint64_t config_packets = 0;          // CONFIG replies sent
  uint64_t malformed_commands = 0;      // bad argument encoding
  uint64_t garbage_bytes = 0;
  uint64_t bad_checksums = 0;
  uint64_t truncated = 0;
  uint64_t sips_sent = 0;
  uint64_t watchdog_stops = 0;
  uint64_t refused_connections = 0;  // TCP clients turned away while another one was connected
  uint64_t bad_lengths = 0;          // packets with an impossible byte count
  uint64_t disconnects = 0;          // TCP clients gone, pty peers hung up
  uint64_t idle_drops = 0;           // TCP clients dropped for staying quiet (also disconnects)
};

class ArcosServer {
 public:
  // Binds; throws std::runtime_error naming the address (or the pty step) on failure, and
  // std::invalid_argument for a SIP period that is not positive.
  ArcosServer(ArcosServerConfig config, RobotPort& robot);
  ~ArcosServer();
  ArcosServer(const ArcosServer&) = delete;
  ArcosServer& operator=(const ArcosServer&) = delete;

  // Accepts, reads and handles commands, and sends a SIP when one is due. `sim_time` is the
  // simulator's clock since its start.
  void poll(std::chrono::nanoseconds sim_time);

  uint16_t port() const;         // the TCP port actually bound
  std::string pty_path() const;  // the pty's slave device, empty when none
  bool client_open() const;      // a client has sent OPEN and not CLOSE
  const ArcosServerStats& stats() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pmesh::sim
