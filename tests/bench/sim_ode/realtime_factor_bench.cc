// How many simulated seconds pioneer-sim's core runs per wall second on one core: the corridor
// world, the sonar ring firing, and the robot driving down the corridor with a simple reactive
// rule fed by the sonar every 100 ms (as a client reading SIPs would). Goal: at least 50x.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>

#include "services/arcos/p3at.h"
#include "sim_ode/simulation.h"
#include "sim_ode/world_loader.h"

namespace pmesh::sim {
namespace {

using SonarRanges = std::array<double, arcos::p3at::kSonarCount>;

// Steers away from the nearer side and slows down when something is ahead (the front ring,
// 0-7; the rear ring fires too and is recorded, unused).
void drive(Simulation& sim, SonarRanges& ranges) {
  for (const auto& f : sim.take_telemetry().sonars_fired)
    if (f.index < ranges.size()) ranges[f.index] = f.range_mm;
  const double front = std::min(ranges[3], ranges[4]);
  const double left = std::min({ranges[0], ranges[1], ranges[2]});
  const double right = std::min({ranges[5], ranges[6], ranges[7]});
  if (front < 700) {
    sim.set_velocity(80);
    sim.set_rotational_velocity(left > right ? 40 : -40);
  } else {
    sim.set_velocity(400);
    sim.set_rotational_velocity(std::clamp((left - right) / 20.0, -25.0, 25.0));
  }
}

void BM_CorridorRealTimeFactor(benchmark::State& state) {
  const WorldSpec world = load_world_file(PMESH_SOURCE_DIR "/sim_ode/worlds/corridor.yaml");
  const double seconds = static_cast<double>(state.range(0));
  double simulated = 0, distance = 0, wall = 0;
  for (auto _ : state) {
    const auto started = std::chrono::steady_clock::now();
    Simulation sim(world);
    SonarRanges ranges;
    ranges.fill(5000);
    while (sim.sim_seconds() < seconds) {
      sim.run_for(0.1);
      drive(sim, ranges);
    }
    simulated += sim.sim_seconds();
    distance += sim.truth().distance_travelled();
    benchmark::DoNotOptimize(sim.truth_state());
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }
  // The thread's CPU time is what one core gives; wall time also counts what a loaded machine
  // takes away, so both are reported.
  state.counters["sim_s_per_cpu_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["sim_s_per_wall_s"] = wall > 0 ? simulated / wall : 0.0;
  state.counters["metres_driven"] =
      benchmark::Counter(distance, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_CorridorRealTimeFactor)->Arg(2)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pmesh::sim

BENCHMARK_MAIN();
