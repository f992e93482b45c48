// sip-bridge, the real program, against the simulator's ARCOS server embedded in the test with a
// kinematic fake robot: the mesh sees SonarScan and RobotState, WheelCommands drive the robot,
// a publisher that dies stops it, bad commands are refused, the bridge reconnects to a robot
// that went away and came back, the serial path works over a pty, and SIGTERM stops the robot
// and closes the session.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <thread>

#include "idl/runtime/writer.h"
#include "mesh_observer.h"
#include "robot_emulator.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh::sip_bridge {
namespace {

using namespace std::chrono_literals;
using pmesh::testing::ChildProcess;
using testing::MeshObserver;
using testing::RobotEmulator;

std::unique_ptr<ChildProcess> start_bridge(const std::string& robot,
                                           std::vector<std::string> link_args) {
  std::vector<std::string> argv = {pmesh::testing::program("sip-bridge"), "--domain",
                                   std::to_string(pmesh::testing::test_domain()), "--robot", robot};
  argv.insert(argv.end(), link_args.begin(), link_args.end());
  return std::make_unique<ChildProcess>(argv);
}

std::vector<std::string> tcp_to(uint16_t port) {
  return {"--tcp", "127.0.0.1:" + std::to_string(port)};
}

void publish(Writer<pmesh_WheelCommand>& writer, double left, double right) {
  pmesh_WheelCommand c{};
  c.left_mps = static_cast<float>(left);
  c.right_mps = static_cast<float>(right);
  set_text(c.source, "bridge-test");
  writer.write(c);
}

std::string logs(ChildProcess& p) {
  return p.stdout_text() + p.stderr_text();
}

TEST(BridgeWithEmulator, SonarScanAndRobotStateReachTheMesh) {
  const std::string robot = "bridge-emu-data";
  RobotEmulator emulator;
  auto bridge = start_bridge(robot, tcp_to(emulator.port()));
  Participant participant(pmesh::testing::test_participant_config(robot));
  MeshObserver mesh(participant, robot);

  ASSERT_TRUE(mesh.wait_until(
      [&] { return mesh.scan_count >= 3 && mesh.readings.size() == 16 && mesh.readings[3].echo; },
      20s))
      << logs(*bridge);
  EXPECT_NEAR(mesh.readings[3].range_m, 1.0, 1e-3);
  EXPECT_NEAR(mesh.readings[4].range_m, 1.0, 1e-3);
  EXPECT_FALSE(mesh.readings[0].echo);
  EXPECT_FLOAT_EQ(mesh.readings[0].range_m, mesh.scan.max_range_m);
  EXPECT_FLOAT_EQ(mesh.readings[3].x_m, 0.245f);
  EXPECT_FLOAT_EQ(mesh.readings[3].y_m, 0.027f);
  EXPECT_GE(mesh.readings[3].age_s, 0.0f);
  ASSERT_TRUE(mesh.wait_until(
      [&] { return mesh.state.link == pmesh_LINK_CONNECTED && mesh.state.motors_enabled; }, 10s));
  EXPECT_TRUE(mesh.state.sonar_enabled);
  EXPECT_GT(mesh.state.sips_received, 0u);
  EXPECT_EQ(mesh.state.reconnects, 0u);
  EXPECT_TRUE(emulator.robot().motors);
}

TEST(BridgeWithEmulator, WheelCommandDrivesAndADeadPublisherStopsTheRobot) {
  const std::string robot = "bridge-emu-drive";
  RobotEmulator emulator;
  auto bridge = start_bridge(robot, tcp_to(emulator.port()));
  Participant participant(pmesh::testing::test_participant_config(robot));
  MeshObserver mesh(participant, robot);
  ASSERT_TRUE(mesh.wait_until([&] { return mesh.state.link == pmesh_LINK_CONNECTED; }, 20s))
      << logs(*bridge);

  {
    Writer<pmesh_WheelCommand> commands(participant);
    ASSERT_TRUE(commands.wait_for_readers(1, 10s));
    // 10 Hz, as the controller publishes, until the robot and RobotState show the motion.
    const bool moving = mesh.wait_until(
        [&] {
          publish(commands, 0.3, 0.2);
          std::this_thread::sleep_for(80ms);
          return emulator.robot().left_mm_s == 300 && mesh.state.v_left_mps > 0.29f &&
                 mesh.state.v_right_mps > 0.19f;
        },
        20s);
    ASSERT_TRUE(moving) << logs(*bridge);
    EXPECT_FALSE(mesh.state.command_timeout);
    EXPECT_FLOAT_EQ(mesh.state.commanded_left_mps, 0.3f);
    EXPECT_DOUBLE_EQ(emulator.robot().right_mm_s, 200);
    EXPECT_GT(mesh.state.x_m, 0.0);
  }  // the publisher is gone

  ASSERT_TRUE(mesh.wait_until(
      [&] {
        return mesh.state.command_timeout && mesh.state.v_left_mps == 0 &&
               mesh.state.v_right_mps == 0;
      },
      10s))
      << logs(*bridge);
  EXPECT_EQ(emulator.robot().left_mm_s, 0);
  EXPECT_EQ(emulator.robot().right_mm_s, 0);
  EXPECT_EQ(mesh.state.link, pmesh_LINK_CONNECTED);
}

TEST(BridgeWithEmulator, NanAndAbsurdCommandsAreRejectedAndTheRobotStops) {
  const std::string robot = "bridge-emu-bad";
  RobotEmulator emulator;
  auto bridge = start_bridge(robot, tcp_to(emulator.port()));
  Participant participant(pmesh::testing::test_participant_config(robot));
  MeshObserver mesh(participant, robot);
  ASSERT_TRUE(mesh.wait_until([&] { return mesh.state.link == pmesh_LINK_CONNECTED; }, 20s))
      << logs(*bridge);
  Writer<pmesh_WheelCommand> commands(participant);
  ASSERT_TRUE(commands.wait_for_readers(1, 10s));
  ASSERT_TRUE(mesh.wait_until(
      [&] {
        publish(commands, 0.2, 0.2);
        std::this_thread::sleep_for(50ms);
        return emulator.robot().left_mm_s == 200;
      },
      20s));
  publish(commands, std::numeric_limits<double>::quiet_NaN(), 0.2);
  ASSERT_TRUE(mesh.wait_until([&] { return mesh.state.commands_rejected >= 1; }, 10s))
      << logs(*bridge);
  EXPECT_EQ(emulator.robot().left_mm_s, 0);
  publish(commands, 0.2, 0.2);
  ASSERT_TRUE(mesh.wait_until([&] { return emulator.robot().left_mm_s == 200; }, 10s));
  publish(commands, 50.0, 0.2);
  ASSERT_TRUE(mesh.wait_until([&] { return mesh.state.commands_rejected >= 2; }, 10s));
  EXPECT_EQ(emulator.robot().left_mm_s, 0);
  publish(commands, 1.5, -1.5);  // beyond the robot, not absurd: clamped to 0.7 m/s
  ASSERT_TRUE(mesh.wait_until([&] { return mesh.state.commands_clamped >= 1; }, 10s));
  ASSERT_TRUE(mesh.wait_until([&] { return emulator.robot().left_mm_s == 700; }, 10s));
  EXPECT_EQ(emulator.robot().right_mm_s, -700);
  EXPECT_NE(logs(*bridge).find("rejected WheelCommand"), std::string::npos);
}

TEST(BridgeWithEmulator, ReconnectsByItselfWhenTheRobotComesBack) {
  const std::string robot = "bridge-emu-reconnect";
  auto emulator = std::make_unique<RobotEmulator>();
  const uint16_t port = emulator->port();
  auto bridge = start_bridge(robot, tcp_to(port));
  Participant participant(pmesh::testing::test_participant_config(robot));
  MeshObserver mesh(participant, robot);
  ASSERT_TRUE(mesh.wait_until([&] { return mesh.state.link == pmesh_LINK_CONNECTED; }, 20s))
      << logs(*bridge);

  emulator.reset();  // the robot is gone (the simulator was killed)
  ASSERT_TRUE(mesh.wait_until([&] { return mesh.state.link == pmesh_LINK_RECONNECTING; }, 10s))
      << logs(*bridge);
  std::this_thread::sleep_for(1500ms);  // let a few reconnection attempts fail
  sim::ArcosServerConfig config;
  config.port = port;
  emulator = std::make_unique<RobotEmulator>(config);
  ASSERT_TRUE(mesh.wait_until(
      [&] { return mesh.state.link == pmesh_LINK_CONNECTED && mesh.state.reconnects >= 1; }, 30s))
      << logs(*bridge);
  const uint64_t scans = mesh.scan_count;
  ASSERT_TRUE(mesh.wait_until([&] { return mesh.scan_count > scans + 2; }, 10s));
  EXPECT_TRUE(bridge->running());
}

TEST(BridgeWithEmulator, SerialLinkOverAPseudoTerminal) {
  const std::string robot = "bridge-emu-serial";
  const std::string link = pmesh::testing::temp_dir("bridge-pty") + "/robot-tty";
  sim::ArcosServerConfig config;
  config.pty_link = link;
  RobotEmulator emulator(config);
  ASSERT_TRUE(std::filesystem::exists(link));
  auto bridge = start_bridge(robot, {"--serial", link, "--baud", "115200"});
  Participant participant(pmesh::testing::test_participant_config(robot));
  MeshObserver mesh(participant, robot);
  ASSERT_TRUE(mesh.wait_until(
      [&] {
        return mesh.state.link == pmesh_LINK_CONNECTED && mesh.scan_count >= 3 &&
               mesh.readings.size() == 16;
      },
      20s))
      << logs(*bridge);
  EXPECT_NEAR(mesh.readings[3].range_m, 1.0, 1e-3);
  Writer<pmesh_WheelCommand> commands(participant);
  ASSERT_TRUE(commands.wait_for_readers(1, 10s));
  ASSERT_TRUE(mesh.wait_until(
      [&] {
        publish(commands, 0.1, -0.1);
        std::this_thread::sleep_for(80ms);
        return emulator.robot().left_mm_s == 100 && emulator.robot().right_mm_s == -100;
      },
      20s))
      << logs(*bridge);
}

TEST(BridgeWithEmulator, BridgeKilledOnTheSerialLineFindsTheRobotLeftOpenAndResyncs) {
  const std::string robot = "bridge-emu-left-open";
  const std::string link = pmesh::testing::temp_dir("bridge-pty-left-open") + "/robot-tty";
  sim::ArcosServerConfig config;
  config.pty_link = link;
  RobotEmulator emulator(config);
  Participant participant(pmesh::testing::test_participant_config(robot));
  MeshObserver mesh(participant, robot);
  {
    auto first = start_bridge(robot, {"--serial", link});
    ASSERT_TRUE(mesh.wait_until([&] { return mesh.state.link == pmesh_LINK_CONNECTED; }, 20s))
        << logs(*first);
    first->signal(SIGKILL);  // no CLOSE: the robot stays open, as after a crash or a pulled cable
    first->wait(5000ms);
  }
  ASSERT_TRUE(emulator.client_open());
  auto second = start_bridge(robot, {"--serial", link});
  const uint64_t scans = mesh.scan_count;
  ASSERT_TRUE(mesh.wait_until(
      [&] { return mesh.state.link == pmesh_LINK_CONNECTED && mesh.scan_count > scans + 3; }, 20s))
      << logs(*second);
  EXPECT_NE(logs(*second).find("left open"), std::string::npos) << logs(*second);
}

TEST(BridgeWithEmulator, SigtermStopsTheRobotAndClosesTheSession) {
  const std::string robot = "bridge-emu-sigterm";
  RobotEmulator emulator;
  auto bridge = start_bridge(robot, tcp_to(emulator.port()));
  Participant participant(pmesh::testing::test_participant_config(robot));
  MeshObserver mesh(participant, robot);
  ASSERT_TRUE(mesh.wait_until(
      [&] { return mesh.state.link == pmesh_LINK_CONNECTED && emulator.client_open(); }, 20s))
      << logs(*bridge);
  Writer<pmesh_WheelCommand> commands(participant);
  ASSERT_TRUE(commands.wait_for_readers(1, 10s));
  ASSERT_TRUE(mesh.wait_until(
      [&] {
        publish(commands, 0.2, 0.2);
        std::this_thread::sleep_for(50ms);
        return emulator.robot().left_mm_s == 200;
      },
      20s));
  const int vel2_before = emulator.robot().vel2_commands;
  bridge->signal(SIGTERM);
  const auto code = bridge->wait(10000ms);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << logs(*bridge);
  EXPECT_GT(emulator.robot().vel2_commands, vel2_before);  // the stop
  EXPECT_EQ(emulator.robot().left_mm_s, 0);
  for (int i = 0; i < 100 && emulator.client_open(); ++i)
    std::this_thread::sleep_for(20ms);
  EXPECT_FALSE(emulator.client_open());  // CLOSE arrived
  EXPECT_TRUE(mesh.wait_until([&] { return mesh.state.link == pmesh_LINK_DISCONNECTED; }, 10s));
}

}  // namespace
}  // namespace pmesh::sip_bridge
