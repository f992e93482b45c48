// sip-bridge against the real simulator, pioneer-sim, both as processes over real DDS: the sonar
// geometry (a box 1 m ahead reads 1 m on sonars 3 and 4), a WheelCommand published with
// `pmesh-topic pub` moves the simulated robot, killing that publisher stops it, the simulator
// killed and restarted is found again by the bridge, and the serial path over the simulator's pty.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <thread>

#include "idl/runtime/reader.h"
#include "mesh_observer.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh::sip_bridge {
namespace {

using namespace std::chrono_literals;
using pmesh::testing::ChildProcess;
using testing::MeshObserver;

const std::string kWorld =
    std::string(PMESH_SOURCE_DIR) + "/tests/integration/sip_bridge/worlds/box_ahead.yaml";

std::string domain() {
  return std::to_string(pmesh::testing::test_domain());
}

// Starts pioneer-sim in real time, without sonar noise, and waits for its ready line; `port` 0
// lets it pick one. Returns the port it serves ARCOS on (0 on failure).
uint16_t start_sim(std::unique_ptr<ChildProcess>& sim, const std::string& robot, uint16_t port,
                   std::vector<std::string> extra = {}) {
  std::vector<std::string> argv = {pmesh::testing::program("pioneer-sim"),
                                   "--domain",
                                   domain(),
                                   "--robot",
                                   robot,
                                   "--world",
                                   kWorld,
                                   "--speed",
                                   "1",
                                   "--sonar-noise",
                                   "0",
                                   "--port",
                                   std::to_string(port)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  sim = std::make_unique<ChildProcess>(argv);
  if (!sim->wait_for_output("pioneer-sim ready", 30000ms)) return 0;
  std::smatch m;
  const std::string out = sim->stdout_text();
  if (!std::regex_search(out, m, std::regex("ready: arcos [0-9.]+:([0-9]+)"))) return 0;
  return static_cast<uint16_t>(std::stoi(m[1]));
}

std::unique_ptr<ChildProcess> start_bridge(const std::string& robot,
                                           std::vector<std::string> link) {
  std::vector<std::string> argv = {pmesh::testing::program("sip-bridge"), "--domain", domain(),
                                   "--robot", robot};
  argv.insert(argv.end(), link.begin(), link.end());
  return std::make_unique<ChildProcess>(argv);
}

std::string logs(ChildProcess& p) {
  return p.stdout_text() + p.stderr_text();
}

class BridgeWithSim : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(pmesh::testing::program("pioneer-sim"))) {
      GTEST_FAIL() << "pioneer-sim is not built at " << pmesh::testing::program("pioneer-sim");
    }
  }
};

TEST_F(BridgeWithSim, BoxOneMetreAheadReadsOneMetreOnTheFrontSonars) {
  const std::string robot = "bridge-sim-geometry";
  std::unique_ptr<ChildProcess> sim;
  const uint16_t port = start_sim(sim, robot, 0);
  ASSERT_NE(port, 0) << logs(*sim);
  auto bridge = start_bridge(robot, {"--tcp", "127.0.0.1:" + std::to_string(port)});
  Participant participant(pmesh::testing::test_participant_config(robot));
  MeshObserver mesh(participant, robot);
  // Wait for the whole front ring to have fired at least once since the link came up.
  ASSERT_TRUE(mesh.wait_until(
      [&] {
        return mesh.readings.size() == 16 && mesh.scan_count >= 10 && mesh.readings[3].echo &&
               mesh.readings[4].echo && mesh.readings[3].age_s < 1.0f &&
               mesh.readings[4].age_s < 1.0f;
      },
      30s))
      << logs(*bridge) << logs(*sim);
  // The face is 1.0 m from the transducers along x; the 30-degree beams, 10 degrees off axis,
  // see it at between 1.0 m (the perpendicular, inside the cone) and 1.0 / cos(10) = 1.015 m.
  RecordProperty("sonar3_m", std::to_string(mesh.readings[3].range_m));
  RecordProperty("sonar4_m", std::to_string(mesh.readings[4].range_m));
  EXPECT_NEAR(mesh.readings[3].range_m, 1.0, 0.03);
  EXPECT_NEAR(mesh.readings[4].range_m, 1.0, 0.03);
  // The sonars facing sideways see the walls, much farther away.
  EXPECT_GT(mesh.readings[0].range_m, 2.0f);
  EXPECT_GT(mesh.readings[7].range_m, 2.0f);
  EXPECT_EQ(mesh.state.link, pmesh_LINK_CONNECTED);
  EXPECT_TRUE(mesh.state.motors_enabled);
  EXPECT_NEAR(mesh.state.x_m, 0.0, 0.01);
}

