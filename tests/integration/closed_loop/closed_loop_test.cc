// The whole loop, sonar only: pioneer-sim (corridor world) + sip-bridge + fuzzy-controller for 60
// simulated seconds, judged from the simulator's ground truth (SimTruth): no collision, and real
// progress along the corridor (it avoids, it does not just stop or spin).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>

#include "idl/runtime/reader.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;

constexpr double kSimSeconds = 60;
// Twice real time: the services' timing stays realistic (10 Hz SIPs become 20 Hz) and the test
// takes half a minute.
constexpr const char* kSpeed = "2";

struct RunFigures {
  int samples = 0;
  double start_x = 0, max_x = -1e9, last_time = 0;
  double min_clearance = 1e9;
  double distance = 0;
  uint32_t collisions = 0;
};

TEST(ClosedLoop, SonarOnlyCorridorRunAvoidsEverythingAndGetsAlong) {
  const std::string robot = "closed-loop";
  const std::string domain = std::to_string(testing::test_domain());
  const std::string dir = testing::temp_dir("closed-loop");
  Participant participant(testing::test_participant_config(robot));
  Reader<pmesh_SimTruth> truth(participant, {.qos = std::nullopt, .robot = robot});

  testing::ChildProcess sim(
      {testing::program("pioneer-sim"), "--domain", domain, "--robot", robot, "--world",
       std::string(PMESH_SOURCE_DIR) + "/sim_ode/worlds/corridor.yaml", "--port", "0", "--speed",
       kSpeed, "--duration", std::to_string(kSimSeconds), "--seed", "1", "--trajectory-png",
       dir + "/trajectory.png"});
  ASSERT_TRUE(sim.wait_for_output("pioneer-sim ready: arcos ", 30s)) << sim.stderr_text();
  const std::string out = sim.stdout_text();
  const auto at = out.find("pioneer-sim ready: arcos ");
  const std::string address = out.substr(at + 25, out.find('\n', at) - at - 25);

  testing::ChildProcess bridge(
      {testing::program("sip-bridge"), "--domain", domain, "--robot", robot, "--tcp", address});
  testing::ChildProcess controller(
      {testing::program("fuzzy-controller"), "--domain", domain, "--robot", robot, "--no-stereo"});

  RunFigures run;
  std::optional<int> sim_exit;
  const auto until = std::chrono::steady_clock::now() + 180s;  // failure guard only
  while (!sim_exit && std::chrono::steady_clock::now() < until) {
    truth.take_each(
        [&](const pmesh_SimTruth& t, const dds_sample_info_t&) {
          if (run.samples++ == 0) run.start_x = t.x_m;
          run.max_x = std::max(run.max_x, t.x_m);
          run.min_clearance = std::min(run.min_clearance, static_cast<double>(t.clearance_m));
          run.distance = t.distance_travelled_m;
          run.collisions = std::max(run.collisions, t.collision_count);
          run.last_time = t.sim_time_s;
        },
        100ms);
    sim_exit = sim.wait(1ms);
  }
  ASSERT_TRUE(sim_exit) << "the simulator did not finish its " << kSimSeconds << " s";
  EXPECT_EQ(*sim_exit, 0) << sim.stderr_text();
  EXPECT_TRUE(bridge.running()) << bridge.stderr_text();
  EXPECT_TRUE(controller.running()) << controller.stderr_text();

  ASSERT_GT(run.samples, 0) << "no SimTruth received";
  const double mean_speed = run.last_time > 0 ? run.distance / run.last_time : 0;
  std::printf(
      "closed loop, sonar only, corridor, %.1f simulated s: progress along x %.2f m, distance %.2f "
      "m, "
      "mean speed %.3f m/s, min clearance %.3f m, collisions %u (picture %s/trajectory.png)\n",
      run.last_time, run.max_x - run.start_x, run.distance, mean_speed, run.min_clearance,
      run.collisions, dir.c_str());
  RecordProperty("progress_x_m", std::to_string(run.max_x - run.start_x));
  RecordProperty("min_clearance_m", std::to_string(run.min_clearance));
  RecordProperty("mean_speed_mps", std::to_string(mean_speed));

  EXPECT_GT(run.last_time, kSimSeconds - 1);
  EXPECT_EQ(run.collisions, 0u);
  EXPECT_GT(run.max_x - run.start_x, 5.0) << "the robot did not get along the corridor";
  EXPECT_GT(run.min_clearance, 0.0);
}

}  // namespace
}  // namespace pmesh
