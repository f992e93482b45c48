// The cost of DDS Security on the mesh, measured in one run between two processes on loopback:
// SonarScan and StereoFrame (2 x 640x480 MONO8) ping-pong round trips, p50 and p99, and the
// start-up of a participant plus discovery (until the first round trip comes back), each without
// security and with it (the governance of deploy/security/make-security-set: discovery and
// liveliness encrypted, data encrypted, submessages signed).
//
//   security_cost_bench            the measurement
//   security_cost_bench --smoke    a short run for CTest (label bench)
//   security_cost_bench --pong ... the echoing process; the benchmark starts it itself
// Options: --domain N (default PMESH_TEST_DOMAIN, else 200): the plain mesh's domain, the secured
// one uses N + 1. Other arguments go to Google Benchmark.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "idl/runtime/owned_sample.h"
#include "idl/service/shutdown_signal.h"
#include "tests/bench/mesh_runtime/ping_pong.h"
#include "tests/support/child_process.h"
#include "tests/support/percentile.h"
#include "tests/support/test_environment.h"

namespace pmesh::bench {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

using pmesh::testing::percentile;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

OwnedSample<pmesh_SonarScan> sonar_sample() {
  OwnedSample<pmesh_SonarScan> s;
  s->max_range_m = 5.0f;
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

// One mode of the mesh: plain or secured.
struct Mode {
  std::string name;
  int domain = 0;
  std::string security_dir;  // empty: plain

  ParticipantConfig config(const std::string& identity, const std::string& robot) const {
    ParticipantConfig c;
    c.domain_id = domain;
    c.robot = robot;
    c.security_dir = security_dir;
    c.security_identity = identity;
    return c;
  }
  std::vector<std::string> pong_argv() const {
    std::vector<std::string> argv{std::filesystem::read_symlink("/proc/self/exe").string(),
                                  "--pong", "--domain", std::to_string(domain)};
    if (!security_dir.empty()) argv.insert(argv.end(), {"--security", security_dir});
    return argv;
  }
};

struct Figures {
  std::vector<double> sonar_rtt_us, stereo_rtt_us;
  uint64_t sonar_lost = 0, stereo_lost = 0;
  std::vector<double> create_ms, first_round_trip_ms;
};

// The ping side of one mode: the pong process, this process's participant and endpoints.
class Mesh {
 public:
  // Starts the pong process and the local participant; records how long the participant took to
  // create and how long until the first SonarScan came back (start-up plus discovery).
  Mesh(const Mode& mode, Figures& figures) : pong_(mode.pong_argv()) {
    const auto start = Clock::now();
    participant_ = std::make_unique<Participant>(mode.config("bench-ping", kPingKey));
    figures.create_ms.push_back(ms_since(start));
    sonar_ = std::make_unique<PingSide<pmesh_SonarScan>>(*participant_);
    stereo_ = std::make_unique<PingSide<pmesh_StereoFrame>>(*participant_);
    auto sonar = sonar_sample();
    ok_ = sonar_->wait_for_peer(60s) && stereo_->wait_for_peer(60s);
    for (int i = 0; ok_ && i < 600 && !sonar_->round_trip(*sonar, 100ms); ++i) {
    }
    figures.first_round_trip_ms.push_back(ms_since(start));
  }
  ~Mesh() {
    stereo_.reset();
    sonar_.reset();
    participant_.reset();
    pong_.stop(std::chrono::milliseconds(2000));
  }
  bool ok() const { return ok_; }
  std::string pong_log() const { return pong_.stderr_text(); }
  PingSide<pmesh_SonarScan>& sonar() { return *sonar_; }
  PingSide<pmesh_StereoFrame>& stereo() { return *stereo_; }

 private:
  testing::ChildProcess pong_;
  std::unique_ptr<Participant> participant_;
  std::unique_ptr<PingSide<pmesh_SonarScan>> sonar_;
  std::unique_ptr<PingSide<pmesh_StereoFrame>> stereo_;
  bool ok_ = false;
};

template <typename T>
void measure(benchmark::State& state, PingSide<T>& ping, T& sample, std::vector<double>& rtt_us,
             uint64_t& lost) {
  for (int i = 0; i < 5; ++i)
    ping.round_trip(sample, 500ms);  // warm
  for (auto _ : state) {
    const auto rtt = ping.round_trip(sample, 1s);
    if (!rtt) {
      ++lost;
      state.SetIterationTime(1.0);
      continue;
    }
    state.SetIterationTime(std::chrono::duration<double>(*rtt).count());
    rtt_us.push_back(std::chrono::duration<double, std::micro>(*rtt).count());
  }
  state.counters["p50_rtt_us"] = percentile(rtt_us, 0.50);
  state.counters["p99_rtt_us"] = percentile(rtt_us, 0.99);
  state.counters["lost"] = static_cast<double>(lost);
}

int run_pong(int argc, char** argv) {
  ShutdownSignal::install();
  ParticipantConfig config;
  config.robot = kPongKey;
  config.security_identity = "bench-pong";
  for (int i = 1; i + 1 < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--domain") config.domain_id = std::atoi(argv[i + 1]);
    if (a == "--security") config.security_dir = argv[i + 1];
  }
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

// A set with the two bench identities only: both may publish and read both topics.
std::string make_bench_set() {
  const std::string dir = testing::temp_dir("security-bench-set");
  const std::string topics = "SonarScan,StereoFrame";
  const auto result = testing::run_program(
      {std::string(PMESH_SOURCE_DIR) + "/deploy/security/make-security-set", "--custom",
       "bench-ping:" + topics + ":" + topics, "--custom", "bench-pong:" + topics + ":" + topics,
       "--identity", "bench-ping", "--identity", "bench-pong", dir},
      std::chrono::seconds(120));
  if (result.exit_code != 0) {
    std::fprintf(stderr, "security_cost_bench: make-security-set failed:\n%s%s\n",
                 result.out.c_str(), result.err.c_str());
    return "";
  }
  return dir;
}

void print_row(const std::string& what, double p50, double p99, const std::string& note) {
  std::printf("  %-44s %10.1f %10.1f  %s\n", what.c_str(), p50, p99, note.c_str());
}

}  // namespace
}  // namespace pmesh::bench

int main(int argc, char** argv) {
  using namespace pmesh::bench;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--pong") return run_pong(argc, argv);
  bool smoke = false;
  int domain = std::getenv("PMESH_TEST_DOMAIN") ? std::atoi(std::getenv("PMESH_TEST_DOMAIN")) : 200;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--smoke")
      smoke = true;
    else if (a == "--domain" && i + 1 < argc)
      domain = std::atoi(argv[++i]);
    else
      rest.push_back(argv[i]);
  }
  const std::string set = make_bench_set();
  if (set.empty()) return 1;
  const std::vector<Mode> modes{{"plain", domain, ""}, {"secured", domain + 1, set}};
  std::vector<Figures> figures(modes.size());
  const int startups = smoke ? 1 : 5;
  auto sonar = sonar_sample();
  auto stereo = stereo_sample();

