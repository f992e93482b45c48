// How much CPU a live pioneer-dashboard takes: it runs in a pseudo-terminal (100x30, as in a
// terminal window) at its default refresh against a publisher set like the demo's (sonar, stereo,
// controller trace, wheel command, robot state and ground truth at their nominal rates, five
// heartbeats), with values that change so every frame redraws. CPU time is the child's
// utime + stime from /proc/<pid>/stat over the measurement window, after a warm-up.
// Prints the figure; exits non-zero only when the measurement itself failed (no threshold).
#include <pty.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "idl/runtime/writer.h"
#include "tests/support/test_environment.h"

namespace {

using namespace std::chrono_literals;

// The demo's topics for one robot, at their nominal rates, with moving values.
class LiveishMesh {
 public:
  LiveishMesh(int domain, const std::string& robot)
      : participant_(config(domain, robot)),
        sonar_(participant_),
        stereo_(participant_),
        trace_(participant_),
        command_(participant_),
        state_(participant_),
        truth_(participant_),
        status_(participant_) {
    thread_ = std::thread([this] { run(); });
  }
  ~LiveishMesh() {
    stop_ = true;
    thread_.join();
  }

 private:
  static pmesh::ParticipantConfig config(int domain, const std::string& robot) {
    pmesh::ParticipantConfig c;
    c.domain_id = domain;
    c.robot = robot;
    return c;
  }

  void run() {
    auto next = std::chrono::steady_clock::now();
    for (int tick = 0; !stop_; ++tick) {
      const float t = static_cast<float>(tick) * 0.1f;
      publish_10hz(t);
      if (tick % 2 == 0) publish_stereo(t);
      if (tick % 10 == 0) publish_heartbeats(t);
      next += 100ms;
      std::this_thread::sleep_until(next);
    }
  }

  void publish_10hz(float t) {
    std::vector<pmesh_SonarReading> readings(8);
    for (int i = 0; i < 8; ++i) {
      auto& r = readings[static_cast<std::size_t>(i)];
      r.index = static_cast<uint8_t>(i);
      r.range_m = 1.5f + std::sin(t + static_cast<float>(i)) * 1.2f;
      r.echo = true;
    }
    pmesh_SonarScan scan{};
    scan.max_range_m = 5.0f;
    pmesh::borrow_into(scan.readings, std::span(readings));
    sonar_.write(scan);

    pmesh_ControllerTrace trace{};
    trace.left_front_m = readings[1].range_m;
    trace.right_front_m = readings[6].range_m;
    trace.front_m = 2.0f + std::sin(t);
    trace.front_source = pmesh_SOURCE_STEREO;
    trace.left_front_source = trace.right_front_source = pmesh_SOURCE_SONAR;
    trace.left_mps = 0.3f + 0.05f * std::sin(t);
    trace.right_mps = 0.3f - 0.05f * std::sin(t);
    trace.mode = pmesh_MODE_NORMAL;
    trace_.write(trace);

    pmesh_WheelCommand command{};
    command.left_mps = trace.left_mps;
    command.right_mps = trace.right_mps;
    pmesh::set_text(command.source, "fuzzy-controller");
    command_.write(command);

    pmesh_RobotState state{};
    state.link = pmesh_LINK_CONNECTED;
    state.x_m = t * 0.3;
    state.v_left_mps = command.left_mps * 0.95f;
    state.v_right_mps = command.right_mps * 0.95f;
    state.battery_v = 12.6f;
    state.sips_received = static_cast<uint32_t>(t * 10);
    state_.write(state);

    pmesh_SimTruth truth{};
    truth.sim_time_s = t;
    truth.x_m = state.x_m;
    truth.clearance_m = 0.8f + std::sin(t) * 0.3f;
    truth_.write(truth);
  }

  void publish_stereo(float t) {
    pmesh_StereoObstacle o{};
    o.obstacle = true;
    o.front_distance_m = 2.0f + std::sin(t);
    o.contour_points = 400;
    o.matched_points = 150;
    stereo_.write(o);
  }

  void publish_heartbeats(float t) {
    for (const char* name :
         {"pioneer-sim", "sip-bridge", "stereo-depth", "fuzzy-controller", "experiment"}) {
      pmesh_ServiceStatus s{};
      pmesh::set_text(s.service, name);
      s.state = pmesh_SERVICE_RUNNING;
      s.uptime_s = t;
      status_.write(s);
    }
  }

