// What one fuzzy-controller step costs: the fuzzylite inference alone, a whole ControllerCore
// step (fusion, engine, safety, turn hold), and, through real DDS against a running
// fuzzy-controller process, the time from a SonarScan taken from DDS to the WheelCommand written
// (the controller stamps both into its ControllerTrace), beside the round trip the benchmark sees.
//
//   fuzzy_controller_bench           the measurement (2000 scans through DDS)
//   fuzzy_controller_bench --smoke   a short run for CTest (label bench)
// The DDS domain is PMESH_TEST_DOMAIN (else 200); other arguments go to Google Benchmark.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "idl/runtime/clock.h"
#include "idl/runtime/idl_fields.h"
#include "idl/runtime/reader.h"
#include "idl/runtime/writer.h"
#include "services/fuzzy_controller/controller_core.h"
#include "services/fuzzy_controller/door_pass.h"
#include "services/fuzzy_controller/echo_points.h"
#include "services/fuzzy_controller/give_way.h"
#include "services/fuzzy_controller/map_matcher.h"
#include "services/fuzzy_controller/route_follower.h"
#include "services/fuzzy_controller/route_planner.h"
#include "services/fuzzy_controller/turn_clearance.h"
#include "tests/support/child_process.h"
#include "tests/support/percentile.h"
#include "tests/support/test_environment.h"

namespace pmesh::fuzzy {
namespace {

using namespace std::chrono_literals;

bool g_smoke = false;

using pmesh::testing::percentile;

// Inputs sweeping the universe, so every part of the rule base is exercised.
std::vector<EngineInputs> sweep() {
  std::vector<EngineInputs> in;
  for (double f = 0.1; f < 3; f += 0.37)
    for (double l = 0.1; l < 3; l += 0.41)
      for (double r = 0.1; r < 3; r += 0.43)
        in.push_back({l, r, f});
  return in;
}

void BM_EngineInference(benchmark::State& state) {
  FuzzyEngine engine = FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES);
  const std::vector<EngineInputs> inputs = sweep();
  std::size_t i = 0;
  for (auto _ : state) {
    EngineResult r = engine.evaluate(inputs[i++ % inputs.size()]);
    benchmark::DoNotOptimize(r.left_mps);
  }
}
BENCHMARK(BM_EngineInference)->Unit(benchmark::kMicrosecond);

void BM_ControllerCoreStep(benchmark::State& state) {
  ControllerCore core(FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES));
  const std::vector<EngineInputs> inputs = sweep();
  SonarSnapshot scan;
  scan.max_range_m = 5;
  for (int s = 0; s < 8; ++s)
    scan.readings.push_back({s, 1.0, true, 0.05});
  std::size_t i = 0;
  for (auto _ : state) {
    const EngineInputs& in = inputs[i++ % inputs.size()];
    for (int s = 0; s < 8; ++s)
      scan.readings[s].range_m = s < 2 ? in.left_front_m : s > 5 ? in.right_front_m : in.front_m;
    const int64_t now = now_ns();
    scan.stamp_ns = now;
    Decision d = core.step(scan, std::nullopt, now);
    benchmark::DoNotOptimize(d.left_mps);
  }
}
BENCHMARK(BM_ControllerCoreStep)->Unit(benchmark::kMicrosecond);

// One replan of --plan-route: A* over an 8 m way with a wall across it and a gap to find.
void BM_RoutePlan(benchmark::State& state) {
  SonarMap map;
  for (double y = -6; y <= 6; y += 0.05) {
    if (y > 2 && y < 3) continue;  // the gap
    int ix, iy;
    if (map.cell_of(4, y, ix, iy)) map.set_log_odds(ix, iy, 3);
  }
  int expanded = 0;
  for (auto _ : state) {
    const Route r = plan_route(map, {0, 0}, {8, 0});
    expanded = r.expanded;
    benchmark::DoNotOptimize(r.length_m);
  }
  state.counters["cells_expanded"] = expanded;
}
BENCHMARK(BM_RoutePlan)->Unit(benchmark::kMicrosecond);

// Sixteen sonars round a 0.2 m circle, every one with an echo at range_of(sonar).
template <typename RangeOf>
SonarSnapshot ring_scan(RangeOf range_of) {
  SonarSnapshot scan;
  scan.max_range_m = 5;
  scan.beam_width_rad = 30 * M_PI / 180;
  for (int s = 0; s < 16; ++s) {
    const double heading = (s < 8 ? 90 - s * 25.7 : -90 - (s - 8) * 25.7) * M_PI / 180;
    scan.readings.push_back(
        {s, range_of(s), true, 0.05, 0.2 * std::cos(heading), 0.2 * std::sin(heading), heading});
  }
  return scan;
}

// One --turn-clearance check: sixteen sonars, six of them with near echoes.
void BM_TurnClearancePlan(benchmark::State& state) {
  const SonarSnapshot scan = ring_scan([](int s) { return s % 3 == 0 ? 0.3 : 2.0; });
  const TurnClearance tc;
  for (auto _ : state) {
    const TurnPlan p = tc.plan(scan, +1);
    benchmark::DoNotOptimize(p.direction);
  }
}
BENCHMARK(BM_TurnClearancePlan)->Unit(benchmark::kMicrosecond);

