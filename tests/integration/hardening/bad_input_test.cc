// Bad input given to the real programs: a start pose inside a box or outside the world, files
// that never end (a device as a world, a rule base, a JSON sample), JSON nested deep enough to
// overflow a recursive printer. Each is refused with a clear message, never a crash or a hang.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;

std::vector<std::string> sim(std::vector<std::string> extra) {
  std::vector<std::string> argv{testing::program("pioneer-sim"),
                                "--port",
                                "0",
                                "--domain",
                                std::to_string(testing::test_domain()),
                                "--robot",
                                "hardening",
                                "--duration",
                                "1",
                                "--speed",
                                "max"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

bool crashed(int code) {
  return code >= 128;  // killed by a signal (a stack overflow, an abort)
}

TEST(BadInput, AStartPoseInsideABoxIsRefused) {
  // corridor.yaml's cabinet stands at (3.0, 0.6), 0.5 x 0.8 m.
  const auto r = testing::run_program(
      sim({"--world", "sim_ode/worlds/corridor.yaml", "--start-pose", "3.0,0.5,0"}), 60s);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(crashed(r.exit_code));
  EXPECT_NE(r.err.find("--start-pose: the robot's footprint at (3.00, 0.50) overlaps obstacle "
                       "'cabinet'"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out.find("pioneer-sim ready"), std::string::npos) << "it must not start";
}

TEST(BadInput, AStartPoseOutsideTheWorldOrNotANumberIsRefused) {
  auto r = testing::run_program(
      sim({"--world", "sim_ode/worlds/corridor.yaml", "--start-pose", "500,0,0"}), 60s);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("outside the world"), std::string::npos) << r.err;
  r = testing::run_program(sim({"--start-pose", "nan,0,0"}), 60s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--start-pose"), std::string::npos) << r.err;
  r = testing::run_program(sim({"--start-pose", "0,1e300,0"}), 60s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--start-pose y: 1e+300 is not a finite number within [-10000, 10000] m"),
            std::string::npos)
      << r.err;
}

TEST(BadInput, ADurationThatWouldOverflowIsRefused) {
  const auto r = testing::run_program(sim({"--duration", "1e10"}), 60s);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--duration"), std::string::npos) << r.err;
}

TEST(BadInput, ADeviceGivenAsAWorldIsRefusedAtOnce) {
  const auto r = testing::run_program(sim({"--world", "/dev/zero"}), 60s);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(crashed(r.exit_code));
  EXPECT_NE(r.err.find("/dev/zero"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
}

TEST(BadInput, ADeviceGivenAsARuleBaseIsRefused) {
  const auto r = testing::run_program(
      {testing::program("fuzzy-controller"), "--rules", "/dev/zero", "--eval", "1", "1", "1"}, 60s);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
}

TEST(BadInput, DeepJsonIsRefusedWithoutACrash) {
  // On the command line (one argument may hold at most 128 KiB) and, a million levels deep, in
  // a file.
  const std::string dir = testing::temp_dir("hardening_json");
  const std::string file = dir + "/deep.json";
  {
    std::ofstream out(file);
    out << std::string(1000000, '[') << std::string(1000000, ']');
  }
  const std::string deep = std::string(50000, '[') + std::string(50000, ']');
  for (const std::string& arg : {std::string("{\"left_mps\": ") + deep + "}", "@" + file}) {
    const auto r = testing::run_program({testing::program("pmesh-topic"), "pub", "WheelCommand",
                                         arg, "--domain", std::to_string(testing::test_domain())},
                                        60s);
    EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 300);
    EXPECT_NE(r.err.find("nested deeper than 64 levels"), std::string::npos)
        << r.err.substr(0, 300);
    EXPECT_LT(r.err.size(), 300u) << "the message quotes a short excerpt only";
  }
}

TEST(BadInput, ADeviceGivenAsAJsonFileIsRefused) {
  const auto r = testing::run_program(
      {testing::program("pmesh-topic"), "pub", "WheelCommand", "@/dev/zero"}, 60s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace pmesh
