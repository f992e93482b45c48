// deploy/pioneer-mesh as a service manager, on the sim profile: up, a second up refused, status
// with heartbeats, a killed service noticed (stale pid file cleaned), start/restart with the
// flags it last ran with, logs, down in the robot-first order; a busy port and a busy domain
// reported; a broken profile named with its line.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "launcher.h"
#include "tests/support/test_environment.h"

namespace pmesh::testing {
namespace {

const std::string kDomain = std::to_string(test_domain());
// Ports of this test alone: 40000 + 10 x domain + 0..5 (the fault suite takes + 9).
const int kPort = 40000 + 10 * test_domain();

std::vector<std::string> up_sim(const std::string& robot, int port) {
  return {"up",       "sim",
          "--domain", kDomain,
          "--robot",  robot,
          "--set",    "port=" + std::to_string(port),
          "--set",    "sim_extra=--speed 2 --seed 1"};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The status line of one service, or "".
std::string status_line(const std::string& status, const std::string& service) {
  size_t at = 0;
  while ((at = status.find(service + " ", at)) != std::string::npos) {
    if (at == 0 || status[at - 1] == '\n') return status.substr(at, status.find('\n', at) - at);
    at += service.size();
  }
  return "";
}

TEST(Launcher, UpStatusKillStartRestartLogsDown) {
  Launcher mesh(temp_dir("launcher-up"));
  RunResult up = mesh.run(up_sim("launcher", kPort));
  ASSERT_EQ(up.exit_code, 0) << up.out << up.err;
  EXPECT_TRUE(contains(up.out, "started pioneer-sim")) << up.out;
  EXPECT_TRUE(contains(up.out, "started sip-bridge")) << up.out;
  EXPECT_TRUE(contains(up.out, "started fuzzy-controller")) << up.out;

  const RunResult again = mesh.run(up_sim("launcher", kPort));
  EXPECT_NE(again.exit_code, 0);
  EXPECT_TRUE(contains(again.out, "a mesh runs already")) << again.out << again.err;

  RunResult status = mesh.run({"status"});
  EXPECT_EQ(status.exit_code, 0) << status.out << status.err;
  for (const char* service : {"pioneer-sim", "sip-bridge", "fuzzy-controller"}) {
    const std::string line = status_line(status.out, service);
    EXPECT_TRUE(contains(line, " running ")) << status.out;
    EXPECT_TRUE(contains(line, "s ago")) << "no heartbeat for " << service << ":\n" << status.out;
  }

  const int bridge = mesh.pid("sip-bridge");
  ASSERT_GT(bridge, 1);
  ::kill(bridge, SIGKILL);
  ::usleep(200000);
  status = mesh.run({"status"});
  EXPECT_EQ(status.exit_code, 3) << status.out;
  EXPECT_TRUE(contains(status_line(status.out, "sip-bridge"), " down ")) << status.out;
  EXPECT_TRUE(contains(status.err, "stale pid file")) << status.err;
  EXPECT_FALSE(std::filesystem::exists(mesh.run_dir() + "/sip-bridge.pid"));

  const RunResult start = mesh.run({"start", "sip-bridge"});
  EXPECT_EQ(start.exit_code, 0) << start.out << start.err;
  EXPECT_NE(mesh.pid("sip-bridge"), bridge);
  std::ifstream args(mesh.run_dir() + "/sip-bridge.args");
  std::stringstream flags_text;
  flags_text << args.rdbuf();
  const std::string flags = flags_text.str();
  EXPECT_TRUE(contains(flags, "127.0.0.1:" + std::to_string(kPort))) << flags;

  const int controller = mesh.pid("fuzzy-controller");
  const RunResult restart = mesh.run({"restart", "fuzzy-controller"});
  EXPECT_EQ(restart.exit_code, 0) << restart.out << restart.err;
  EXPECT_NE(mesh.pid("fuzzy-controller"), controller);

  const RunResult logs = mesh.run({"logs", "pioneer-sim"});
  EXPECT_TRUE(contains(logs.out, "pioneer-sim ready")) << logs.out;

  const RunResult down = mesh.run({"down"});
  EXPECT_EQ(down.exit_code, 0) << down.out << down.err;
  const auto c = down.out.find("stopped fuzzy-controller");
  const auto b = down.out.find("stopped sip-bridge");
  const auto s = down.out.find("stopped pioneer-sim");
  ASSERT_NE(c, std::string::npos) << down.out;
  EXPECT_LT(c, b) << "the controller stops first:\n" << down.out;
  EXPECT_LT(b, s) << "then the bridge, then the rest:\n" << down.out;
  EXPECT_FALSE(std::filesystem::exists(mesh.run_dir() + "/pioneer-sim.pid"));
  status = mesh.run({"status"});
  EXPECT_EQ(status.exit_code, 3) << status.out;
}

// A socket of the test's own on 127.0.0.1:port.
class PortHolder {
 public:
  explicit PortHolder(int port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    ok_ = ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 && ::listen(fd_, 1) == 0;
  }
  ~PortHolder() { ::close(fd_); }
  bool ok() const { return ok_; }

 private:
  int fd_;
  bool ok_ = false;
};

TEST(Launcher, BusyPortSetOnTheCommandLineIsAnError) {
  PortHolder held(kPort + 1);
  ASSERT_TRUE(held.ok());
  Launcher mesh(temp_dir("launcher-port"));
  const RunResult up = mesh.run(up_sim("launcher-port", kPort + 1));
  EXPECT_NE(up.exit_code, 0);
  EXPECT_TRUE(contains(up.err, "TCP port " + std::to_string(kPort + 1) + " is in use")) << up.err;
  EXPECT_EQ(mesh.pid("pioneer-sim"), -1);
}

TEST(Launcher, BusyDefaultPortMovesToTheNextAndSaysSo) {
  PortHolder held(kPort + 2);
  ASSERT_TRUE(held.ok());
  const std::string dir = temp_dir("launcher-port-default");
  {
    std::ofstream p(dir + "/mine.profile");
    p << "# a test profile: the simulator alone, its default port busy\n"
      << "cyclonedds builtin\nset port " << kPort + 2 << "\n"
      << "service pioneer-sim --headless --world {worlds}/empty_room.yaml --port {port}\n";
  }
  Launcher mesh(dir + "/run");
  const RunResult up =
      mesh.run({"up", dir + "/mine.profile", "--domain", kDomain, "--robot", "launcher-default"});
  EXPECT_EQ(up.exit_code, 0) << up.out << up.err;
  EXPECT_TRUE(contains(up.out, "TCP port " + std::to_string(kPort + 2) + " is in use; taking " +
                                   std::to_string(kPort + 3)))
      << up.out;
  const RunResult logs = mesh.run({"logs", "pioneer-sim"});
  const std::string moved = std::to_string(kPort + 3);
  EXPECT_TRUE(contains(logs.out, "pioneer-sim ready: arcos 127.0.0.1:" + moved)) << logs.out;
}

// A profile of one quick service.
std::string controller_profile(const std::string& dir) {
  std::ofstream p(dir + "/controller.profile");
  p << "cyclonedds builtin\nservice fuzzy-controller --no-stereo\n";
  return dir + "/controller.profile";
}

TEST(Launcher, SameRobotOnTheGivenDomainIsReported) {
  const std::string dir = temp_dir("launcher-domain");
  const std::string profile = controller_profile(dir);
  Launcher first(dir + "/1");
  ASSERT_EQ(first.run({"up", profile, "--domain", kDomain, "--robot", "twice"}).exit_code, 0);
  Launcher second(dir + "/2");
  const RunResult up = second.run({"up", profile, "--domain", kDomain, "--robot", "twice"});
  EXPECT_NE(up.exit_code, 0);
  EXPECT_TRUE(
      contains(up.err, "fuzzy-controller of robot 'twice' already run(s) on domain " + kDomain))
      << up.out << up.err;
  EXPECT_EQ(second.pid("fuzzy-controller"), -1);
  // Another robot's mesh may share the domain.
  const RunResult other = second.run({"up", profile, "--domain", kDomain, "--robot", "other"});
  EXPECT_EQ(other.exit_code, 0) << other.out << other.err;
}

// The launcher copied into an installed tree (<prefix>/bin, <prefix>/share/pioneer-mesh) finds
// its library, programs and data there, not in the source tree.
TEST(Launcher, WorksFromAnInstalledTree) {
  namespace fs = std::filesystem;
  const std::string prefix = temp_dir("launcher-installed");
  const std::string src = PMESH_SOURCE_DIR;
  fs::create_directories(prefix + "/bin");
  fs::create_directories(prefix + "/share/pioneer-mesh");
  fs::copy_file(launcher_path(), prefix + "/bin/pioneer-mesh");
  for (const char* p :
       {"pioneer-sim", "sip-bridge", "stereo-depth", "fuzzy-controller", "pmesh-topic"})
    fs::create_symlink(program(p), prefix + "/bin/" + p);
  const std::vector<std::pair<std::string, std::string>> data = {
      {"lib", "/deploy/lib"},         {"profiles", "/deploy/profiles"},
      {"systemd", "/deploy/systemd"}, {"cyclonedds", "/deploy/cyclonedds"},
      {"worlds", "/sim_ode/worlds"},  {"rules", "/services/fuzzy_controller/rules"}};
  for (const auto& [name, from] : data)
    fs::create_directory_symlink(src + from, prefix + "/share/pioneer-mesh/" + name);

  const auto run = [&](std::vector<std::string> args) {
    // Neither CTest's PMESH_BIN_DIR nor a developer's build tree: only the prefix.
    std::vector<std::string> argv = {"/usr/bin/env",    "-u",
                                     "PMESH_BIN_DIR",   "-u",
                                     "PMESH_BUILD_DIR", prefix + "/bin/pioneer-mesh",
                                     "--run-dir",       prefix + "/run"};
    argv.insert(argv.end(), args.begin(), args.end());
    return run_program(argv, std::chrono::seconds(120));
  };
  RunResult r = run(up_sim("installed", kPort + 6));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::ifstream args(prefix + "/run/pioneer-sim.args");
  std::stringstream flags;
  flags << args.rdbuf();
  EXPECT_TRUE(contains(flags.str(), prefix + "/share/pioneer-mesh/worlds/corridor.yaml"))
      << flags.str();
  r = run({"status"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  r = run({"down"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  r = run({"build"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.err, "this is an installed tree")) << r.err;
}

// demo on the same pieces, without a terminal: a fixed simulated time, the summary, the picture.
TEST(Launcher, DemoWithoutATerminalRunsAndSummarises) {
  const std::string dir = temp_dir("launcher-demo");
  Launcher mesh(dir, {"PMESH_SKIP_BUILD=1"});
  const RunResult demo = mesh.run({"demo", "--duration", "4", "--domain", kDomain});
  EXPECT_EQ(demo.exit_code, 0) << demo.out << demo.err;
  EXPECT_TRUE(contains(demo.out, "summary:")) << demo.out;
  EXPECT_TRUE(contains(demo.out, "collisions 0")) << demo.out;
  // The stereo figures, from pmesh-probe on the mesh's topics.
  EXPECT_TRUE(contains(demo.out, "stereo: ")) << demo.out;
  EXPECT_TRUE(contains(demo.out, "controller steps used stereo")) << demo.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/trajectory.png")) << demo.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/sip-bridge.pid")) << "demo left the mesh up";
}

TEST(Launcher, BrokenProfileIsNamedWithItsLine) {
  const std::string dir = temp_dir("launcher-profile");
  {
    std::ofstream p(dir + "/bad.profile");
    p << "cyclonedds builtin\nservice pioneer-sim --port {nope}\n";
  }
  Launcher mesh(dir + "/run");
  RunResult up = mesh.run({"up", dir + "/bad.profile", "--domain", kDomain});
  EXPECT_NE(up.exit_code, 0);
  EXPECT_TRUE(contains(up.err, "bad.profile: {nope} is not set")) << up.err;
  {
    std::ofstream p(dir + "/bad.profile");
    p << "cyclonedds builtin\nservce pioneer-sim\n";
  }
  up = mesh.run({"up", dir + "/bad.profile", "--domain", kDomain});
  EXPECT_TRUE(contains(up.err, "bad.profile:2: unknown statement 'servce'")) << up.err;
  up = mesh.run({"up", "no-such-profile", "--domain", kDomain});
  EXPECT_TRUE(contains(up.err, "no profile 'no-such-profile' (the profiles: host-pc onboard sim"))
      << up.err;
}

TEST(Launcher, ASecuritySetIsCheckedBeforeAnythingStarts) {
  const std::string dir = temp_dir("launcher-security");
  Launcher mesh(dir + "/run");
  const RunResult up = mesh.run({"up", "sim", "--domain", kDomain, "--security", dir + "/none"});
  EXPECT_NE(up.exit_code, 0);
  EXPECT_TRUE(contains(up.err, "is not a DDS Security set (no governance.p7s")) << up.err;
  EXPECT_EQ(mesh.pid("pioneer-sim"), -1);
}

}  // namespace
}  // namespace pmesh::testing
