// avoid-metrics: one avoidance run's metrics (run_metrics.h) from its world file and the
// trajectory CSV pioneer-sim wrote (--trajectory-csv), as one line of JSON or a CSV row. No DDS.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "idl/validation/cli_checks.h"
#include "sim_ode/route_width.h"
#include "sim_ode/run_metrics.h"
#include "sim_ode/trajectory_csv.h"
#include "sim_ode/world_loader.h"

int main(int argc, char** argv) {
  using pmesh::validation::checked;
  using pmesh::validation::Range;
  std::string world;
  std::string trajectory;
  pmesh::sim::MetricsOptions options;
  CLI::App app{
      "avoid-metrics: the avoidance benchmark's metrics of one run (collisions, clearance, speed, "
      "stuck time, area visited, doors passed, goal) from its world file and trajectory CSV, as "
      "one line of JSON"};
  app.add_option("--world", world, "the run's world file")->required();
  bool route_width = false;
  app.add_option("--trajectory", trajectory,
                 "the trajectory CSV (pioneer-sim --trajectory-csv); needed unless --route-width");
  app.add_flag("--route-width", route_width,
               "print the world's widest start-to-goal route instead (its narrowest place and "
               "length, static obstacles only) as JSON; no trajectory");
  app.add_option("--goal-radius", options.goal_radius_m, "the goal is reached within this, m")
      ->check(checked(Range::closed(0.01, 10, "m")))
      ->capture_default_str();
  app.add_option("--stuck-window", options.stuck_window_s,
                 "stuck: no --stuck-progress metres of progress for this long, s")
      ->check(checked(Range::above(0, 1e4, "s")))
      ->capture_default_str();
  app.add_option("--stuck-progress", options.stuck_progress_m, "see --stuck-window, m")
      ->check(checked(Range::above(0, 100, "m")))
      ->capture_default_str();
  app.add_option("--clear-front", options.clear_front_m,
                 "the way is clear when nothing static is ahead (the camera's front region) "
                 "nearer than this, m, and ...")
      ->check(checked(Range::closed(0, 100, "m")))
      ->capture_default_str();
  app.add_option("--clear-clearance", options.clear_clearance_m,
                 "... nothing at all is nearer than this, m")
      ->check(checked(Range::closed(0, 100, "m")))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const pmesh::sim::WorldSpec spec = pmesh::sim::load_world_file(world);
    if (route_width) {
      const auto r = pmesh::sim::widest_route(spec);
      if (!r) throw std::runtime_error(world + ": no goal, or no route from the start to it");
      std::printf("{\"route_width_m\": %.3f, \"route_length_m\": %.2f}\n", r->width_m, r->length_m);
      return 0;
    }
    if (trajectory.empty()) throw std::runtime_error("--trajectory FILE is needed");
    const auto samples = pmesh::sim::read_trajectory_csv(trajectory);
    if (samples.empty()) throw std::runtime_error(trajectory + ": no samples");
    std::printf(
        "%s\n",
        pmesh::sim::metrics_json(pmesh::sim::compute_run_metrics(spec, samples, options)).c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "avoid-metrics: %s\n", e.what());
    return 1;
  }
}
