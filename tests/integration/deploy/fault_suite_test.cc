// The end-to-end fault suite: the sim profile brought up with `pioneer-mesh up` (plus the
// dashboard), driven in the corridor world for 90 simulated seconds in all, while each service
// is SIGKILLed mid-run and started again with `pioneer-mesh start`. Judged from SimTruth (the
// robot's true motion, collisions), RobotState (the bridge's link) and ControllerTrace:
//   fuzzy-controller: the bridge's command timeout stops the robot, which drives again after;
//   sip-bridge:       the simulator stops the robot (the connection dropped; frozen with SIGSTOP
//                     instead, its watchdog does); the new bridge closes the loop;
//   pioneer-dashboard: nothing else notices (no stop, bridge and controller untouched);
//   pioneer-sim:      the bridge reports the link lost, and reconnects when it is back.
// In every case `status` shows the killed service down, the kill-to-safe time is printed, and
// the run has no collision. The stereo-depth case (the controller falls back to the sonar
// front, and uses stereo again after the restart) runs when the simulator has a camera.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <memory>
#include <optional>
#include <regex>
#include <string>

#include "idl/runtime/reader.h"
#include "launcher.h"
#include "tests/support/test_environment.h"

namespace pmesh::testing {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr double kTotalSimSeconds = 90;

// What the test sees of the mesh, updated by pump().
struct MeshView {
  double sim_time = -1;   // of the current simulator run
  double sim_offset = 0;  // simulated seconds of the simulator runs before it
  float v = 0, omega = 0;
  uint32_t collisions = 0;  // of the current simulator run
  uint32_t collisions_before = 0;
  double min_clearance = 1e9;
  int link = -1;  // RobotState.link, -1 before any
  bool command_timeout = false;
  int stopped_traces = 0;  // ControllerTrace samples in MODE_STOPPED since reset
  uint64_t traces = 0;
  int front_source = -1;  // ControllerTrace.front_source of the last step

  double total_sim() const { return sim_offset + std::max(sim_time, 0.0); }
  bool robot_still() const { return std::fabs(v) < 0.02f && std::fabs(omega) < 0.05f; }
  bool robot_driving() const { return v > 0.08f; }
};

class FaultSuite : public ::testing::Test {
 protected:
  FaultSuite()
      : mesh_(temp_dir("fault-suite"), {"PMESH_STATUS_WAIT=1"}),
        participant_(test_participant_config(kRobot)),
        truth_(participant_, {.qos = std::nullopt, .robot = kRobot}),
        state_(participant_, {.qos = std::nullopt, .robot = kRobot}),
        trace_(participant_, {.qos = std::nullopt, .robot = kRobot}) {}

  static constexpr const char* kRobot = "fault-suite";

  // Takes what arrived for up to `slice`.
  void pump(std::chrono::milliseconds slice = 50ms) {
    truth_.take_each(
        [&](const pmesh_SimTruth& t, const dds_sample_info_t&) {
          if (t.sim_time_s + 1.0 < view_.sim_time) {  // a new simulator run started from 0
            view_.sim_offset += view_.sim_time;
            view_.collisions_before += view_.collisions;
            view_.collisions = 0;
          }
          view_.sim_time = t.sim_time_s;
          view_.v = t.v_mps;
          view_.omega = t.omega_radps;
          view_.collisions = std::max(view_.collisions, t.collision_count);
          view_.min_clearance = std::min(view_.min_clearance, static_cast<double>(t.clearance_m));
        },
        slice);
    state_.take_each([&](const pmesh_RobotState& s, const dds_sample_info_t&) {
      view_.link = s.link;
      view_.command_timeout = s.command_timeout;
    });
    trace_.take_each([&](const pmesh_ControllerTrace& c, const dds_sample_info_t&) {
      ++view_.traces;
      if (c.mode == pmesh_MODE_STOPPED) ++view_.stopped_traces;
      view_.front_source = c.front_source;
    });
  }

  // Pumps until `done` holds; false after `guard` of wall time (a failure guard, not a figure).
  bool pump_until(const std::function<bool()>& done, std::chrono::seconds guard = 90s) {
    const auto until = Clock::now() + guard;
    while (Clock::now() < until) {
      pump();
      if (done()) return true;
    }
    return false;
  }

  void run_sim_for(double sim_seconds) {
    const double until = view_.total_sim() + sim_seconds;
    ASSERT_TRUE(pump_until([&] { return view_.total_sim() >= until; }))
        << "simulated time stopped at " << view_.total_sim();
  }

  // A SIGKILL, and the `status` started right after it.
  struct Kill {
    std::string service;
    Clock::time_point at;
    double sim_at = 0;
    std::unique_ptr<ChildProcess> status;
  };

  Kill kill_service(const std::string& service) {
    const int pid = mesh_.pid(service);
    EXPECT_GT(pid, 1) << service << " has no pid file";
    Kill k{service, Clock::now(), view_.total_sim(), nullptr};
    killed_at_ = seconds_of_day_now();
    ::kill(pid, SIGKILL);
    k.status = mesh_.start({"status"});
    return k;
  }

