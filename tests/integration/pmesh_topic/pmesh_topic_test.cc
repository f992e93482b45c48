// pmesh-topic as people use it: pub -> echo in JSON with every field equal, list shows topics
// with their type, hz reports a rate, bad input gets clear errors and exit code 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>

#include "idl/json/topic_json.h"
#include "idl/runtime/reader.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"
#include "tests/unit/idl/topic_samples.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

std::vector<std::string> tool(std::vector<std::string> args) {
  std::vector<std::string> argv{testing::program("pmesh-topic")};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back("--domain");
  argv.push_back(std::to_string(testing::test_domain()));
  return argv;
}

// Writes `text` to a file of the test and returns "@path" for pub.
std::string json_file(const std::string& name, const std::string& text) {
  static const std::string dir = testing::temp_dir("pmesh-topic-json");
  const std::string path = dir + "/" + name + ".json";
  std::ofstream(path) << text;
  return "@" + path;
}

template <typename T>
class PubEcho : public ::testing::Test {};

using TopicTypes = ::testing::Types<pmesh_SonarScan, pmesh_RobotState, pmesh_WheelCommand,
                                    pmesh_StereoFrame, pmesh_StereoObstacle, pmesh_ControllerTrace,
                                    pmesh_SimTruth, pmesh_ServiceStatus>;
TYPED_TEST_SUITE(PubEcho, TopicTypes);

TYPED_TEST(PubEcho, EchoPrintsWhatPubSentWithEveryField) {
  const std::string topic(TopicTraits<TypeParam>::name);
  const std::string robot = ("pe-" + topic).substr(0, 31);
  auto expected = testing::make_sample<TypeParam>(robot, 6);
  const std::string text = json::sample_to_json(*expected).dump();

  testing::ChildProcess echo(
      tool({"echo", topic, "--count", "1", "--timeout", "60", "--robot", robot}));
  // At a rate, so that a sample the reader was not yet matched for is followed by another.
  testing::ChildProcess pub(
      tool({"pub", topic, json_file(topic, text), "--rate", "5", "--robot", robot}));
  const auto code = echo.wait(90s);
  ASSERT_EQ(code, 0) << "echo: " << echo.stderr_text() << "\npub: " << pub.stderr_text();
  const std::string out = echo.stdout_text();
  ASSERT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  const auto got = json::sample_from_json<TypeParam>(json::parse_json_text(out));
  EXPECT_GE(got->seq, 1u);  // stamped by pub's writer
  expected->seq = got->seq;
  testing::expect_equal(*expected, *got, "echo of " + topic);
}

TEST(Pub, FillsRobotSeqAndStampWhenTheJsonLeavesThemOut) {
  const std::string robot = "pub-defaults";
  testing::ChildProcess echo(
      tool({"echo", "WheelCommand", "--count", "2", "--timeout", "60", "--robot", robot}));
  const auto before = std::chrono::system_clock::now();
  testing::ChildProcess pub(tool({"pub", "WheelCommand", R"({"left_mps": 0.25, "right_mps": -0.5})",
                                  "--rate", "5", "--robot", robot}));
  ASSERT_EQ(echo.wait(90s), 0) << echo.stderr_text() << pub.stderr_text();
  std::istringstream lines(echo.stdout_text());
  std::string first, second;
  std::getline(lines, first);
  std::getline(lines, second);
  const auto a = json::parse_json_text(first);
  const auto b = json::parse_json_text(second);
  EXPECT_EQ(a["robot"], robot);
  EXPECT_EQ(a["left_mps"], 0.25);
  EXPECT_EQ(a["right_mps"], -0.5);
  EXPECT_EQ(b["seq"].get<uint64_t>(), a["seq"].get<uint64_t>() + 1);
  const int64_t started_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(before.time_since_epoch()).count();
  EXPECT_GT(a["stamp_ns"].get<int64_t>(), started_ns - 1'000'000'000);  // a stamp of now, not 0
  EXPECT_GT(b["stamp_ns"].get<int64_t>(),
            a["stamp_ns"].get<int64_t>());  // a fresh stamp per sample
}

TEST(Pub, InterruptedWheelCommandsEndWithAStop) {
  const std::string robot = "pub-stop";
  Participant participant(testing::test_participant_config("pub-stop-reader"));
  Reader<pmesh_WheelCommand> reader(participant, {.qos = std::nullopt, .robot = robot});
  testing::ChildProcess pub(tool({"pub", "WheelCommand", R"({"left_mps": 0.3, "right_mps": 0.3})",
                                  "--rate", "20", "--robot", robot}));
  bool moving = false;
  for (int i = 0; i < 300 && !moving; ++i) {
    reader.take_each([&](const pmesh_WheelCommand& c,
                         const dds_sample_info_t&) { moving = moving || c.left_mps > 0; },
                     100ms);
  }
  ASSERT_TRUE(moving) << pub.stderr_text();
  pub.signal(SIGTERM);
  // Keep taking while pub shuts down: WheelCommands have a lifespan, so a stop left unread in the
  // reader for long would expire there.
  float last_left = -1, last_right = -1;
  auto record = [&](const pmesh_WheelCommand& c, const dds_sample_info_t&) {
    last_left = c.left_mps;
    last_right = c.right_mps;
  };
  std::optional<int> code;
  for (int i = 0; i < 600 && !code; ++i) {
    reader.take_each(record, 50ms);
    code = pub.wait(0ms);
  }
  ASSERT_EQ(code, 0) << pub.stderr_text();
  while (reader.take_each(record, 300ms) > 0) {
  }
  EXPECT_EQ(last_left, 0.0f);
  EXPECT_EQ(last_right, 0.0f);
}

TEST(List, ShowsAPublishedTopicWithItsType) {
  testing::ChildProcess pub(tool({"pub", "StereoObstacle", R"({"obstacle": true})", "--rate", "10",
                                  "--robot", "list-robot", "--wait-for-readers", "0"}));
  std::string out;
  bool found = false;
  for (int attempt = 0; attempt < 10 && !found; ++attempt) {
    const auto result = testing::run_program(tool({"list", "--wait", "1.5"}), 60s);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    out = result.out;
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);) {
      std::istringstream words(line);
      std::string topic, type;
      int writers = 0;
      words >> topic >> type >> writers;
      found =
          found || (topic == "StereoObstacle" && type == "pmesh::StereoObstacle" && writers >= 1);
    }
  }
  EXPECT_TRUE(found) << out;
  EXPECT_THAT(out, HasSubstr("TOPIC"));
}

