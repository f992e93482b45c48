// The whole loop with stereo live: pioneer-sim (corridor world, its camera on) + sip-bridge +
// stereo-depth (on the rig's true calibration, written by pioneer-sim first, and the rig's
// mount) + fuzzy-controller (stereo on). Judged from the simulator's truth (SimTruth: no
// collision) and the controller's trace (ControllerTrace: stereo fed the front for most steps
// while stereo-depth ran). Mid-run stereo-depth is SIGKILLed: the controller must fall back to
// the sonar front (the stale stereo result is refused) and keep avoiding; restarted, stereo is
// used again. Phases are switched on simulated time; wall clocks are failure guards only.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "idl/runtime/clock.h"
#include "idl/runtime/reader.h"
#include "idl/runtime/topic.h"
#include "tests/support/child_process.h"
#include "tests/support/percentile.h"
#include "tests/support/test_environment.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;

// As long as the sonar-only loop (closed_loop_test): enough to pass the corridor's obstacles.
constexpr double kSimSeconds = 60;
constexpr double kKillAt = 30;     // simulated s: stereo-depth is SIGKILLed here
constexpr double kSonarOnly = 10;  // simulated s without stereo-depth before it is restarted
// Real time, not faster: the controller ages stereo results on the wall clock (0.5 s), so the
// camera and stereo-depth must keep up in wall time; at --speed 1 they have half the work per
// wall second. They still need the CPU: on the shared 2-core machine at a load average of 6 to 8
// the camera took 154 to 286 ms of wall time a pair (6.7 ms of CPU), dropped most frames, and
// the results that came arrived stale, so the stereo share fell below half (see the report).
constexpr const char* kSpeed = "1";

// Every sample, whatever the publisher's history: the test pairs results with the truth.
template <MeshSample T>
QosSettings keep_all(Participant& participant) {
  QosSettings q = Topic<T>(participant).qos();
  q.history_depth = 0;
  q.deadline.reset();
  return q;
}

struct TruthPoint {
  int64_t stamp_ns;
  double sim_time_s;
  bool front_obstacle;
  float front_distance_m;
};

// The truth sample nearest in wall time to `stamp_ns` (truth is stamped when published, the
// camera's frames with the wall time of their exposure); null when none is within 50 ms.
const TruthPoint* nearest_truth(const std::vector<TruthPoint>& truth, int64_t stamp_ns,
                                int64_t max_gap_ns = 50'000'000) {
  auto it = std::lower_bound(truth.begin(), truth.end(), stamp_ns,
                             [](const TruthPoint& t, int64_t s) { return t.stamp_ns < s; });
  const TruthPoint* best = nullptr;
  if (it != truth.end()) best = &*it;
  if (it != truth.begin() &&
      (!best || stamp_ns - std::prev(it)->stamp_ns < best->stamp_ns - stamp_ns))
    best = &*std::prev(it);
  if (!best || std::llabs(best->stamp_ns - stamp_ns) > max_gap_ns) return nullptr;
  return best;
}

double sim_time_at(const std::vector<TruthPoint>& truth, int64_t stamp_ns) {
  const TruthPoint* t = nearest_truth(truth, stamp_ns, INT64_MAX);
  return t ? t->sim_time_s : -1;
}

using pmesh::testing::percentile;

std::vector<std::string> stereo_depth_argv(const std::string& domain, const std::string& robot,
                                           const std::string& calibration) {
  // The simulated rig's mount (sim_ode/README.md, camera): the left camera's centre is 0.2 m
  // ahead, 0.06 m left (half the baseline), 0.45 m high, pitched 4 degrees down.
  return {testing::program("stereo-depth"),
          "--domain",
          domain,
          "--robot",
          robot,
          "--calibration",
          calibration,
          "--camera-height",
          "0.45",
          "--camera-forward",
          "0.2",
          "--camera-lateral",
          "0.06",
          "--camera-pitch",
          "4"};
}