  pmesh::Participant participant_;
  pmesh::Writer<pmesh_SonarScan> sonar_;
  pmesh::Writer<pmesh_StereoObstacle> stereo_;
  pmesh::Writer<pmesh_ControllerTrace> trace_;
  pmesh::Writer<pmesh_WheelCommand> command_;
  pmesh::Writer<pmesh_RobotState> state_;
  pmesh::Writer<pmesh_SimTruth> truth_;
  pmesh::Writer<pmesh_ServiceStatus> status_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// utime + stime of `pid`, in clock ticks; -1 when it cannot be read.
long long cpu_ticks(pid_t pid) {
  const std::string path = "/proc/" + std::to_string(pid) + "/stat";
  FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return -1;
  char buf[1024] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  const std::string text(buf, n);
  const auto close = text.rfind(')');  // the command name may contain spaces
  if (close == std::string::npos) return -1;
  std::istringstream rest(text.substr(close + 2));
  std::string field;
  long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) utime = std::stoll(field);
    if (i == 15) stime = std::stoll(field);
  }
  return utime + stime;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 20;
  double warmup = 3;
  double refresh = 4;
  int domain = pmesh::testing::test_domain();
  CLI::App app{"dashboard_cpu_cost: CPU share of a live pioneer-dashboard"};
  app.add_option("--seconds", seconds, "Measurement window")->capture_default_str();
  app.add_option("--warmup", warmup, "Seconds before measuring (discovery, first frames)")
      ->capture_default_str();
  app.add_option("--refresh", refresh, "The dashboard's --refresh")->capture_default_str();
  app.add_option("--domain", domain, "DDS domain")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const std::string robot = "cpu-cost-robot";
  LiveishMesh mesh(domain, robot);

  winsize ws{};
  ws.ws_row = 30;
  ws.ws_col = 100;
  int master = -1;
  const std::string dashboard = pmesh::testing::program("pioneer-dashboard");
  const pid_t pid = forkpty(&master, nullptr, nullptr, &ws);
  if (pid < 0) {
    std::perror("forkpty");
    return 2;
  }
  if (pid == 0) {
    setenv("TERM", "xterm-256color", 1);
    const std::string d = std::to_string(domain);
    const std::string r = std::to_string(refresh);
    execl(dashboard.c_str(), dashboard.c_str(), "--robot", robot.c_str(), "--domain", d.c_str(),
          "--refresh", r.c_str(), static_cast<char*>(nullptr));
    std::perror("exec pioneer-dashboard");
    _exit(127);
  }
  // The terminal side: read everything the dashboard draws (a terminal would), count it.
  std::atomic<long long> bytes{0};
  std::atomic<bool> reading{true};
  std::thread reader([&] {
    char buf[4096];
    while (reading) {
      const ssize_t n = read(master, buf, sizeof buf);
      if (n <= 0) break;
      bytes += n;
    }
  });

  std::this_thread::sleep_for(std::chrono::duration<double>(warmup));
  const long long ticks0 = cpu_ticks(pid);
  const long long bytes0 = bytes.load();
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  const long long ticks1 = cpu_ticks(pid);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const long long drawn = bytes.load() - bytes0;

  // Quit as a user would, then reap.
  const char q = 'q';
  if (write(master, &q, 1) != 1) kill(pid, SIGTERM);
  int status = 0;
  for (int i = 0; i < 100 && waitpid(pid, &status, WNOHANG) == 0; ++i)
    std::this_thread::sleep_for(50ms);
  if (waitpid(pid, &status, WNOHANG) == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
  }
  reading = false;
  close(master);
  reader.join();

  if (ticks0 < 0 || ticks1 < 0 || drawn == 0) {
    std::fprintf(stderr, "measurement failed: cpu ticks %lld -> %lld, %lld bytes drawn\n", ticks0,
                 ticks1, drawn);
    return 1;
  }
  const double cpu_s =
      static_cast<double>(ticks1 - ticks0) / static_cast<double>(sysconf(_SC_CLK_TCK));
  std::printf(
      "pioneer-dashboard at %.1f Hz, 100x30, full publisher set: CPU %.3f s over %.1f s = %.2f%% "
      "of one core; "
      "%.0f bytes/s to the terminal; exit %s\n",
      refresh, cpu_s, wall, 100.0 * cpu_s / wall, static_cast<double>(drawn) / wall,
      WIFEXITED(status) ? std::to_string(WEXITSTATUS(status)).c_str() : "by signal");
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : 1;
}
