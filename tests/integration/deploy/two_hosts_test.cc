// Two hosts for real: two network namespaces joined by a veth pair, the robot side (the
// simulator as the robot on a pseudo-terminal, and the onboard profile: sip-bridge on that
// "serial port", fuzzy-controller) in one, the host-pc profile in the other, each with a
// Cyclone profile for that link alone (the veth interface, no multicast, unicast discovery to
// the two veth addresses). Checked across the link: the host side sees the robot side's
// heartbeats, WheelCommands published on the host side drive the simulated robot (and their
// end stops it, by the bridge's command timeout), and, when the simulator has a camera, its
// StereoFrames reach stereo-depth on the host side, whose results reach the robot side. Traffic
// stays inside the namespaces this test creates; they and every process in them are removed
// afterwards, also on failure. Skipped, saying why, where namespaces cannot be made (not root, no
// CAP_NET_ADMIN).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>

#include "launcher.h"
#include "tests/support/test_environment.h"

namespace pmesh::testing {
namespace {

using namespace std::chrono_literals;

std::string ip_tool() {
  for (const char* p : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"})
    if (::access(p, X_OK) == 0) return p;
  return "";
}

// The two namespaces and the veth pair; the destructor deletes what the constructor made.
class NamespacePair {
 public:
  NamespacePair(const std::string& tag, int subnet) : ip_(ip_tool()) {
    a_ = "pm" + tag + "a";
    b_ = "pm" + tag + "b";
    veth_a_ = "pmv" + tag + "a";
    veth_b_ = "pmv" + tag + "b";
    addr_a_ = "10.200." + std::to_string(subnet) + ".1";
    addr_b_ = "10.200." + std::to_string(subnet) + ".2";
    if (ip_.empty()) {
      why_not_ = "the ip tool (iproute2) is not installed";
      return;
    }
    const RunResult add = ip({"netns", "add", a_});
    if (add.exit_code != 0) {
      why_not_ = "cannot create a network namespace here (" + add.err + ")";
      return;
    }
    made_a_ = true;
    made_b_ = ip({"netns", "add", b_}).exit_code == 0;
    const std::vector<std::vector<std::string>> steps = {
        {"link", "add", veth_a_, "type", "veth", "peer", "name", veth_b_},
        {"link", "set", veth_a_, "netns", a_},
        {"link", "set", veth_b_, "netns", b_},
        {"-n", a_, "addr", "add", addr_a_ + "/24", "dev", veth_a_},
        {"-n", b_, "addr", "add", addr_b_ + "/24", "dev", veth_b_},
        {"-n", a_, "link", "set", "lo", "up"},
        {"-n", b_, "link", "set", "lo", "up"},
        {"-n", a_, "link", "set", veth_a_, "up"},
        {"-n", b_, "link", "set", veth_b_, "up"},
    };
    for (const auto& step : steps) {
      const RunResult r = ip(step);
      if (r.exit_code != 0) {
        why_not_ = "ip " + step[0] + " " + step[1] + " failed: " + r.err;
        return;
      }
    }
    ready_ = made_b_;
  }
  ~NamespacePair() {
    // Deleting a namespace takes its end of the veth pair, and so the pair, with it.
    if (made_a_) ip({"netns", "del", a_});
    if (made_b_) ip({"netns", "del", b_});
  }

  bool ready() const { return ready_; }
  const std::string& why_not() const { return why_not_; }
  std::vector<std::string> exec_in_a() const { return {ip_, "netns", "exec", a_}; }
  std::vector<std::string> exec_in_b() const { return {ip_, "netns", "exec", b_}; }
  const std::string& veth_a() const { return veth_a_; }
  const std::string& veth_b() const { return veth_b_; }
  const std::string& addr_a() const { return addr_a_; }
  const std::string& addr_b() const { return addr_b_; }

 private:
  RunResult ip(std::vector<std::string> args) const {
    args.insert(args.begin(), ip_);
    return run_program(args, 20s);
  }

  std::string ip_, a_, b_, veth_a_, veth_b_, addr_a_, addr_b_, why_not_;
  bool made_a_ = false, made_b_ = false, ready_ = false;
};

// The Cyclone profile of one side of the link: its veth only, unicast discovery to both ends.
std::string write_link_profile(const std::string& path, const std::string& interface,
                               const std::string& self, const std::string& peer) {
  std::ofstream f(path);
  f << "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain id=\"any\"><General>"
    << "<Interfaces><NetworkInterface name=\"" << interface << "\"/></Interfaces>"
    << "<AllowMulticast>false</AllowMulticast></General><Discovery>"
    << "<ParticipantIndex>auto</ParticipantIndex>"
    << "<MaxAutoParticipantIndex>20</MaxAutoParticipantIndex><Peers>"
    << "<Peer address=\"" << self << "\"/><Peer address=\"" << peer << "\"/>"
    << "</Peers></Discovery></Domain></CycloneDDS>\n";
  return path;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The status line of a service run on the other host.
bool elsewhere(const std::string& status, const std::string& service) {
  return std::regex_search(status, std::regex("(^|\\n)" + service + " +elsewhere "));
}

// The largest "v_mps" of the SimTruth lines in `json`.
double max_speed(const std::string& json) {
  double best = -1;
  static const std::regex v("\"v_mps\":(-?[0-9.eE+-]+)");
  for (auto it = std::sregex_iterator(json.begin(), json.end(), v); it != std::sregex_iterator();
       ++it)
    best = std::max(best, std::stod((*it)[1]));
  return best;
}

TEST(TwoHosts, OnboardAndHostPcProfilesAcrossAVethLink) {
  const int domain = test_domain();
  NamespacePair net(std::to_string(::getpid() % 100000), domain % 250);
  if (!net.ready()) GTEST_SKIP() << "two-host test skipped: " << net.why_not();

  const std::string dir = temp_dir("two-hosts");
  const std::string robot = "two-hosts";
  const std::string cdds_a =
      write_link_profile(dir + "/link-a.xml", net.veth_a(), net.addr_a(), net.addr_b());
  const std::string cdds_b =
      write_link_profile(dir + "/link-b.xml", net.veth_b(), net.addr_b(), net.addr_a());
  const std::vector<std::string> env_a = {"PMESH_DOMAIN=" + std::to_string(domain),
                                          "PMESH_ROBOT=" + robot, "PMESH_CDDS_CONFIG=" + cdds_a};
  const std::vector<std::string> env_b = {"PMESH_DOMAIN=" + std::to_string(domain),
                                          "PMESH_ROBOT=" + robot, "PMESH_CDDS_CONFIG=" + cdds_b,
                                          "PMESH_STATUS_WAIT=2"};

  // The robot: the simulator, its ARCOS on a pseudo-terminal as a real P3-AT's serial port.
  Launcher robot_side(dir + "/robot", env_a, net.exec_in_a());
  const std::string tty = dir + "/robot/ttyP3AT";
  // With a simulated camera, its frames go to stereo-depth on the host PC, across the link.
  const bool camera =
      contains(run_program({program("pioneer-sim"), "--help"}).out, "--write-camera-calibration");
  const std::string calibration = dir + "/robot/camera.yaml";
  std::vector<std::string> sim = {"start",
                                  "pioneer-sim",
                                  "--headless",
                                  "--world",
                                  std::string(PMESH_SOURCE_DIR) + "/sim_ode/worlds/corridor.yaml",
                                  "--port",
                                  "8101",
                                  "--pty",
                                  tty,
                                  "--speed",
                                  "2",
                                  "--seed",
                                  "1"};
  if (camera) {
    // A tool mode of the simulator: it writes the rig's true calibration and exits.
    std::filesystem::create_directories(dir + "/robot");
    const RunResult written =
        run_program({program("pioneer-sim"), "--world",
                     std::string(PMESH_SOURCE_DIR) + "/sim_ode/worlds/corridor.yaml",
                     "--write-camera-calibration", calibration});
    ASSERT_EQ(written.exit_code, 0) << written.out << written.err;
  }
  RunResult r = robot_side.run(sim);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;

  Launcher onboard(dir + "/onboard", env_a, net.exec_in_a());
  r = onboard.run({"up", "onboard", "--set", "serial=" + tty});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "Cyclone profile " + cdds_a)) << r.out;

  Launcher host_pc(dir + "/host-pc", env_b, net.exec_in_b());
  r = host_pc.run({"up", "host-pc", "--set", "calibration=" + calibration});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::printf("%s", r.out.c_str());
  EXPECT_TRUE(contains(r.out, "started pioneer-dashboard")) << r.out;

  // Across the link, the host PC sees the robot side's services beating.
  std::string status;
  for (int i = 0; i < 10; ++i) {
    status = host_pc.run({"status"}).out;
    if (elsewhere(status, "sip-bridge") && elsewhere(status, "fuzzy-controller") &&
        elsewhere(status, "pioneer-sim"))
      break;
    std::this_thread::sleep_for(1s);
  }
  std::printf("host-pc status:\n%s", status.c_str());
  ASSERT_TRUE(elsewhere(status, "sip-bridge")) << status;
  EXPECT_TRUE(elsewhere(status, "fuzzy-controller")) << status;

  if (camera) {  // StereoFrame A -> B, StereoObstacle B -> A: read on the robot side.
    EXPECT_TRUE(contains(r.out, "started stereo-depth")) << r.out;
    std::vector<std::string> obstacles = net.exec_in_a();
    for (const std::string& a :
         {program("pmesh-topic"), std::string("--domain"), std::to_string(domain),
          std::string("--robot"), robot, std::string("--cdds-config"), cdds_a, std::string("echo"),
          std::string("StereoObstacle"), std::string("--count"), std::string("3"),
          std::string("--timeout"), std::string("30")})
      obstacles.push_back(a);
    const RunResult seen = run_program(obstacles, 40s);
    EXPECT_EQ(seen.exit_code, 0) << "no StereoObstacle from the host PC reached the robot side: "
                                 << seen.err;
  } else {
    std::printf("StereoFrame across the link: not checked, the simulator has no camera yet\n");
  }

  // The host PC drives: the onboard controller steps aside, WheelCommands cross the link.
  r = onboard.run({"stop", "fuzzy-controller"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::vector<std::string> pub = net.exec_in_b();
  for (const std::string& a :
       {program("pmesh-topic"), std::string("--domain"), std::to_string(domain),
        std::string("--robot"), robot, std::string("--cdds-config"), cdds_b, std::string("pub"),
        std::string("WheelCommand"), std::string(R"({"left_mps": 0.2, "right_mps": 0.2})"),
        std::string("--rate"), std::string("10")})
    pub.push_back(a);
  std::vector<std::string> echo = net.exec_in_b();
  for (const std::string& a :
       {program("pmesh-topic"), std::string("--domain"), std::to_string(domain),
        std::string("--robot"), robot, std::string("--cdds-config"), cdds_b, std::string("echo"),
        std::string("SimTruth"), std::string("--count"), std::string("20"),
        std::string("--timeout"), std::string("30")})
    echo.push_back(a);
  double driven = -1;
  {
    ChildProcess driver(pub);
    for (int i = 0; i < 4 && driven < 0.15; ++i)
      driven = max_speed(run_program(echo, 40s).out);
    EXPECT_TRUE(driver.running()) << driver.stderr_text();
  }
  std::printf(
      "across the link: WheelCommand 0.2 m/s from the host PC -> simulated robot at %.3f "
      "m/s\n",
      driven);
  EXPECT_GT(driven, 0.15) << "the host PC's WheelCommands did not drive the robot";

  // Commands stopped: the bridge's command timeout stops the robot (seen from the host PC).
  double after = 1;
  for (int i = 0; i < 6 && after > 0.02; ++i) {
    std::this_thread::sleep_for(1s);
    std::vector<std::string> one = echo;
    one[one.size() - 3] = "1";  // --count 1: the latest
    after = max_speed(run_program(one, 40s).out);
  }
  EXPECT_LE(after, 0.02) << "the robot kept moving after the host PC's commands stopped";
}

}  // namespace
}  // namespace pmesh::testing
