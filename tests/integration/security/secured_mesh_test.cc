// The mesh with DDS Security, as real processes on loopback: pioneer-sim and sip-bridge with
// their identities, pmesh-topic with the operator's, the topic tool's, none, a foreign CA's or an
// expired one. Only an identity whose permissions grant WheelCommand drives the robot; one
// without an identity sees none of the mesh's topics; the others are refused, and say why.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <regex>
#include <sstream>

#include "idl/json/topic_json.h"
#include "tests/integration/security/security_set_fixture.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh::testing {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;
using ::testing::Not;
using Json = nlohmann::ordered_json;

const std::string kRobot = "secure-bot";
const std::string kWorld =
    std::string(PMESH_SOURCE_DIR) + "/tests/integration/sip_bridge/worlds/box_ahead.yaml";

std::string domain() {
  return std::to_string(test_domain());
}

std::vector<std::string> secured(std::vector<std::string> argv, const std::string& identity,
                                 const std::string& set) {
  argv.insert(argv.end(), {"--security", set, "--security-identity", identity});
  return argv;
}

std::vector<std::string> topic_tool(std::vector<std::string> args) {
  std::vector<std::string> argv{program("pmesh-topic"), "--domain", domain(), "--robot", kRobot};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

std::string logs(ChildProcess& p) {
  return p.stdout_text() + p.stderr_text();
}

// The newest RobotState pmesh-topic echo printed, as JSON (null when none): its last whole line.
nlohmann::ordered_json last_state(const std::string& out) {
  const auto end = out.rfind('\n');
  if (end == std::string::npos) return {};
  const auto begin = out.rfind('\n', end - 1);
  const std::string line = out.substr(begin == std::string::npos ? 0 : begin + 1,
                                      end - (begin == std::string::npos ? 0 : begin + 1));
  if (line.empty() || line[0] != '{') return {};
  return json::parse_json_text(line);
}

// pioneer-sim and sip-bridge, secured, for the whole suite; a secured observer (the topic tool's
// identity, read-only) echoing RobotState throughout.
class SecuredMesh : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto& sets = security_sets();
    ASSERT_FALSE(sets.robot.empty());
    sim_ = std::make_unique<ChildProcess>(
        secured({program("pioneer-sim"), "--domain", domain(), "--robot", kRobot, "--world", kWorld,
                 "--speed", "1", "--sonar-noise", "0", "--port", "0"},
                "pioneer-sim", sets.robot));
    ASSERT_TRUE(sim_->wait_for_output("pioneer-sim ready", 30000ms)) << logs(*sim_);
    std::smatch m;
    const std::string out = sim_->stdout_text();
    ASSERT_TRUE(std::regex_search(out, m, std::regex("ready: arcos [0-9.]+:([0-9]+)")));
    bridge_ = std::make_unique<ChildProcess>(
        secured({program("sip-bridge"), "--domain", domain(), "--robot", kRobot, "--tcp",
                 "127.0.0.1:" + m[1].str()},
                "sip-bridge", sets.robot));
    observer_ = std::make_unique<ChildProcess>(
        secured(topic_tool({"echo", "RobotState", "--count", "0", "--timeout", "0"}), "pmesh-topic",
                sets.robot));
  }
  static void TearDownTestSuite() {
    observer_.reset();
    bridge_.reset();
    sim_.reset();
  }

  // Waits until the observer's newest RobotState satisfies `condition` (a failure guard).
  static bool wait_for_state(const std::function<bool(const nlohmann::ordered_json&)>& condition,
                             std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      const auto state = last_state(observer_->stdout_text());
      if (!state.is_null() && condition(state)) return true;
      std::this_thread::sleep_for(100ms);
    }
    return false;
  }

  static std::string mesh_logs() {
    return "--- sim:\n" + logs(*sim_) + "--- bridge:\n" + logs(*bridge_) + "--- observer:\n" +
           observer_->stderr_text();
  }

  static inline std::unique_ptr<ChildProcess> sim_, bridge_, observer_;
};

TEST_F(SecuredMesh, ThePartsFindEachOther) {
  // The secured observer reads the secured bridge's state: authenticated, permitted, decrypted.
  ASSERT_TRUE(wait_for_state([](const Json& s) { return s["link"] == "LINK_CONNECTED"; }, 60s))
      << mesh_logs();
}