  // Start-up and discovery, several times per mode, alternating so that load on the machine
  // falls on both alike.
  for (int r = 0; r < startups; ++r) {
    for (std::size_t m = 0; m < modes.size(); ++m) {
      Mesh mesh(modes[m], figures[m]);
      if (!mesh.ok()) {
        std::fprintf(stderr, "security_cost_bench: %s: the pong process did not answer: %s\n",
                     modes[m].name.c_str(), mesh.pong_log().c_str());
        return 1;
      }
    }
  }

  // Round trips, one mesh per mode kept for its benchmarks.
  std::vector<std::unique_ptr<Mesh>> meshes;
  for (std::size_t m = 0; m < modes.size(); ++m) {
    meshes.push_back(std::make_unique<Mesh>(modes[m], figures[m]));
    if (!meshes.back()->ok()) return 1;
    figures[m].create_ms.pop_back();  // the figures of start-up are the ones above
    figures[m].first_round_trip_ms.pop_back();
    Mesh& mesh = *meshes.back();
    Figures& f = figures[m];
    benchmark::RegisterBenchmark(("SecurityCost/SonarScan/" + modes[m].name).c_str(),
                                 [&mesh, &f, &sonar](benchmark::State& s) {
                                   measure(s, mesh.sonar(), *sonar, f.sonar_rtt_us, f.sonar_lost);
                                 })
        ->UseManualTime()
        ->Iterations(smoke ? 50 : 3000)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("SecurityCost/StereoFrame640x480x2/" + modes[m].name).c_str(),
                                 [&mesh, &f, &stereo](benchmark::State& s) {
                                   measure(s, mesh.stereo(), *stereo, f.stereo_rtt_us,
                                           f.stereo_lost);
                                 })
        ->UseManualTime()
        ->Iterations(smoke ? 10 : 300)
        ->Unit(benchmark::kMicrosecond);
  }
  int bench_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&bench_argc, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  meshes.clear();

  std::printf("\nDDS Security cost, two processes on loopback (deploy/cyclonedds/loopback.xml):\n");
  std::printf("  %-44s %10s %10s\n", "round trip, microseconds", "p50", "p99");
  bool ok = true;
  for (std::size_t m = 0; m < modes.size(); ++m) {
    const Figures& f = figures[m];
    ok = ok && !f.sonar_rtt_us.empty() && !f.stereo_rtt_us.empty();
    print_row("SonarScan (8 readings), " + modes[m].name, percentile(f.sonar_rtt_us, 0.5),
              percentile(f.sonar_rtt_us, 0.99),
              std::to_string(f.sonar_rtt_us.size()) + " round trips, " +
                  std::to_string(f.sonar_lost) + " lost");
    print_row("StereoFrame 2 x 640x480 MONO8, " + modes[m].name, percentile(f.stereo_rtt_us, 0.5),
              percentile(f.stereo_rtt_us, 0.99),
              std::to_string(f.stereo_rtt_us.size()) + " round trips, " +
                  std::to_string(f.stereo_lost) + " lost");
  }
  std::printf("  %-44s %10s %10s\n", "start-up, milliseconds (median, max)", "median", "max");
  for (std::size_t m = 0; m < modes.size(); ++m) {
    const Figures& f = figures[m];
    const auto max_of = [](const std::vector<double>& v) {
      return v.empty() ? NAN : *std::max_element(v.begin(), v.end());
    };
    print_row("participant creation, " + modes[m].name, percentile(f.create_ms, 0.5),
              max_of(f.create_ms), std::to_string(f.create_ms.size()) + " runs");
    print_row("start-up + discovery to 1st round trip, " + modes[m].name,
              percentile(f.first_round_trip_ms, 0.5), max_of(f.first_round_trip_ms),
              "pong process started at the same moment");
  }
  std::fflush(stdout);
  return ok ? 0 : 1;
}