  // Waits for that `status` (pumping meanwhile): it shows the service down, no heartbeat.
  void check_status(Kill& k) {
    std::optional<int> code;
    ASSERT_TRUE(pump_until([&] { return (code = k.status->wait(1ms)).has_value(); }));
    const double status_s = std::chrono::duration<double>(Clock::now() - k.at).count();
    const std::string out = k.status->stdout_text();
    const auto at = out.find("\n" + k.service + " ");
    ASSERT_NE(at, std::string::npos) << out;
    const std::string line = out.substr(at + 1, out.find('\n', at + 1) - at - 1);
    EXPECT_NE(line.find(" down "), std::string::npos) << line;
    EXPECT_NE(line.find(" none"), std::string::npos) << "a heartbeat still seen: " << line;
    EXPECT_EQ(*code, 3) << out;
    // When status looked at the processes (its "processes checked at HH:MM:SS.mmm" line).
    double checked_after = -1;
    static const std::regex checked("processes checked at ([0-9]+):([0-9]+):([0-9.]+)");
    std::smatch m;
    if (std::regex_search(out, m, checked))
      checked_after = std::stod(m[1]) * 3600 + std::stod(m[2]) * 60 + std::stod(m[3]) - killed_at_;
    std::printf(
        "  %s: SIGKILL; `status` (started at once) saw it down %.2f s after the kill "
        "(heartbeat period 1 s), no heartbeat either; done %.2f s after the kill\n",
        k.service.c_str(), checked_after, status_s);
  }

  // Local time of day in seconds, as `date +%T.%3N` prints it.
  static double seconds_of_day_now() {
    const auto now = std::chrono::system_clock::now();
    const std::time_t t = std::chrono::system_clock::to_time_t(now);
    std::tm local{};
    localtime_r(&t, &local);
    const double frac =
        std::chrono::duration<double>(now.time_since_epoch()).count() - static_cast<double>(t);
    return local.tm_hour * 3600 + local.tm_min * 60 + local.tm_sec + frac;
  }

  void start(const std::string& service) {
    const RunResult r = mesh_.run({"start", service});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  }

  void print_safe(const Kill& k, const std::string& what, bool sim_time_runs = true) {
    const double wall = std::chrono::duration<double>(Clock::now() - k.at).count();
    if (sim_time_runs)
      std::printf("  %s: kill-to-safe %.2f s wall, %.2f s simulated (%s)\n", k.service.c_str(),
                  wall, view_.total_sim() - k.sim_at, what.c_str());
    else
      std::printf("  %s: kill-to-safe %.2f s wall (%s)\n", k.service.c_str(), wall, what.c_str());
  }

