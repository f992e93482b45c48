// Write->read latency of the mesh layer between two processes on loopback, for a SonarScan and
// for a 640x480 stereo pair (two MONO8 images, 614400 bytes), as ping-pong round trips (one-way
// latency = round trip / 2), printed beside Cyclone's own ddsperf ping-pong measured in the same
// run on the same loopback configuration.
//
//   mesh_runtime_bench                  the measurement (thousands of round trips, 5 s of ddsperf)
//   mesh_runtime_bench --smoke          a short run for CTest (label bench)
//   mesh_runtime_bench --pong ...       the echoing process; the benchmark starts it itself
// Options: --domain N (default PMESH_TEST_DOMAIN, else 200) for the mesh, --ddsperf-domain N
// (default the mesh's + 1) for ddsperf; other arguments go to Google Benchmark.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "idl/runtime/owned_sample.h"
#include "idl/service/shutdown_signal.h"
#include "tests/bench/mesh_runtime/ddsperf_run.h"
#include "tests/bench/mesh_runtime/ping_pong.h"
#include "tests/support/child_process.h"
#include "tests/support/percentile.h"

namespace pmesh::bench {
namespace {

using namespace std::chrono_literals;

struct Measured {
  std::vector<double> rtt_us;
  uint64_t lost = 0;
};

using pmesh::testing::percentile;

OwnedSample<pmesh_SonarScan> sonar_sample() {
  OwnedSample<pmesh_SonarScan> s;
  s->min_range_m = 0.1f;
  s->max_range_m = 5.0f;
  s->beam_width_rad = 0.26f;
  allocate_elements(s->readings, 8);
  for (uint32_t i = 0; i < 8; ++i) {
    s->readings._buffer[i].index = static_cast<uint8_t>(i);
    s->readings._buffer[i].range_m = 1.0f + 0.1f * static_cast<float>(i);
    s->readings._buffer[i].echo = true;
  }
  return s;
}

OwnedSample<pmesh_StereoFrame> stereo_sample() {
  OwnedSample<pmesh_StereoFrame> s;
  s->width = 640;
  s->height = 480;
  s->encoding = pmesh_MONO8;
  s->step = 640;
  allocate_elements(s->left, 640 * 480);
  allocate_elements(s->right, 640 * 480);
  for (uint32_t i = 0; i < 640 * 480; ++i) {
    s->left._buffer[i] = static_cast<uint8_t>(i * 7);
    s->right._buffer[i] = static_cast<uint8_t>(i * 13);
  }
  return s;
}

template <typename T>
void measure(benchmark::State& state, PingSide<T>& ping, T& sample, Measured& out) {
  for (auto _ : state) {
    const auto rtt = ping.round_trip(sample, 1s);
    if (!rtt) {
      ++out.lost;
      state.SetIterationTime(1.0);
      continue;
    }
    state.SetIterationTime(std::chrono::duration<double>(*rtt).count());
    out.rtt_us.push_back(std::chrono::duration<double, std::micro>(*rtt).count());
  }
  state.counters["p50_oneway_us"] = percentile(out.rtt_us, 0.50) / 2;
  state.counters["p99_oneway_us"] = percentile(out.rtt_us, 0.99) / 2;
  state.counters["p50_rtt_us"] = percentile(out.rtt_us, 0.50);
  state.counters["lost"] = static_cast<double>(out.lost);
}

// Round trips until `n` came back, so that discovery and first-sample costs stay out of the
// figures; false when the pong side never answers.
template <typename T>
bool warm_up(PingSide<T>& ping, T& sample, int n) {
  int ok = 0;
  for (int attempt = 0; attempt < 20 * n && ok < n; ++attempt)
    ok += ping.round_trip(sample, 500ms).has_value();
  return ok == n;
}

int run_pong(int domain) {
  ShutdownSignal::install();
  ParticipantConfig config;
  config.domain_id = domain;
  config.robot = kPongKey;
  Participant participant(config);
  PongSide<pmesh_SonarScan> sonar(participant);
  PongSide<pmesh_StereoFrame> stereo(participant);
  const pid_t parent = getppid();
  auto alive = [&] { return !ShutdownSignal::requested() && getppid() == parent; };
  std::thread stereo_thread([&] {
    while (alive())
      stereo.echo(100ms);
  });
  while (alive())
    sonar.echo(100ms);
  stereo_thread.join();
  return 0;
}

std::string self_path() {
  return std::filesystem::read_symlink("/proc/self/exe").string();
}

void print_row(const char* what, double p50_rtt, double p99_rtt, const std::string& note) {
  std::printf("  %-38s %10.1f %10.1f %10.1f %10.1f  %s\n", what, p50_rtt, p99_rtt, p50_rtt / 2,
              p99_rtt / 2, note.c_str());
}

}  // namespace
}  // namespace pmesh::bench

