// What crosses the loopback wire: a marker (a robot name, the key of every sample) that
// pmesh-topic pub sends and pmesh-topic echo receives appears in plain text in the captured
// packets without DDS Security, and nowhere in them with it, while echo still receives it.
// Needs a raw socket (root or CAP_NET_RAW); skipped with a message otherwise.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "tests/integration/security/loopback_capture.h"
#include "tests/integration/security/security_set_fixture.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh::testing {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

struct Exchange {
  int echo_code = -1;
  std::string echo_out;
  std::string logs;
  uint64_t packets = 0;
  uint64_t packets_with_marker = 0;
};

// pub -> echo of one RobotState keyed `marker`, under a capture of lo; `set` empty: unsecured.
Exchange pub_echo_under_capture(const std::string& marker, const std::string& set) {
  auto with = [&](std::vector<std::string> argv, const std::string& identity) {
    argv.insert(argv.begin(), {program("pmesh-topic"), "--domain", std::to_string(test_domain()),
                               "--robot", marker});
    if (!set.empty()) argv.insert(argv.end(), {"--security", set, "--security-identity", identity});
    return argv;
  };
  LoopbackCapture capture(marker);
  Exchange result;
  if (capture.error()) return result;
  ChildProcess echo(with({"echo", "RobotState", "--count", "1", "--timeout", "60"}, "pmesh-topic"));
  ChildProcess pub(with({"pub", "RobotState", R"({"v_mps": 0.25})", "--rate", "5"}, "sip-bridge"));
  result.echo_code = echo.wait(90s).value_or(-1);
  pub.stop();
  result.echo_out = echo.stdout_text();
  result.logs = echo.stderr_text() + pub.stderr_text();
  result.packets = capture.packets();
  result.packets_with_marker = capture.packets_with_marker();
  return result;
}

TEST(WireEncryption, TheMarkerIsInPlainTextWithoutSecurityAndNotWithIt) {
  {
    LoopbackCapture probe("probe");
    if (probe.error()) GTEST_SKIP() << "cannot capture loopback traffic: " << *probe.error();
  }
  const std::string set = security_sets().robot;
  ASSERT_FALSE(set.empty());
  const std::string plain_marker = "wire-plain-" + std::to_string(::getpid());
  const std::string secret_marker = "wire-secret-" + std::to_string(::getpid());

  const Exchange plain = pub_echo_under_capture(plain_marker, "");
  ASSERT_EQ(plain.echo_code, 0) << plain.logs;
  EXPECT_THAT(plain.echo_out, HasSubstr("\"robot\":\"" + plain_marker + "\""));
  RecordProperty("plain_packets_with_marker", std::to_string(plain.packets_with_marker));
  EXPECT_GT(plain.packets_with_marker, 0u) << plain.packets << " packets captured";

  const Exchange secret = pub_echo_under_capture(secret_marker, set);
  ASSERT_EQ(secret.echo_code, 0) << secret.logs;
  EXPECT_THAT(secret.echo_out, HasSubstr("\"robot\":\"" + secret_marker + "\""));
  RecordProperty("secured_packets", std::to_string(secret.packets));
  EXPECT_GT(secret.packets, 0u);
  EXPECT_EQ(secret.packets_with_marker, 0u) << "the marker crossed the wire in plain text";
}

}  // namespace
}  // namespace pmesh::testing