  Launcher mesh_;
  Participant participant_;
  Reader<pmesh_SimTruth> truth_;
  Reader<pmesh_RobotState> state_;
  Reader<pmesh_ControllerTrace> trace_;
  MeshView view_;
  double killed_at_ = 0;
};

TEST_F(FaultSuite, EachServiceKilledAndRestartedInTheCorridorWithoutACollision) {
  const std::string domain = std::to_string(test_domain());
  const RunResult up = mesh_.run({"up", "sim", "--domain", domain, "--robot", kRobot, "--set",
                                  "port=" + std::to_string(40000 + 10 * test_domain() + 9), "--set",
                                  "sim_extra=--speed 2 --seed 1"});
  ASSERT_EQ(up.exit_code, 0) << up.out << up.err;
  std::printf("%s", up.out.c_str());
  const RunResult dash = mesh_.run({"start", "pioneer-dashboard"});
  ASSERT_EQ(dash.exit_code, 0) << dash.out << dash.err;
  const bool stereo = up.out.find("started stereo-depth") != std::string::npos;
  if (!stereo) std::printf("  stereo-depth kill case: not run, the simulator has no camera yet\n");

  // Under way first.
  ASSERT_TRUE(pump_until([&] { return view_.total_sim() > 8 && view_.robot_driving(); }))
      << "the robot never drove; sim time " << view_.total_sim();

  if (stereo) {  // stereo-depth: the front distance falls back to the forward sonars, no stop.
    SCOPED_TRACE("stereo-depth");
    ASSERT_TRUE(pump_until([&] { return view_.front_source == pmesh_SOURCE_STEREO; }))
        << "the controller never used stereo";
    view_.stopped_traces = 0;
    Kill k = kill_service("stereo-depth");
    ASSERT_TRUE(pump_until([&] { return view_.front_source == pmesh_SOURCE_SONAR; }))
        << "the controller did not fall back to the sonar front";
    print_safe(k, "the controller's front distance from the sonars");
    check_status(k);
    EXPECT_EQ(view_.stopped_traces, 0) << "the controller stopped instead of using the sonars";
    start("stereo-depth");
    ASSERT_TRUE(pump_until([&] { return view_.front_source == pmesh_SOURCE_STEREO; }))
        << "the controller did not use stereo again";
    run_sim_for(5);
  }

  {  // fuzzy-controller: the bridge's command timeout (0.5 s) stops the robot.
    SCOPED_TRACE("fuzzy-controller");
    ASSERT_TRUE(pump_until([&] { return view_.robot_driving(); }));
    Kill k = kill_service("fuzzy-controller");
    ASSERT_TRUE(pump_until([&] { return view_.robot_still() && view_.command_timeout; }))
        << "the robot did not stop after the controller died";
    print_safe(k, "robot still, bridge command_timeout set");
    check_status(k);
    start("fuzzy-controller");
    ASSERT_TRUE(pump_until([&] { return view_.robot_driving(); })) << "did not drive again";
  }
  run_sim_for(5);

  {  // sip-bridge: the simulator's watchdog stops the robot; the new bridge reconnects.
    SCOPED_TRACE("sip-bridge");
    ASSERT_TRUE(pump_until([&] { return view_.robot_driving(); }));
    Kill k = kill_service("sip-bridge");
    ASSERT_TRUE(pump_until([&] { return view_.robot_still(); }))
        << "the simulator did not stop the robot";
    print_safe(k, "robot still: the simulator stops it when the bridge's connection drops");
    check_status(k);
    view_.link = -1;
    start("sip-bridge");
    ASSERT_TRUE(pump_until([&] { return view_.link == pmesh_LINK_CONNECTED; }))
        << "the restarted bridge did not connect";
    ASSERT_TRUE(pump_until([&] { return view_.robot_driving(); })) << "the loop did not close";
  }
  run_sim_for(5);

  {  // sip-bridge frozen (SIGSTOP): its connection stays open and silent, so the simulator's
     // watchdog (2 simulated s without a command) is what stops the robot.
    SCOPED_TRACE("sip-bridge frozen");
    ASSERT_TRUE(pump_until([&] { return view_.robot_driving(); }));
    const int pid = mesh_.pid("sip-bridge");
    ASSERT_GT(pid, 1);
    Kill k{"sip-bridge (SIGSTOP)", Clock::now(), view_.total_sim(), nullptr};
    ::kill(pid, SIGSTOP);
    const bool stopped = pump_until([&] { return view_.robot_still(); });
    ::kill(pid, SIGCONT);
    ASSERT_TRUE(stopped) << "the simulator's watchdog did not stop the robot";
    print_safe(k, "robot still by the simulator's 2 s watchdog");
    ASSERT_TRUE(pump_until([&] {
      return view_.link == pmesh_LINK_CONNECTED && view_.robot_driving();
    })) << "the loop did not close again after SIGCONT";
  }
  run_sim_for(5);

  {  // pioneer-dashboard: nothing else notices.
    SCOPED_TRACE("pioneer-dashboard");
    const int bridge = mesh_.pid("sip-bridge"), controller = mesh_.pid("fuzzy-controller");
    view_.stopped_traces = 0;
    const uint64_t traces = view_.traces;
    Kill k = kill_service("pioneer-dashboard");
    check_status(k);
    run_sim_for(4);
    EXPECT_EQ(view_.stopped_traces, 0) << "the controller stopped when the dashboard died";
    EXPECT_GT(view_.traces, traces);
    EXPECT_EQ(mesh_.pid("sip-bridge"), bridge);
    EXPECT_EQ(mesh_.pid("fuzzy-controller"), controller);
    EXPECT_EQ(view_.link, pmesh_LINK_CONNECTED);
    std::printf(
        "  pioneer-dashboard: kill-to-safe n/a (nothing to make safe); the controller "
        "went on without a stop, the bridge stayed connected\n");
    start("pioneer-dashboard");
  }
  run_sim_for(5);

  {  // pioneer-sim: the bridge reports the link lost and reconnects when it is back.
    SCOPED_TRACE("pioneer-sim");
    ASSERT_EQ(view_.link, pmesh_LINK_CONNECTED);
    Kill k = kill_service("pioneer-sim");
    ASSERT_TRUE(pump_until([&] { return view_.link == pmesh_LINK_RECONNECTING; }))
        << "the bridge did not report the link lost";
    print_safe(k, "the bridge reports the link lost (RECONNECTING)", false);
    check_status(k);
    start("pioneer-sim");
    ASSERT_TRUE(pump_until([&] { return view_.link == pmesh_LINK_CONNECTED; }))
        << "the bridge did not reconnect to the restarted simulator";
    std::printf("  pioneer-sim: the bridge reconnected %.2f s (wall) after the kill\n",
                std::chrono::duration<double>(Clock::now() - k.at).count());
    ASSERT_TRUE(pump_until([&] { return view_.robot_driving(); })) << "the loop did not close";
  }

  // The rest of the 90 simulated seconds, then the verdict.
  if (view_.total_sim() < kTotalSimSeconds) run_sim_for(kTotalSimSeconds - view_.total_sim());
  const uint32_t collisions = view_.collisions_before + view_.collisions;
  std::printf(
      "fault suite: %.1f simulated s in the corridor, %u collisions, min clearance %.3f m\n",
      view_.total_sim(), collisions, view_.min_clearance);
  EXPECT_GE(view_.total_sim(), kTotalSimSeconds);
  EXPECT_EQ(collisions, 0u);

  const RunResult down = mesh_.run({"down"});
  EXPECT_EQ(down.exit_code, 0) << down.out << down.err;
}

}  // namespace
}  // namespace pmesh::testing
