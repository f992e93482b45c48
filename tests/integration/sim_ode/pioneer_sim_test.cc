// The pioneer-sim process: it publishes SimTruth over DDS, exits by itself after --duration with
// a summary and a trajectory picture, and an ARCOS client on TCP can drive it (what the truth
// shows). The ARCOS protocol itself is tested with the server (tests/unit/arcos_server).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <thread>

#include "SimTruth.h"
#include "idl/runtime/reader.h"
#include "services/arcos/command.h"
#include "services/arcos/packet.h"
#include "services/arcos/packet_parser.h"
#include "services/arcos/sip.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"
#include "tests/unit/arcos/config_decoder.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;

struct TruthCopy {
  double sim_time_s = -1, x = 0, y = 0, v = 0, clearance = 0;
  uint32_t collisions = 0;
};

std::vector<std::string> sim_args(const std::string& robot, std::vector<std::string> extra) {
  std::vector<std::string> args{testing::program("pioneer-sim"),
                                "--domain",
                                std::to_string(testing::test_domain()),
                                "--robot",
                                robot,
                                "--port",
                                "0",
                                "--headless",
                                "--seed",
                                "3",
                                "--no-camera"};  // the camera has its own test
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// Takes SimTruth samples until `done` holds for one (or the timeout); returns the last one.
template <typename Pred>
TruthCopy wait_truth(Reader<pmesh_SimTruth>& reader, std::chrono::seconds timeout, Pred&& done) {
  TruthCopy last;
  const auto until = std::chrono::steady_clock::now() + timeout;
  bool ok = false;
  while (!ok && std::chrono::steady_clock::now() < until) {
    reader.take_each(
        [&](const pmesh_SimTruth& s, const dds_sample_info_t& info) {
          if (!info.valid_data) return;
          last = {s.sim_time_s, s.x_m, s.y_m, s.v_mps, s.clearance_m, s.collision_count};
          ok = ok || done(last);
        },
        200ms);
  }
  return last;
}

TEST(PioneerSim, RunsForItsDurationPublishingTruthAndDrawsThePicture) {
  const std::string robot = "sim-duration";
  Participant participant(testing::test_participant_config(robot));
  Reader<pmesh_SimTruth> reader(participant, {.qos = std::nullopt, .robot = robot});
  const std::string png = testing::temp_dir("pioneer-sim-png") + "/run.png";
  testing::ChildProcess sim(
      sim_args(robot, {"--speed", "4", "--duration", "8", "--world", "sim_ode/worlds/corridor.yaml",
                       "--trajectory-png", png}));
  const TruthCopy t =
      wait_truth(reader, 30s, [](const TruthCopy& c) { return c.sim_time_s > 1.0; });
  EXPECT_GT(t.sim_time_s, 1.0);
  EXPECT_NEAR(t.x, 0.7, 0.02);            // the corridor's start, standing still
  EXPECT_NEAR(t.clearance, 0.446, 0.02);  // the start wall behind it: 0.7 - 0.254
  const auto code = sim.wait(60s);
  ASSERT_TRUE(code.has_value()) << "pioneer-sim did not exit after --duration";
  EXPECT_EQ(*code, 0) << sim.stderr_text();
  EXPECT_NE(sim.stderr_text().find("summary: sim 8.0 s"), std::string::npos) << sim.stderr_text();
  ASSERT_TRUE(std::filesystem::exists(png));
  std::ifstream in(png, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
}

TEST(PioneerSim, BadWorldFileFailsNamingIt) {
  const std::string dir = testing::temp_dir("pioneer-sim-bad-world");
  const std::string path = dir + "/bad.yaml";
  std::ofstream(path) << "name: bad\nboxes:\n  - {name: a, center: [1, 2], size: [1, one, 1]}\n";
  const testing::RunResult r =
      testing::run_program(sim_args("sim-bad-world", {"--world", path, "--duration", "1"}), 60s);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find(path + ":3: boxes[0].size[1]"), std::string::npos) << r.err;
}

TEST(PioneerSim, BadFlagsAreRefusedNamingThem) {
  const auto speed = testing::run_program(sim_args("sim-bad-flags", {"--speed", "fast"}), 60s);
  EXPECT_NE(speed.exit_code, 0);
  EXPECT_NE(speed.err.find("--speed"), std::string::npos) << speed.err;
  const auto pose = testing::run_program(sim_args("sim-bad-flags", {"--start-pose", "1,2"}), 60s);
  EXPECT_NE(pose.exit_code, 0);
  EXPECT_NE(pose.err.find("--start-pose"), std::string::npos) << pose.err;
  const auto gyro = testing::run_program(sim_args("sim-bad-flags", {"--gyro-bias", "0.02"}), 60s);
  EXPECT_NE(gyro.exit_code, 0);
  EXPECT_NE(gyro.err.find("--gyro-bias requires --gyro"), std::string::npos) << gyro.err;
}

class ArcosClient {
 public:
  explicit ArcosClient(uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(port);
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  }
  ~ArcosClient() { ::close(fd_); }
  bool connected() const { return connected_; }
  // Reads what arrived within `wait` and returns the packets' payloads.
  std::vector<std::vector<uint8_t>> read_payloads(std::chrono::milliseconds wait) {
    std::vector<std::vector<uint8_t>> payloads;
    const auto until = std::chrono::steady_clock::now() + wait;
    while (std::chrono::steady_clock::now() < until) {
      pollfd pfd{fd_, POLLIN, 0};
      if (::poll(&pfd, 1, 20) <= 0) continue;
      uint8_t buf[4096];
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n <= 0) break;
      parser_.feed(std::span<const uint8_t>(buf, static_cast<size_t>(n)));
      while (auto payload = parser_.next())
        payloads.emplace_back(payload->begin(), payload->end());
    }
    return payloads;
  }
  // Reads what arrived within `wait` and returns the standard SIPs among it.
  std::vector<arcos::StandardSip> read_sips(std::chrono::milliseconds wait) {
    std::vector<arcos::StandardSip> sips;
    for (const auto& payload : read_payloads(wait)) {
      if (auto sip = arcos::decode_sip(payload)) sips.push_back(*sip);
    }
    return sips;
  }
  void open_session() {
    for (uint8_t sync : {arcos::kSync0, arcos::kSync1, arcos::kSync2}) {
      send(arcos::command_payload(sync));
      std::this_thread::sleep_for(50ms);
    }
    send(arcos::command_payload(arcos::Cmd::Open));
  }
  void send(const std::vector<uint8_t>& payload) {
    const auto packet = arcos::frame_packet(payload);
    ASSERT_EQ(::write(fd_, packet.data(), packet.size()), static_cast<ssize_t>(packet.size()));
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
  arcos::PacketParser parser_;
};

// The port the simulator said it took, from its ready line (0: none).
uint16_t arcos_port(const testing::ChildProcess& sim) {
  std::smatch m;
  const std::string out = sim.stdout_text();
  if (!std::regex_search(out, m, std::regex("arcos 127\\.0\\.0\\.1:(\\d+)"))) return 0;
  return static_cast<uint16_t>(std::stoi(m[1]));
}

TEST(PioneerSim, AnArcosClientDrivesItAndTheTruthShowsIt) {
  const std::string robot = "sim-drive";
  Participant participant(testing::test_participant_config(robot));
  Reader<pmesh_SimTruth> reader(participant, {.qos = std::nullopt, .robot = robot});
  testing::ChildProcess sim(sim_args(robot, {"--world", "sim_ode/worlds/empty_room.yaml"}));
  ASSERT_TRUE(sim.wait_for_output("pioneer-sim ready", 30s)) << sim.stderr_text();
  const uint16_t port = arcos_port(sim);
  ASSERT_NE(port, 0) << sim.stdout_text();
  ArcosClient client(port);
  ASSERT_TRUE(client.connected());
  client.open_session();
  // Standing in the middle of the 6 m room facing the east wall (inner face at x = 3 m): the
  // forward sonars, 0.245 m ahead of the centre, read about 2.755 m.
  std::map<int, int> sonar_mm;
  for (int i = 0; i < 20 && (sonar_mm.count(3) == 0 || sonar_mm.count(4) == 0); ++i) {
    for (const auto& sip : client.read_sips(200ms)) {
      for (const auto& r : sip.sonars)
        sonar_mm[r.index] = r.range;
    }
  }
  ASSERT_TRUE(sonar_mm.count(3) && sonar_mm.count(4));
  EXPECT_NEAR(sonar_mm[3], 2755, 0.05 * 2755);
  EXPECT_NEAR(sonar_mm[4], 2755, 0.05 * 2755);
  client.send(arcos::command_payload(arcos::Cmd::Enable, 1));
  client.send(arcos::command_payload(arcos::Cmd::Vel, 300));
  // Keep the watchdog fed while waiting for the robot to reach speed.
  TruthCopy t;
  for (int i = 0; i < 60 && !(t.v > 0.28 && t.x > 0.3); ++i) {
    client.send(arcos::command_payload(arcos::Cmd::Pulse));
    t = wait_truth(reader, 1s, [](const TruthCopy& c) { return c.v > 0.28 && c.x > 0.3; });
  }
  EXPECT_NEAR(t.v, 0.3, 0.015);
  EXPECT_GT(t.x, 0.3);
  // The SIPs say so too: moving, wheels near 300 mm/s.
  const auto sips = client.read_sips(300ms);
  ASSERT_FALSE(sips.empty());
  EXPECT_TRUE(sips.back().moving);
  EXPECT_NEAR(sips.back().left_vel, 300, 20);
  EXPECT_NEAR(sips.back().right_vel, 300, 20);
  client.send(arcos::command_payload(arcos::Cmd::Vel, 0));
  sim.signal(SIGTERM);
  const auto code = sim.wait(30s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << sim.stderr_text();
  EXPECT_NE(sim.stderr_text().find("summary:"), std::string::npos);
}

// The CONFIG reply tells an ARCOS client whether the firmware corrects the heading with a gyro.
long config_gyro_type(const std::vector<std::string>& flags) {
  testing::ChildProcess sim(sim_args("sim-gyro", flags));
  if (!sim.wait_for_output("pioneer-sim ready", 30s)) return -1;
  ArcosClient client(arcos_port(sim));
  if (!client.connected()) return -1;
  client.open_session();
  client.send(arcos::command_payload(arcos::Cmd::Config));
  for (int i = 0; i < 20; ++i) {
    for (const auto& payload : client.read_payloads(200ms)) {
      arcos::testing::ConfigDecoder config;
      if (!payload.empty() && payload[0] == 0x20 && config.decode(payload))
        return config.num("gyro_type");
    }
  }
  return -1;
}

TEST(PioneerSim, WithGyroTheConfigReplySaysTheFirmwareUsesIt) {
  EXPECT_EQ(config_gyro_type({"--gyro", "--gyro-bias", "0"}), 2);
  EXPECT_EQ(config_gyro_type({}), 0);
}

}  // namespace
}  // namespace pmesh