TEST_F(SecuredMesh, WithoutAnIdentityNoTopicIsSeenAndNoCommandArrives) {
  ASSERT_TRUE(wait_for_state([](const Json& s) { return s["link"] == "LINK_CONNECTED"; }, 60s))
      << mesh_logs();
  // list: the mesh's participants do not even show their topics to an unauthenticated one.
  const auto list = run_program(topic_tool({"list", "--wait", "3"}), 60s);
  EXPECT_THAT(list.out, Not(HasSubstr("RobotState")));
  EXPECT_THAT(list.out, Not(HasSubstr("SonarScan")));
  EXPECT_THAT(list.out, Not(HasSubstr("SimTruth")));
  EXPECT_THAT(list.out, Not(HasSubstr("ServiceStatus")));
  // echo: nothing arrives.
  const auto echo =
      run_program(topic_tool({"echo", "RobotState", "--count", "1", "--timeout", "3"}));
  EXPECT_EQ(echo.exit_code, 1) << echo.out << echo.err;
  EXPECT_THAT(echo.err, HasSubstr("0 writers matched"));
  // pub: the bridge's reader never matches this writer, so the robot gets no command.
  const auto pub =
      run_program(topic_tool({"pub", "WheelCommand", R"({"left_mps": -0.2, "right_mps": -0.2})",
                              "--rate", "10", "--count", "20", "--wait-for-readers", "3"}));
  EXPECT_EQ(pub.exit_code, 0) << pub.err;
  EXPECT_THAT(pub.err, HasSubstr("no reader of WheelCommand matched"));
  // The bridge's own report, a RobotState written after the pub ended, shows no command taken.
  const uint64_t after = last_state(observer_->stdout_text())["seq"].get<uint64_t>();
  ASSERT_TRUE(wait_for_state([&](const Json& s) { return s["seq"].get<uint64_t>() > after; }, 10s));
  const auto state = last_state(observer_->stdout_text());
  EXPECT_EQ(state["commanded_left_mps"], 0.0) << state.dump();
  EXPECT_EQ(state["v_mps"], 0.0) << state.dump();
}

TEST_F(SecuredMesh, AReadOnlyIdentityReadsButCannotWriteWheelCommand) {
  const std::string set = security_sets().robot;
  const auto pub = run_program(
      secured(topic_tool({"pub", "WheelCommand", R"({"left_mps": -0.2, "right_mps": -0.2})",
                          "--count", "1", "--wait-for-readers", "0"}),
              "pmesh-topic", set));
  EXPECT_EQ(pub.exit_code, 1) << pub.out << pub.err;
  EXPECT_THAT(pub.err, HasSubstr("creating writer for WheelCommand: Not Allowed By Security"));
  EXPECT_THAT(pub.err, HasSubstr("permissions do not grant it"));
  // The same identity reads what it may.
  const auto echo = run_program(secured(
      topic_tool({"echo", "SonarScan", "--count", "1", "--timeout", "30"}), "pmesh-topic", set));
  EXPECT_EQ(echo.exit_code, 0) << echo.err;
  EXPECT_THAT(echo.out, HasSubstr("\"robot\":\"" + kRobot + "\""));
  // And the bridge got no command from it.
  EXPECT_EQ(last_state(observer_->stdout_text())["commanded_left_mps"], 0.0);
}

TEST_F(SecuredMesh, TheOperatorsWheelCommandDrivesTheRobot) {
  ChildProcess pub(secured(topic_tool({"pub", "WheelCommand",
                                       R"({"left_mps": -0.2, "right_mps": -0.2})", "--rate", "10"}),
                           "operator", security_sets().robot));
  ASSERT_TRUE(wait_for_state(
      [](const Json& s) {
        return s["commanded_left_mps"].get<double>() < -0.19 && s["v_mps"].get<double>() < -0.15 &&
               s["x_m"].get<double>() < -0.05;
      },
      60s))
      << mesh_logs() << logs(pub);
  pub.stop();
}

TEST_F(SecuredMesh, ACertificateOfAnotherCaIsRefused) {
  const auto echo =
      run_program(secured(topic_tool({"echo", "RobotState", "--count", "1", "--timeout", "4"}),
                          "pmesh-topic", security_sets().foreign));
  EXPECT_EQ(echo.exit_code, 1) << echo.out << echo.err;
  EXPECT_THAT(echo.err, HasSubstr("0 writers matched"));
  // The mesh's side says why, in words: the handshake failed on the certificate.
  EXPECT_THAT(logs(*bridge_) + logs(*sim_) + observer_->stderr_text(),
              HasSubstr("Certificate not valid"));
}

TEST_F(SecuredMesh, AnExpiredCertificateIsRefused) {
  const auto echo =
      run_program(secured(topic_tool({"echo", "RobotState", "--count", "1", "--timeout", "4"}),
                          SecuritySets::kExpiredIdentity, security_sets().robot));
  EXPECT_EQ(echo.exit_code, 1) << echo.out << echo.err;
  EXPECT_THAT(echo.err, HasSubstr("certificate has expired"));
  EXPECT_THAT(echo.err, HasSubstr("with DDS Security identity 'expired'"));
}

TEST_F(SecuredMesh, AMissingIdentityIsNamedBeforeJoining) {
  const auto echo = run_program(secured(topic_tool({"echo", "RobotState", "--timeout", "1"}),
                                        "nobody", security_sets().robot));
  EXPECT_NE(echo.exit_code, 0);
  EXPECT_THAT(echo.err, HasSubstr("no identity 'nobody'"));
}

}  // namespace
}  // namespace pmesh::testing