// One --follow-route step with the way clear (both path strips checked): sixteen sonars, all
// with echoes beside the path.
void BM_RouteFollowStep(benchmark::State& state) {
  // The way ahead (sonars 3 and 4) open.
  const SonarSnapshot scan = ring_scan([](int s) { return s == 3 || s == 4 ? 4.0 : 2.0; });
  RouteFollower follower;
  for (auto _ : state) {
    const FollowStep f = follower.step(0.3, 2.0, scan, 0);
    benchmark::DoNotOptimize(f.left_mps);
  }
}
BENCHMARK(BM_RouteFollowStep)->Unit(benchmark::kMicrosecond);

// One --map-localize match: 24 readings (half a second of the ring) against a corridor's walls
// 1.2 m either side and 2 m ahead, at the default offsets.
void BM_MapMatch(benchmark::State& state) {
  SonarMap map;
  for (double t = -3; t <= 3; t += 0.05) {
    int ix, iy;
    if (map.cell_of(t, 1.25, ix, iy)) map.set_log_odds(ix, iy, 3);
    if (map.cell_of(t, -1.25, ix, iy)) map.set_log_odds(ix, iy, 3);
    if (map.cell_of(2.05, t, ix, iy)) map.set_log_odds(ix, iy, 3);
  }
  // Each reading the nearest wall in its 30-degree cone (7 rays), from a robot 5 cm left of the
  // corridor's middle, where the map has it: the matcher should find nothing to correct.
  std::vector<MapReading> readings;
  for (int k = 0; k < 24; ++k) {
    const double heading = (k % 16) * 2 * M_PI / 16;
    const double x = 0.2 * std::cos(heading), y = 0.05 + 0.2 * std::sin(heading);
    double range = 5;
    for (int ray = -3; ray <= 3; ++ray) {
      const double a = heading + ray * 5 * M_PI / 180;
      const double c = std::cos(a), sn = std::sin(a);
      if (sn > 1e-9) range = std::min(range, (1.25 - y) / sn);
      if (sn < -1e-9) range = std::min(range, (-1.25 - y) / sn);
      if (c > 1e-9) range = std::min(range, (2.05 - x) / c);
    }
    readings.push_back({x, y, heading, 15 * M_PI / 180, range, range < 5});
  }
  double score = 0;
  for (auto _ : state) {
    const MatchResult m = match_to_map(map, readings, {0, 0.0, 0.05, 0.0});
    score = m.score_best;
    benchmark::DoNotOptimize(m.dy_m);
  }
  state.counters["best_fit"] = score;
}
BENCHMARK(BM_MapMatch)->Unit(benchmark::kMicrosecond);

// The follower's echo placement with a map (map_echo_points, each --follow-route step): sixteen
// echoes at 2.0-3.5 m in a corridor 4.1 m wide with a wall 3 m ahead.
void BM_MapEchoPoints(benchmark::State& state) {
  SonarMap map;
  for (double t = -6; t <= 6; t += 0.05) {
    int ix, iy;
    if (map.cell_of(t, 2.05, ix, iy)) map.set_log_odds(ix, iy, 3);
    if (map.cell_of(t, -2.05, ix, iy)) map.set_log_odds(ix, iy, 3);
    if (map.cell_of(3.05, t, ix, iy)) map.set_log_odds(ix, iy, 3);
  }
  const SonarSnapshot scan = ring_scan([](int s) { return 2.0 + 0.1 * s; });
  for (auto _ : state) {
    auto p = map_echo_points(scan, 1.0, map, {0, 0, 0, 0});
    benchmark::DoNotOptimize(p.data());
  }
}
BENCHMARK(BM_MapEchoPoints)->Unit(benchmark::kMicrosecond);

// The door pass's look for a narrow gap (find_doorway, each --door-pass step while idle): a wall
// with a 0.7 m doorway 2 m along a route that crosses it at a slant, free cells seen behind it,
// 2 m of route looked along.
void BM_FindDoorway(benchmark::State& state) {
  SonarMap map;
  for (double y = -3; y <= 3; y += 0.05) {
    int ix, iy;
    if (std::abs(y - 0.3) >= 0.35 && map.cell_of(2.05, y, ix, iy)) map.set_log_odds(ix, iy, 3);
  }
  // Seen free through the doorway, as the pass asks before it takes a gap for a door.
  for (double x = 2.2; x <= 2.55; x += 0.05)
    for (double y = 0.0; y <= 0.6; y += 0.05) {
      int ix, iy;
      if (map.cell_of(x, y, ix, iy)) map.set_log_odds(ix, iy, -2);
    }
  std::vector<RoutePoint> route;
  for (int i = 0; i < 40; ++i)
    route.push_back({0.05 + 0.1 * i, -0.4 + 0.035 * i});
  bool found = false;
  for (auto _ : state) {
    const auto door = find_doorway(map, route, 5, DoorPassConfig{});
    found = door.has_value();
    benchmark::DoNotOptimize(door);
  }
  state.counters["found"] = found;
}
BENCHMARK(BM_FindDoorway)->Unit(benchmark::kMicrosecond);

