#include "sim_ode/sim_runner.h"

#include <spdlog/spdlog.h>

#include <cstdio>

namespace pmesh::sim {

std::string RunSummary::line() const {
  char buf[256];
  std::snprintf(
      buf, sizeof buf,
      "summary: sim %.1f s, wall %.1f s, real-time factor %.1fx, distance %.2f m, collisions %u, "
      "min clearance %.3f m",
      sim_s, wall_s, real_time_factor, distance_m, collisions, min_clearance_m);
  return buf;
}

SimRunner::SimRunner(Simulation& sim, ArcosServer* server, RunOptions options)
    : sim_(sim), server_(server), options_(options) {}

RunSummary SimRunner::run(const SleepFn& sleep, const std::function<bool()>& stop,
                          const TruthFn& on_truth) {
  using std::chrono::nanoseconds;
  SimPacer pacer(options_.speed);
  const std::optional<nanoseconds> end =
      options_.duration_s ? std::optional<nanoseconds>(
                                nanoseconds(static_cast<int64_t>(*options_.duration_s * 1e9)))
                          : std::nullopt;
  nanoseconds next_truth = sim_.sim_time();
  double next_progress = options_.progress_period_s;
  auto last_progress_wall = std::chrono::steady_clock::now();

  if (server_) server_->poll(sim_.sim_time());
  if (on_truth) on_truth(sim_);
  next_truth += options_.truth_period;
  while (!stop()) {
    if (end && sim_.sim_time() >= *end) break;
    const nanoseconds slice_end = sim_.sim_time() + options_.slice;
    while (sim_.sim_time() < slice_end)
      sim_.step();
    if (server_) server_->poll(sim_.sim_time());
    if (after_slice_) after_slice_(sim_);
    if (sim_.sim_time() >= next_truth) {
      if (on_truth) on_truth(sim_);
      next_truth += options_.truth_period;
    }
    const double now_s = sim_.sim_seconds();
    // At high speed a line every few simulated seconds would flood the log: at most one a second.
    if (now_s >= next_progress &&
        std::chrono::steady_clock::now() - last_progress_wall >= std::chrono::seconds(1)) {
      const TruthState t = sim_.truth_state();
      spdlog::info(
          "sim {:.1f} s ({:.1f}x): pose ({:.2f}, {:.2f}, {:.0f} deg) v {:.2f} m/s clearance {:.2f} "
          "m "
          "collisions {}{}",
          now_s, pacer.real_time_factor(sim_.sim_time()), t.pose.x, t.pose.y,
          t.pose.theta * 57.29578, t.forward_speed, t.clearance, t.collisions,
          server_ ? (server_->client_open() ? ", client open" : ", no client") : "");
      next_progress = now_s + options_.progress_period_s;
      last_progress_wall = std::chrono::steady_clock::now();
    }
    if (!pacer.wait_until(sim_.sim_time(), sleep)) break;
  }

  // The simulator is the robot: it stops before it goes, and the last truth says so.
  sim_.stop();
  if (on_truth) on_truth(sim_);

  RunSummary s;
  s.sim_s = sim_.sim_seconds();
  s.wall_s = std::chrono::duration<double>(pacer.wall_elapsed()).count();
  s.real_time_factor = pacer.real_time_factor(sim_.sim_time());
  s.distance_m = sim_.truth().distance_travelled();
  s.collisions = sim_.truth().collision_count();
  s.min_clearance_m = sim_.truth().min_clearance();
  return s;
}

}  // namespace pmesh::sim