TEST(ClosedLoopStereo, StereoFeedsTheFrontNoCollisionAndSonarTakesOverWhenStereoDies) {
  const std::string robot = "closed-loop-stereo";
  const std::string domain = std::to_string(testing::test_domain());
  const std::string dir = testing::temp_dir("closed-loop-stereo");
  const std::string world = std::string(PMESH_SOURCE_DIR) + "/sim_ode/worlds/corridor.yaml";
  const std::string calibration = dir + "/camera.yaml";

  const testing::RunResult cal =
      testing::run_program({testing::program("pioneer-sim"), "--world", world,
                            "--write-camera-calibration", calibration});
  ASSERT_EQ(cal.exit_code, 0) << cal.err;

  Participant participant(testing::test_participant_config(robot));
  Reader<pmesh_SimTruth> truth_reader(
      participant, {.qos = keep_all<pmesh_SimTruth>(participant), .robot = robot});
  Reader<pmesh_ControllerTrace> trace_reader(
      participant, {.qos = keep_all<pmesh_ControllerTrace>(participant), .robot = robot});
  Reader<pmesh_StereoObstacle> obstacle_reader(
      participant, {.qos = keep_all<pmesh_StereoObstacle>(participant), .robot = robot});

  testing::ChildProcess sim({testing::program("pioneer-sim"), "--domain", domain, "--robot", robot,
                             "--world", world, "--port", "0", "--speed", kSpeed, "--duration",
                             std::to_string(kSimSeconds), "--seed", "1", "--trajectory-png",
                             dir + "/trajectory.png"});
  ASSERT_TRUE(sim.wait_for_output("pioneer-sim ready: arcos ", 30s)) << sim.stderr_text();
  const std::string out = sim.stdout_text();
  const auto at = out.find("pioneer-sim ready: arcos ");
  const std::string address = out.substr(at + 25, out.find('\n', at) - at - 25);

  std::optional<testing::ChildProcess> stereo;
  stereo.emplace(stereo_depth_argv(domain, robot, calibration));
  testing::ChildProcess bridge(
      {testing::program("sip-bridge"), "--domain", domain, "--robot", robot, "--tcp", address});
  testing::ChildProcess controller(
      {testing::program("fuzzy-controller"), "--domain", domain, "--robot", robot});

  std::vector<TruthPoint> truth;
  uint32_t collisions = 0;
  double min_clearance = 1e9, start_x = 0, max_x = -1e9;
  float distance_at_kill = 0, distance_at_restart = 0, distance = 0;

  // Controller steps per phase: while stereo-depth runs (up, from its first result), after the
  // kill, after the restart.
  enum Phase { kStarting, kUp, kKilled, kRestarted };
  Phase phase = kStarting;
  int steps_up = 0, stereo_up = 0, steps_restarted = 0, stereo_restarted = 0, steps_all = 0,
      stereo_all = 0, stereo_while_killed_after_fallback = 0;
  int obstacles_received = 0, obstacles_with_distance = 0, disagree_truth = 0;
  // Why the front was not from stereo while stereo-depth ran: its result was stale (older than
  // the controller's stereo deadline), it saw nothing in range, or something else.
  int stale_up = 0, nothing_up = 0;
  std::vector<double> errors;  // |stereo - truth| front distance, metres
  std::vector<double> signed_errors;
  // Every pair, for looking into the error (sim time, truth, stereo, disparity, cluster size).
  std::ofstream pairs(dir + "/front_pairs.csv");
  pairs << "sim_time_s,truth_m,stereo_m,disparity_px,matched_points\n";
  int64_t kill_wall_ns = 0, fallback_stamp_ns = 0;
  std::chrono::steady_clock::time_point kill_steady, fallback_steady;
  double kill_sim = -1, restart_sim = -1;
  int64_t restart_wall_ns = 0;
  std::optional<int64_t> stereo_again_stamp_ns;
  std::vector<pmesh_StereoObstacle> pending;  // results waiting for their truth to arrive

  std::optional<int> sim_exit;
  const auto until = std::chrono::steady_clock::now() + 300s;  // failure guard only
  while (!sim_exit && std::chrono::steady_clock::now() < until) {
    truth_reader.take_each(
        [&](const pmesh_SimTruth& t, const dds_sample_info_t&) {
          if (truth.empty()) start_x = t.x_m;
          truth.push_back({t.stamp_ns, t.sim_time_s, t.front_obstacle, t.front_distance_m});
          max_x = std::max(max_x, t.x_m);
          min_clearance = std::min(min_clearance, static_cast<double>(t.clearance_m));
          collisions = std::max(collisions, t.collision_count);
          distance = t.distance_travelled_m;
        },
        20ms);
    obstacle_reader.take_each([&](const pmesh_StereoObstacle& o, const dds_sample_info_t&) {
      ++obstacles_received;
      if (phase == kStarting) phase = kUp;
      pending.push_back(o);
    });
    // Pair results with the truth once truth has been received past their exposure.
    while (!pending.empty() && !truth.empty() &&
           truth.back().stamp_ns > pending.front().stamp_ns + 60'000'000) {
      const pmesh_StereoObstacle& o = pending.front();
      const TruthPoint* t = nearest_truth(truth, o.stamp_ns);
      if (t && o.obstacle && !o.too_near) {
        ++obstacles_with_distance;
        if (t->front_obstacle) {
          errors.push_back(std::abs(o.front_distance_m - t->front_distance_m));
          signed_errors.push_back(o.front_distance_m - t->front_distance_m);
          pairs << t->sim_time_s << ',' << t->front_distance_m << ',' << o.front_distance_m << ','
                << o.disparity_px << ',' << o.matched_points << '\n';
        } else {
          ++disagree_truth;
        }
      }
      pending.erase(pending.begin());
    }
    trace_reader.take_each([&](const pmesh_ControllerTrace& c, const dds_sample_info_t&) {
      const bool from_stereo = c.front_source == pmesh_SOURCE_STEREO;
      ++steps_all;
      stereo_all += from_stereo;
      if ((phase == kUp || phase == kRestarted) && !from_stereo) {
        stale_up += std::strstr(c.reason, "stereo stale") != nullptr;
        nothing_up += std::strstr(c.reason, "stereo sees nothing") != nullptr;
      }
      if (phase == kUp) {
        ++steps_up;
        stereo_up += from_stereo;
      } else if (phase == kKilled && c.stamp_ns > kill_wall_ns) {
        const bool stale = std::strstr(c.reason, "stereo stale") != nullptr;
        if (fallback_stamp_ns == 0 && c.front_source == pmesh_SOURCE_SONAR && stale) {
          fallback_stamp_ns = c.stamp_ns;
          fallback_steady = std::chrono::steady_clock::now();
        } else if (fallback_stamp_ns != 0 && from_stereo) {
          ++stereo_while_killed_after_fallback;
        }
      } else if (phase == kRestarted && c.stamp_ns > restart_wall_ns) {
        ++steps_restarted;
        stereo_restarted += from_stereo;
        if (from_stereo && !stereo_again_stamp_ns) stereo_again_stamp_ns = c.stamp_ns;
      }
    });

    const double now_sim = truth.empty() ? 0 : truth.back().sim_time_s;
    if (phase == kUp && now_sim >= kKillAt) {
      stereo->signal(SIGKILL);
      kill_wall_ns = now_ns();
      kill_steady = std::chrono::steady_clock::now();
      kill_sim = now_sim;
      distance_at_kill = distance;
      stereo->wait(5s);
      stereo.reset();
      phase = kKilled;
    } else if (phase == kKilled && fallback_stamp_ns != 0 && now_sim >= kill_sim + kSonarOnly) {
      restart_sim = now_sim;
      restart_wall_ns = now_ns();
      distance_at_restart = distance;
      stereo.emplace(stereo_depth_argv(domain, robot, calibration));
      phase = kRestarted;
    }
    sim_exit = sim.wait(1ms);
  }
  ASSERT_TRUE(sim_exit) << "the simulator did not finish its " << kSimSeconds << " s";
  EXPECT_EQ(*sim_exit, 0) << sim.stderr_text();
  EXPECT_TRUE(bridge.running()) << bridge.stderr_text();
  EXPECT_TRUE(controller.running()) << controller.stderr_text();
  ASSERT_FALSE(truth.empty()) << "no SimTruth received";
  if (stereo) {
    EXPECT_TRUE(stereo->running()) << stereo->stderr_text();
  }

  const auto share = [](int part, int whole) { return whole ? 100.0 * part / whole : 0.0; };
  const double fallback_sim =
      fallback_stamp_ns ? sim_time_at(truth, fallback_stamp_ns) - kill_sim : -1;
  const double fallback_wall =
      fallback_stamp_ns ? std::chrono::duration<double>(fallback_steady - kill_steady).count() : -1;
  const double again_sim =
      stereo_again_stamp_ns ? sim_time_at(truth, *stereo_again_stamp_ns) - restart_sim : -1;
  std::printf(
      "closed loop, stereo live, corridor, %.1f simulated s: progress along x %.2f m, distance "
      "%.2f m, min clearance %.3f m, collisions %u (picture %s/trajectory.png, pairs "
      "front_pairs.csv)\n"
      "  stereo front share: %.1f %% of %d steps while stereo-depth ran (before the kill), %.1f %% "
      "of %d after the restart, %.1f %% of all %d steps\n"
      "  StereoObstacle received: %d (%d with a front distance; %d of those where the truth "
      "saw nothing in the region)\n"
      "  stereo front distance error against SimTruth.front_distance_m over %zu results: |err| "
      "median %.3f m, p95 %.3f m; signed median %+.3f m\n"
      "  SIGKILL at %.2f simulated s: fallback to the sonar front after %.3f simulated s (%.3f "
      "wall s); %.2f m driven on sonar alone; restarted at %.2f simulated s, stereo front again "
      "after %.3f simulated s\n",
      truth.back().sim_time_s, max_x - start_x, distance, min_clearance, collisions, dir.c_str(),
      share(stereo_up, steps_up), steps_up, share(stereo_restarted, steps_restarted),
      steps_restarted, share(stereo_all, steps_all), steps_all, obstacles_received,
      obstacles_with_distance, disagree_truth, errors.size(), percentile(errors, 0.5),
      percentile(errors, 0.95), percentile(signed_errors, 0.5), kill_sim, fallback_sim,
      fallback_wall, distance_at_restart - distance_at_kill, restart_sim, again_sim);
  const std::string sim_log = sim.stderr_text();
  const auto camera_line = sim_log.rfind("camera: ");
  std::printf(
      "  steps without stereo while stereo-depth ran: %d on a stale result, %d with nothing "
      "in range; pioneer-sim %s\n",
      stale_up, nothing_up,
      camera_line == std::string::npos
          ? "printed no camera summary"
          : sim_log.substr(camera_line, sim_log.find('\n', camera_line) - camera_line).c_str());
  RecordProperty("stereo_share_percent", std::to_string(share(stereo_up, steps_up)));
  RecordProperty("front_error_median_m", std::to_string(percentile(errors, 0.5)));
  RecordProperty("front_error_p95_m", std::to_string(percentile(errors, 0.95)));
  RecordProperty("fallback_sim_s", std::to_string(fallback_sim));
  RecordProperty("fallback_wall_s", std::to_string(fallback_wall));

  EXPECT_GT(truth.back().sim_time_s, kSimSeconds - 1);
  EXPECT_EQ(collisions, 0u);
  EXPECT_GT(min_clearance, 0.0);
  EXPECT_GT(obstacles_received, 0) << "stereo-depth published nothing";
  EXPECT_GT(share(stereo_up, steps_up), 50.0) << "stereo did not feed the front for most steps";
  // The kill: the controller refused the stale result and used the sonars, and never stereo
  // again until stereo-depth came back; the robot kept moving on sonar alone.
  EXPECT_GT(kill_sim, 0) << "stereo-depth never published, so it was never killed";
  EXPECT_NE(fallback_stamp_ns, 0) << "no sonar fallback after the kill";
  EXPECT_EQ(stereo_while_killed_after_fallback, 0);
  EXPECT_GT(restart_sim, 0) << "stereo-depth was not restarted";
  EXPECT_GT(distance_at_restart - distance_at_kill, 0.5) << "the robot stopped on sonar alone";
  EXPECT_TRUE(stereo_again_stamp_ns.has_value()) << "stereo not used again after the restart";
  EXPECT_GT(share(stereo_restarted, steps_restarted), 50.0);
}

}  // namespace
}  // namespace pmesh