TEST(Hz, ReportsARate) {
  testing::ChildProcess pub(tool({"pub", "SonarScan", R"({"min_range_m": 0.1})", "--rate", "20",
                                  "--robot", "hz-robot", "--wait-for-readers", "0"}));
  const auto result = testing::run_program(
      tool({"hz", "SonarScan", "--duration", "3", "--robot", "hz-robot"}), 60s);
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  const auto at = result.out.find("total SonarScan: rate ");
  ASSERT_NE(at, std::string::npos) << result.out;
  const double rate =
      std::stod(result.out.substr(at + std::string("total SonarScan: rate ").size()));
  EXPECT_GT(rate, 0.0) << result.out;
  EXPECT_THAT(result.out, HasSubstr("lost "));
}

TEST(Errors, UnknownTopicListsTheKnownOnes) {
  for (const char* command : {"echo", "hz"}) {
    const auto result = testing::run_program(tool({command, "SonarScna"}), 30s);
    EXPECT_EQ(result.exit_code, 2) << command;
    EXPECT_THAT(result.err,
                HasSubstr("unknown topic 'SonarScna'; known topics: ControllerTrace, RobotState"));
  }
  const auto result = testing::run_program(tool({"pub", "Nope", "{}"}), 30s);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("unknown topic 'Nope'"));
}

TEST(Errors, MalformedJsonSaysWhere) {
  const auto result =
      testing::run_program(tool({"pub", "WheelCommand", R"({"left_mps": 0.2,, })"}), 30s);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("malformed JSON at byte 18"));
}

TEST(Errors, BadFieldsAreNamed) {
  auto result =
      testing::run_program(tool({"pub", "SonarScan", R"({"readings": [{"rnage_m": 1}]})"}), 30s);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("SonarScan: unknown field 'rnage_m' in readings[0]"));
  result = testing::run_program(tool({"pub", "WheelCommand", R"({"left_mps": "fast"})"}), 30s);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("WheelCommand: field 'left_mps': expected a number"));
  result = testing::run_program(tool({"pub", "WheelCommand", "@/nonexistent/file.json"}), 30s);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("cannot read JSON file '/nonexistent/file.json'"));
}

TEST(Errors, BadFlagsAndHelp) {
  EXPECT_EQ(testing::run_program(tool({"echo"}), 30s).exit_code, 2);  // no topic
  EXPECT_EQ(testing::run_program(tool({"frobnicate"}), 30s).exit_code, 2);
  EXPECT_EQ(testing::run_program(tool({"echo", "SonarScan", "--qos", "depth=many"}), 30s).exit_code,
            2);
  for (const char* command : {"list", "echo", "hz", "pub"}) {
    const auto help =
        testing::run_program({testing::program("pmesh-topic"), command, "--help"}, 30s);
    EXPECT_EQ(help.exit_code, 0) << command;
    EXPECT_THAT(help.out, HasSubstr("Usage:")) << command;
  }
}

TEST(Echo, TimesOutWithAMessageAndExitCode1) {
  const auto result = testing::run_program(tool({"echo", "RobotState", "--count", "1", "--timeout",
                                                 "1", "--robot", "nobody-publishes-this"}),
                                           30s);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.err, HasSubstr("timed out after 1.0 s with 0 of 1 samples of RobotState"));
}

}  // namespace
}  // namespace pmesh