int main(int argc, char** argv) {
  using namespace pmesh::bench;
  bool pong = false, smoke = false;
  int domain = std::getenv("PMESH_TEST_DOMAIN") ? std::atoi(std::getenv("PMESH_TEST_DOMAIN")) : 200;
  int ddsperf_domain = -1;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--pong")
      pong = true;
    else if (a == "--smoke")
      smoke = true;
    else if (a == "--domain" && i + 1 < argc)
      domain = std::atoi(argv[++i]);
    else if (a == "--ddsperf-domain" && i + 1 < argc)
      ddsperf_domain = std::atoi(argv[++i]);
    else
      rest.push_back(argv[i]);
  }
  if (pong) return run_pong(domain);
  if (ddsperf_domain < 0) ddsperf_domain = domain + 1;

  pmesh::testing::ChildProcess pong_process(
      {self_path(), "--pong", "--domain", std::to_string(domain)});
  pmesh::ParticipantConfig config;
  config.domain_id = domain;
  config.robot = kPingKey;
  pmesh::Participant participant(config);
  PingSide<pmesh_SonarScan> sonar_ping(participant);
  PingSide<pmesh_StereoFrame> stereo_ping(participant);
  auto sonar = sonar_sample();
  auto stereo = stereo_sample();
  if (!sonar_ping.wait_for_peer(30s) || !stereo_ping.wait_for_peer(30s) ||
      !warm_up(sonar_ping, *sonar, 20) || !warm_up(stereo_ping, *stereo, 5)) {
    std::fprintf(stderr, "mesh_runtime_bench: the pong process did not answer: %s\n",
                 pong_process.stderr_text().c_str());
    return 1;
  }

  Measured sonar_result, stereo_result;
  benchmark::RegisterBenchmark(
      "MeshRoundTrip/SonarScan",
      [&](benchmark::State& s) { measure(s, sonar_ping, *sonar, sonar_result); })
      ->UseManualTime()
      ->Iterations(smoke ? 100 : 5000)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(
      "MeshRoundTrip/StereoFrame640x480x2",
      [&](benchmark::State& s) { measure(s, stereo_ping, *stereo, stereo_result); })
      ->UseManualTime()
      ->Iterations(smoke ? 20 : 500)
      ->Unit(benchmark::kMicrosecond);
  int bench_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&bench_argc, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  pong_process.stop(std::chrono::milliseconds(2000));

  const std::string config_xml = std::string(PMESH_SOURCE_DIR) + "/deploy/cyclonedds/loopback.xml";
  const int seconds = smoke ? 2 : 5;
  std::string small_error, waitset_error, large_error;
  const auto small =
      run_ddsperf(PMESH_DDSPERF, config_xml, ddsperf_domain, 12, "listener", seconds, small_error);
  const auto small_waitset =
      run_ddsperf(PMESH_DDSPERF, config_xml, ddsperf_domain, 12, "waitset", seconds, waitset_error);
  const auto large = run_ddsperf(PMESH_DDSPERF, config_xml, ddsperf_domain, 614400, "listener",
                                 seconds, large_error);

  std::printf("\nTwo processes on loopback (deploy/cyclonedds/loopback.xml), microseconds:\n");
  std::printf("  %-38s %10s %10s %10s %10s\n", "", "rtt p50", "rtt p99", "1-way p50", "1-way p99");
  auto mesh_row = [](const char* what, const Measured& m) {
    print_row(what, percentile(m.rtt_us, 0.5), percentile(m.rtt_us, 0.99),
              std::to_string(m.rtt_us.size()) + " round trips, " + std::to_string(m.lost) +
                  " lost (best effort)");
  };
  mesh_row("mesh SonarScan (8 readings)", sonar_result);
  mesh_row("mesh StereoFrame 2 x 640x480 MONO8", stereo_result);
  auto ddsperf_row = [](const char* what, const std::optional<DdsperfFigure>& f,
                        const std::string& error) {
    if (f)
      print_row(what, f->p50_us, f->p99_us,
                std::to_string(f->count) + " round trips in its last second (reliable)");
    else
      std::printf("  %-38s %s\n", what, error.c_str());
  };
  ddsperf_row("ddsperf ping-pong 12 B", small, small_error);
  ddsperf_row("ddsperf ping-pong 12 B, waitset mode", small_waitset, waitset_error);
  ddsperf_row("ddsperf ping-pong 614400 B", large, large_error);
  std::fflush(stdout);
  const bool ok = !sonar_result.rtt_us.empty() && !stereo_result.rtt_us.empty() && small &&
                  small_waitset && large;
  return ok ? 0 : 1;
}