// The give-way's watch on the middle sonars (each --give-way step): every reading new, as when
// each scan carries a fresh one of all four, the robot driving at 0.35 m/s towards a wall.
void BM_GiveWayStep(benchmark::State& state) {
  GiveWay guard;
  SonarSnapshot scan = ring_scan([](int s) { return 2.0 + 0.1 * s; });
  OdometrySnapshot pose;
  for (auto _ : state) {
    scan.stamp_ns += 320'000'000;
    pose.stamp_ns = scan.stamp_ns;
    pose.x_m += 0.35 * 0.32;
    for (SonarRange& r : scan.readings)
      r.range_m = std::max(0.5, r.range_m - 0.35 * 0.32);
    benchmark::DoNotOptimize(guard.step(scan, pose));
  }
}
BENCHMARK(BM_GiveWayStep)->Unit(benchmark::kMicrosecond);

void BM_ScanToCommandThroughDds(benchmark::State& state) {
  const std::string robot = "fuzzy-bench";
  Participant participant(testing::test_participant_config(robot));
  Writer<pmesh_SonarScan> sonar(participant);
  Reader<pmesh_WheelCommand> commands(participant, {.qos = std::nullopt, .robot = robot});
  Reader<pmesh_ControllerTrace> traces(participant, {.qos = std::nullopt, .robot = robot});
  testing::ChildProcess controller({testing::program("fuzzy-controller"), "--domain",
                                    std::to_string(testing::test_domain()), "--robot", robot,
                                    "--no-stereo", "--log-level", "warn"});
  if (!sonar.wait_for_readers(1, 20s) || !traces.wait_for_writers(1, 20s)) {
    state.SkipWithError("fuzzy-controller did not join the domain");
    return;
  }
  std::array<pmesh_SonarReading, 8> readings{};
  for (int i = 0; i < 8; ++i) {
    readings[i].index = static_cast<uint8_t>(i);
    readings[i].range_m = 1.0f + 0.2f * static_cast<float>(i);
    readings[i].echo = true;
    readings[i].age_s = 0.05f;
  }
  pmesh_SonarScan scan{};
  scan.max_range_m = 5;
  scan.min_range_m = 0.15f;
  borrow_into(scan.readings, std::span<pmesh_SonarReading>(readings));

  std::vector<double> in_controller_us, round_trip_us;
  uint64_t timeouts = 0;
  for (auto _ : state) {
    scan.stamp_ns = 0;
    const WriteStamp stamp = sonar.write(scan);
    const uint64_t seq = stamp.seq;
    const int64_t sent = stamp.stamp_ns;
    bool seen = false;
    for (int tries = 0; tries < 20 && !seen; ++tries) {
      traces.take_each(
          [&](const pmesh_ControllerTrace& t, const dds_sample_info_t&) {
            if (t.sonar_seq != seq) return;
            seen = true;
            round_trip_us.push_back(static_cast<double>(now_ns() - sent) * 1e-3);
            if (t.sonar_received_ns > 0)
              in_controller_us.push_back(static_cast<double>(t.stamp_ns - t.sonar_received_ns) *
                                         1e-3);
          },
          50ms);
    }
    if (!seen) ++timeouts;  // a best-effort scan lost on the way; the next one goes
    commands.take_each([](const pmesh_WheelCommand&, const dds_sample_info_t&) {});
  }
  state.counters["received_to_written_p50_us"] = percentile(in_controller_us, 0.5);
  state.counters["received_to_written_p99_us"] = percentile(in_controller_us, 0.99);
  state.counters["round_trip_p50_us"] = percentile(round_trip_us, 0.5);
  state.counters["round_trip_p99_us"] = percentile(round_trip_us, 0.99);
  state.counters["lost"] = static_cast<double>(timeouts);
  std::printf(
      "SonarScan received -> WheelCommand written (in the controller): p50 %.1f us, p99 %.1f us; "
      "scan written -> trace received (round trip): p50 %.1f us, p99 %.1f us; %zu samples, %llu "
      "lost\n",
      percentile(in_controller_us, 0.5), percentile(in_controller_us, 0.99),
      percentile(round_trip_us, 0.5), percentile(round_trip_us, 0.99), in_controller_us.size(),
      static_cast<unsigned long long>(timeouts));
}

}  // namespace
}  // namespace pmesh::fuzzy

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::string(argv[i]) == "--smoke") {
      pmesh::fuzzy::g_smoke = true;
    } else {
      args.push_back(argv[i]);
    }
  }
  benchmark::RegisterBenchmark("BM_ScanToCommandThroughDds",
                               pmesh::fuzzy::BM_ScanToCommandThroughDds)
      ->Iterations(pmesh::fuzzy::g_smoke ? 50 : 2000)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
