// pmesh-probe: the experiment runner's measuring instrument. Joins a run's domain, listens to the
// mesh's own topics for a window of simulated time, and writes that run's metrics as JSON
// (deploy/experiments/README.md names every field). Thin main: flags, then the adapter and the
// metrics in the service skeleton.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "deploy/experiments/probe/metrics_json.h"
#include "deploy/experiments/probe/probe_adapter.h"
#include "deploy/experiments/probe/run_metrics.h"
#include "idl/runtime/clock.h"
#include "idl/service/executor.h"
#include "idl/service/service_context.h"
#include "idl/validation/cli_checks.h"

namespace {

using namespace std::chrono_literals;
using pmesh::validation::checked;
using pmesh::validation::Range;

struct Options {
  std::string out;
  std::string progress;
  std::string trajectory;
  double wall_timeout_s = 0;
};

// The truth samples of the window as CSV, for the runner's trajectory pictures.
class TrajectoryCsv {
 public:
  explicit TrajectoryCsv(const std::string& path) {
    if (path.empty()) return;
    file_ = std::fopen(path.c_str(), "w");
    if (file_ == nullptr) throw std::runtime_error("--trajectory: cannot write " + path);
    std::fputs("sim_time_s,x_m,y_m,clearance_m,collision_count\n", file_);
  }
  ~TrajectoryCsv() {
    if (file_ != nullptr) std::fclose(file_);
  }
  TrajectoryCsv(const TrajectoryCsv&) = delete;
  TrajectoryCsv& operator=(const TrajectoryCsv&) = delete;
  void add(const pmesh::probe::TruthSample& s) {
    if (file_ == nullptr) return;
    std::fprintf(file_, "%.3f,%.4f,%.4f,%.4f,%u\n", s.sim_time_s, s.x_m, s.y_m, s.clearance_m,
                 s.collision_count);
  }

 private:
  std::FILE* file_ = nullptr;
};

}  // namespace

int main(int argc, char** argv) {
  pmesh::CommonOptions common;
  pmesh::probe::RunConfig config;
  Options options;
  CLI::App app{
      "pmesh-probe: measures one experiment run from the mesh's topics (SimTruth, "
      "ControllerTrace, RobotState and the links StereoFrame, StereoObstacle, WheelCommand, "
      "SonarScan) and writes its metrics as JSON"};
  pmesh::add_common_options(app, common, "pmesh-probe");
  app.add_option("--out", options.out, "The metrics JSON file, written at the end")->required();
  app.add_option("--progress", options.progress,
                 "A JSON file rewritten every second with the figures so far");
  app.add_option("--trajectory", options.trajectory,
                 "A CSV file of the window's true path (sim_time_s,x_m,y_m,clearance_m,...)");
  app.add_option("--duration", config.duration_s, "Simulated seconds measured")
      ->check(checked(Range::closed(0.5, 86400, "s")))
      ->capture_default_str();
  app.add_option("--warmup", config.warmup_s,
                 "The window opens when the robot first moves, or at this simulated time")
      ->check(checked(Range::closed(0, 3600, "s")))
      ->capture_default_str();
  app.add_option("--wall-timeout", options.wall_timeout_s,
                 "Give up after this many wall seconds (0: never), writing what was measured")
      ->check(checked(Range::closed(0, 86400, "s")))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  return pmesh::run_service("pmesh-probe", common, [&](pmesh::ServiceContext& ctx) {
    pmesh::probe::RunMetrics metrics(config);
    TrajectoryCsv trajectory(options.trajectory);
    pmesh::probe::ProbeAdapter adapter(ctx.participant(), metrics,
                                       [&](const pmesh::probe::TruthSample& s) {
                                         if (metrics.window_open()) trajectory.add(s);
                                       });
    pmesh::Executor executor;
    adapter.attach(executor);
    const auto started = std::chrono::steady_clock::now();
    ctx.set_state(pmesh_SERVICE_RUNNING, "waiting for the robot to move");
    executor.loop().add_periodic(1s, [&](pmesh::EventLoop::TimePoint) {
      adapter.update_counters();
      if (!options.progress.empty())
        pmesh::probe::write_file_atomically(options.progress, to_json(metrics.summary()));
      if (metrics.window_open()) ctx.set_state(pmesh_SERVICE_RUNNING, "measuring");
    });
    executor.loop().add_periodic(50ms, [&](pmesh::EventLoop::TimePoint now) {
      const bool timed_out =
          options.wall_timeout_s > 0 && now - started > pmesh::from_seconds(options.wall_timeout_s);
      if (metrics.complete() || timed_out) {
        if (timed_out && !metrics.complete())
          spdlog::warn("wall timeout of {} s: writing what was measured", options.wall_timeout_s);
        executor.stop();
      }
    });
    executor.spin();  // until the window is complete, the timeout, or SIGTERM
    adapter.update_counters();
    const pmesh::probe::RunSummary summary = metrics.summary();
    pmesh::probe::write_file_atomically(options.out, to_json(summary));
    if (!options.progress.empty())
      pmesh::probe::write_file_atomically(options.progress, to_json(summary));
    spdlog::info("metrics written to {} ({} simulated s measured{})", options.out,
                 summary.measured_sim_s, summary.complete ? "" : ", incomplete");
    return 0;
  });
}
