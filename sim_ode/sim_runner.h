// SimRunner: pioneer-sim's main loop. Steps the Simulation in 10 ms slices of simulated time, lets
// the ARCOS server handle its clients after each slice (SIPs and the watchdog run on simulated
// time), hands the truth to a callback every 100 simulated ms, keeps pace with the wall clock at
// the chosen speed, logs progress, and on the way out stops the robot and logs a one-line summary.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "sim_ode/arcos_server/arcos_server.h"
#include "sim_ode/sim_clock.h"
#include "sim_ode/simulation.h"

namespace pmesh::sim {

struct RunOptions {
  std::optional<double> speed = 1.0;  // nullopt: as fast as possible
  std::optional<double> duration_s;   // simulated seconds; nullopt: until stopped
  std::chrono::nanoseconds slice = std::chrono::milliseconds(10);
  std::chrono::nanoseconds truth_period = std::chrono::milliseconds(100);
  double progress_period_s = 5.0;  // simulated seconds between progress lines
};

struct RunSummary {
  double sim_s = 0;
  double wall_s = 0;
  double real_time_factor = 0;
  double distance_m = 0;
  uint32_t collisions = 0;
  double min_clearance_m = 0;
  std::string line() const;  // the one-line summary
};

class SimRunner {
 public:
  using SleepFn = std::function<bool(std::chrono::nanoseconds)>;  // false: stop
  using TruthFn = std::function<void(const Simulation&)>;

  SimRunner(Simulation& sim, ArcosServer* server, RunOptions options);

  // Called after every slice of physics (and the ARCOS poll), e.g. for the camera to take an
  // exposure; it must not block for long.
  void set_after_slice(TruthFn fn) { after_slice_ = std::move(fn); }

  // Runs until the duration is reached or `sleep`/`stop` says to stop.
  RunSummary run(const SleepFn& sleep, const std::function<bool()>& stop, const TruthFn& on_truth);

 private:
  Simulation& sim_;
  ArcosServer* server_;
  RunOptions options_;
  TruthFn after_slice_;
};

}  // namespace pmesh::sim