TEST_F(BridgeWithSim, PmeshTopicPubMovesTheRobotAndItsDeathStopsIt) {
  const std::string robot = "bridge-sim-drive";
  std::unique_ptr<ChildProcess> sim;
  const uint16_t port = start_sim(sim, robot, 0);
  ASSERT_NE(port, 0) << logs(*sim);
  auto bridge = start_bridge(robot, {"--tcp", "127.0.0.1:" + std::to_string(port)});
  Participant participant(pmesh::testing::test_participant_config(robot));
  MeshObserver mesh(participant, robot);
  Reader<pmesh_SimTruth> truth(participant, {.qos = std::nullopt, .robot = robot});
  ASSERT_TRUE(mesh.wait_until([&] { return mesh.state.link == pmesh_LINK_CONNECTED; }, 30s))
      << logs(*bridge);

  // Backwards, away from the box, at 10 Hz like the controller.
  auto pub = std::make_unique<ChildProcess>(std::vector<std::string>{
      pmesh::testing::program("pmesh-topic"), "--domain", domain(), "--robot", robot, "pub",
      "WheelCommand", R"({"left_mps": -0.2, "right_mps": -0.2, "source": "bridge-sim-test"})",
      "--rate", "10"});
  ASSERT_TRUE(
      mesh.wait_until([&] { return mesh.state.v_mps < -0.15f && mesh.state.x_m < -0.1; }, 30s))
      << logs(*bridge) << logs(*pub);
  EXPECT_FALSE(mesh.state.command_timeout);
  EXPECT_FLOAT_EQ(mesh.state.commanded_left_mps, -0.2f);
  // The simulator's ground truth agrees: the robot really moved backwards.
  double true_x = 0;
  truth.take_each([&](const pmesh_SimTruth& t, const dds_sample_info_t&) { true_x = t.x_m; }, 2s);
  EXPECT_LT(true_x, -0.05);

  pub->signal(SIGKILL);  // the publisher dies without a word
  pub->wait(5000ms);
  ASSERT_TRUE(mesh.wait_until(
      [&] {
        return mesh.state.command_timeout && std::fabs(mesh.state.v_left_mps) < 0.01f &&
               std::fabs(mesh.state.v_right_mps) < 0.01f;
      },
      20s))
      << logs(*bridge);
  EXPECT_NE(logs(*bridge).find("no fresh WheelCommand"), std::string::npos);
  // And it stays stopped.
  const double x_stopped = mesh.state.x_m;
  std::this_thread::sleep_for(500ms);
  mesh.poll();
  EXPECT_NEAR(mesh.state.x_m, x_stopped, 0.01);
}

TEST_F(BridgeWithSim, SimulatorKilledAndRestartedIsFoundAgain) {
  const std::string robot = "bridge-sim-restart";
  std::unique_ptr<ChildProcess> sim;
  const uint16_t port = start_sim(sim, robot, 0);
  ASSERT_NE(port, 0) << logs(*sim);
  auto bridge = start_bridge(robot, {"--tcp", "127.0.0.1:" + std::to_string(port)});
  Participant participant(pmesh::testing::test_participant_config(robot));
  MeshObserver mesh(participant, robot);
  ASSERT_TRUE(mesh.wait_until([&] { return mesh.state.link == pmesh_LINK_CONNECTED; }, 30s))
      << logs(*bridge);

  sim->signal(SIGKILL);
  sim->wait(5000ms);
  ASSERT_TRUE(mesh.wait_until([&] { return mesh.state.link == pmesh_LINK_RECONNECTING; }, 15s))
      << logs(*bridge);
  std::unique_ptr<ChildProcess> sim2;
  ASSERT_EQ(start_sim(sim2, robot, port), port) << logs(*sim2);
  ASSERT_TRUE(mesh.wait_until(
      [&] { return mesh.state.link == pmesh_LINK_CONNECTED && mesh.state.reconnects >= 1; }, 30s))
      << logs(*bridge);
  const uint64_t scans = mesh.scan_count;
  ASSERT_TRUE(mesh.wait_until([&] { return mesh.scan_count > scans + 3; }, 10s));
  EXPECT_TRUE(bridge->running());
}

TEST_F(BridgeWithSim, SerialPathOverTheSimulatorsPty) {
  const std::string robot = "bridge-sim-serial";
  const std::string link = pmesh::testing::temp_dir("bridge-sim-pty") + "/p3at-tty";
  std::unique_ptr<ChildProcess> sim;
  ASSERT_NE(start_sim(sim, robot, 0, {"--pty", link}), 0) << logs(*sim);
  auto bridge = start_bridge(robot, {"--serial", link, "--baud", "9600"});
  Participant participant(pmesh::testing::test_participant_config(robot));
  MeshObserver mesh(participant, robot);
  ASSERT_TRUE(mesh.wait_until(
      [&] {
        return mesh.state.link == pmesh_LINK_CONNECTED && mesh.scan_count >= 10 &&
               mesh.readings.size() == 16 && mesh.readings[3].echo;
      },
      30s))
      << logs(*bridge) << logs(*sim);
  EXPECT_NEAR(mesh.readings[3].range_m, 1.0, 0.03);
  EXPECT_NE(logs(*bridge).find("serial " + link), std::string::npos);
}

}  // namespace
}  // namespace pmesh::sip_bridge
