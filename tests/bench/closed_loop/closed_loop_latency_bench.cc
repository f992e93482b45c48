// Latency through the live mesh with stereo on: pioneer-sim (corridor world, camera on, real
// time), sip-bridge, stereo-depth and fuzzy-controller as real processes on loopback.
//   exposure -> StereoObstacle written   the result's DDS source timestamp minus its frame's
//                                         exposure (StereoObstacle.stamp_ns = StereoFrame's)
//   exposure -> WheelCommand written     the WheelCommand write time (ControllerTrace.stamp_ns)
//                                         of the first controller step that used that result,
//                                         minus the exposure; it includes the wait for the next
//                                         SonarScan, which is what triggers a controller step
// Counters p50_ms and p99_ms of each, and how many results and steps they are over; also
// stereo-depth's processing time per frame and the frames published over the results' span. The
// argument is the simulated (here also wall) seconds of the run.
//   closed_loop_bench                            the measurement
//   closed_loop_bench --benchmark_filter=/6/     the smoke run CTest does (label bench)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "idl/runtime/reader.h"
#include "idl/runtime/topic.h"
#include "tests/support/child_process.h"
#include "tests/support/percentile.h"
#include "tests/support/test_environment.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;

// Set when a run could not measure: the smoke run must fail then, not pass silently.
std::atomic<bool> g_failed{false};

template <MeshSample T>
QosSettings keep_all(Participant& participant) {
  QosSettings q = Topic<T>(participant).qos();
  q.history_depth = 0;
  q.deadline.reset();
  return q;
}

using pmesh::testing::percentile;

void BM_ExposureToObstacleAndCommand(benchmark::State& state) {
  const int seconds = static_cast<int>(state.range(0));
  const std::string robot = "closed-loop-bench";
  const std::string domain = std::to_string(testing::test_domain());
  const std::string dir = testing::temp_dir("closed-loop-bench");
  const std::string world = std::string(PMESH_SOURCE_DIR) + "/sim_ode/worlds/corridor.yaml";
  const std::string calibration = dir + "/camera.yaml";
  for (auto _ : state) {
    const testing::RunResult cal =
        testing::run_program({testing::program("pioneer-sim"), "--world", world,
                              "--write-camera-calibration", calibration});
    if (cal.exit_code != 0) {
      state.SkipWithError(("pioneer-sim --write-camera-calibration failed: " + cal.err).c_str());
      g_failed = true;
      return;
    }
    Participant participant(testing::test_participant_config(robot));
    Reader<pmesh_StereoObstacle> obstacles(
        participant, {.qos = keep_all<pmesh_StereoObstacle>(participant), .robot = robot});
    Reader<pmesh_ControllerTrace> traces(
        participant, {.qos = keep_all<pmesh_ControllerTrace>(participant), .robot = robot});

    testing::ChildProcess sim({testing::program("pioneer-sim"), "--domain", domain, "--robot",
                               robot, "--world", world, "--port", "0", "--speed", "1", "--duration",
                               std::to_string(seconds), "--seed", "1"});
    if (!sim.wait_for_output("pioneer-sim ready: arcos ", 30s)) {
      state.SkipWithError("pioneer-sim did not start");
      g_failed = true;
      return;
    }
    const std::string out = sim.stdout_text();
    const auto at = out.find("pioneer-sim ready: arcos ");
    const std::string address = out.substr(at + 25, out.find('\n', at) - at - 25);
    testing::ChildProcess stereo({testing::program("stereo-depth"), "--domain", domain, "--robot",
                                  robot, "--calibration", calibration, "--camera-height", "0.45",
                                  "--camera-forward", "0.2", "--camera-lateral", "0.06",
                                  "--camera-pitch", "4"});
    testing::ChildProcess bridge(
        {testing::program("sip-bridge"), "--domain", domain, "--robot", robot, "--tcp", address});
    testing::ChildProcess controller(
        {testing::program("fuzzy-controller"), "--domain", domain, "--robot", robot});

    std::map<uint64_t, int64_t> exposure_of;  // StereoObstacle seq -> exposure
    std::vector<double> to_obstacle_ms, to_command_ms, processing_ms;
    uint64_t first_frame = 0, last_frame = 0;
    std::vector<std::pair<uint64_t, int64_t>> first_use;  // stereo_seq, command written
    uint64_t last_used = 0;
    std::optional<int> sim_exit;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(seconds + 60);
    while (!sim_exit && std::chrono::steady_clock::now() < until) {
      obstacles.take_each(
          [&](const pmesh_StereoObstacle& o, const dds_sample_info_t& info) {
            exposure_of[o.seq] = o.stamp_ns;
            processing_ms.push_back(o.processing_time_s * 1e3);
            if (first_frame == 0) first_frame = o.frame_seq;
            last_frame = o.frame_seq;
            to_obstacle_ms.push_back(static_cast<double>(info.source_timestamp - o.stamp_ns) *
                                     1e-6);
          },
          20ms);
      traces.take_each([&](const pmesh_ControllerTrace& c, const dds_sample_info_t&) {
        if (c.front_source != pmesh_SOURCE_STEREO || c.stereo_seq == 0 || c.stereo_seq == last_used)
          return;
        last_used = c.stereo_seq;
        first_use.emplace_back(c.stereo_seq, c.stamp_ns);
      });
      sim_exit = sim.wait(1ms);
    }
    for (const auto& [seq, written] : first_use)
      if (const auto it = exposure_of.find(seq); it != exposure_of.end())
        to_command_ms.push_back(static_cast<double>(written - it->second) * 1e-6);
    if (!sim_exit || to_obstacle_ms.empty() || to_command_ms.empty()) {
      state.SkipWithError("no stereo results or no controller step used one");
      g_failed = true;
      return;
    }
    state.counters["obstacle_p50_ms"] = percentile(to_obstacle_ms, 0.5);
    state.counters["obstacle_p99_ms"] = percentile(to_obstacle_ms, 0.99);
    state.counters["command_p50_ms"] = percentile(to_command_ms, 0.5);
    state.counters["command_p99_ms"] = percentile(to_command_ms, 0.99);
    state.counters["results"] = static_cast<double>(to_obstacle_ms.size());
    state.counters["steps"] = static_cast<double>(to_command_ms.size());
    // What limits the first figure: stereo-depth's own time per frame, and the frames it never
    // processed (the camera-frame QoS keeps only the newest frame while it is busy).
    state.counters["processing_p50_ms"] = percentile(processing_ms, 0.5);
    state.counters["processing_p99_ms"] = percentile(processing_ms, 0.99);
    state.counters["frames"] = static_cast<double>(last_frame - first_frame + 1);
  }
}
BENCHMARK(BM_ExposureToObstacleAndCommand)
    ->Arg(30)
    ->Arg(6)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace pmesh

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return pmesh::g_failed ? 1 : 0;
}
