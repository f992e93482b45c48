// Every topic type goes through real DDS on loopback and comes back field-equal, including a
// full-size (640x480) stereo pair; and samples cross between two separate processes.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>

#include "idl/json/topic_json.h"
#include "idl/runtime/reader.h"
#include "idl/runtime/writer.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"
#include "tests/unit/idl/topic_samples.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;

// Writes `sample` as it is until the reader has one of `robot`'s samples (best-effort topics may
// drop the first ones while discovery settles, and large ones may lose a fragment), then checks
// the first received sample field by field against what was written.
template <typename T>
void expect_round_trip(const OwnedSample<T>& sample, const std::string& robot) {
  Participant participant(testing::test_participant_config(robot));
  Writer<T> writer(participant);
  Reader<T> reader(participant, {.qos = std::nullopt, .robot = robot});
  ASSERT_TRUE(writer.wait_for_readers(1, 20s));
  bool received = false;
  for (int attempt = 0; attempt < 100 && !received; ++attempt) {
    writer.write_raw(*sample);
    reader.take_each(
        [&](const T& got, const dds_sample_info_t&) {
          if (received) return;
          received = true;
          testing::expect_equal(*sample, got, std::string(TopicTraits<T>::name));
        },
        200ms);
  }
  EXPECT_TRUE(received) << TopicTraits<T>::name << ": nothing came back";
}

template <typename T>
class DdsRoundTrip : public ::testing::Test {};

using TopicTypes = ::testing::Types<pmesh_SonarScan, pmesh_RobotState, pmesh_WheelCommand,
                                    pmesh_StereoFrame, pmesh_StereoObstacle, pmesh_ControllerTrace,
                                    pmesh_SimTruth, pmesh_ServiceStatus>;
TYPED_TEST_SUITE(DdsRoundTrip, TopicTypes);

TYPED_TEST(DdsRoundTrip, WrittenAndReadBackFieldEqual) {
  const std::string robot = "rt-" + std::string(TopicTraits<TypeParam>::name);
  expect_round_trip(testing::make_sample<TypeParam>(robot, 5), robot.substr(0, 31));
}

TEST(DdsRoundTripLarge, FullSizeStereoPair) {
  expect_round_trip(testing::make_stereo_frame("rt-vga", 640, 480, 11), "rt-vga");
}

TEST(DdsRoundTripLarge, FullSequenceBounds) {
  // Sequences filled to their IDL bounds pass through DDS.
  auto scan = testing::make_sample<pmesh_SonarScan>("rt-bounds");
  allocate_elements(scan->readings, 32);
  for (uint32_t i = 0; i < 32; ++i)
    scan->readings._buffer[i].range_m = 0.1f * static_cast<float>(i);
  expect_round_trip(scan, "rt-bounds");
  auto trace = testing::make_sample<pmesh_ControllerTrace>("rt-bounds");
  allocate_elements(trace->rules, 128);
  for (uint32_t i = 0; i < 128; ++i)
    trace->rules._buffer[i].degree = 0.01f * static_cast<float>(i);
  expect_round_trip(trace, "rt-bounds");
}

TEST(TwoProcesses, SamplesFromAnotherProcessArriveFieldEqual) {
  // The other process is pmesh-topic pub, publishing a distinctive SonarScan given as JSON.
  const std::string robot = "two-proc";
  auto expected = testing::make_sample<pmesh_SonarScan>(robot, 7);
  const std::string file = testing::temp_dir("two-proc") + "/scan.json";
  std::ofstream(file) << json::sample_to_json(*expected).dump();

  Participant participant(testing::test_participant_config("two-proc-reader"));
  Reader<pmesh_SonarScan> reader(participant, {.qos = std::nullopt, .robot = robot});
  testing::ChildProcess publisher({testing::program("pmesh-topic"), "pub", "SonarScan", "@" + file,
                                   "--rate", "10", "--domain",
                                   std::to_string(testing::test_domain()), "--robot", robot});
  bool received = false;
  for (int i = 0; i < 150 && !received && publisher.running(); ++i) {
    reader.take_each(
        [&](const pmesh_SonarScan& got, const dds_sample_info_t&) {
          if (received) return;
          received = true;
          EXPECT_GE(got.seq, 1u);  // the other process's writer numbers its samples
          expected->seq = got.seq;
          testing::expect_equal(*expected, got, "SonarScan from pmesh-topic pub");
        },
        200ms);
  }
  EXPECT_TRUE(received) << "pmesh-topic pub stderr: " << publisher.stderr_text();
}

TEST(TwoProcesses, SamplesFromThisProcessReachAnother) {
  // The other process is pmesh-topic echo; it prints what this process writes.
  const std::string robot = "two-proc-back";
  testing::ChildProcess echo({testing::program("pmesh-topic"), "echo", "WheelCommand", "--count",
                              "1", "--timeout", "60", "--domain",
                              std::to_string(testing::test_domain()), "--robot", robot});
  Participant participant(testing::test_participant_config(robot));
  Writer<pmesh_WheelCommand> writer(participant);
  ASSERT_TRUE(writer.wait_for_readers(1, 30s)) << echo.stderr_text();
  auto command = testing::make_sample<pmesh_WheelCommand>(robot, 2);
  // Keep writing until echo has printed one and exited: it may match this writer a moment after
  // this writer matched it.
  std::optional<int> code;
  for (int i = 0; i < 300 && !code; ++i) {
    writer.write_raw(*command);
    code = echo.wait(100ms);
  }
  ASSERT_EQ(code, 0) << echo.stderr_text();
  const auto got =
      json::sample_from_json<pmesh_WheelCommand>(json::parse_json_text(echo.stdout_text()));
  testing::expect_equal(*command, *got, "WheelCommand printed by pmesh-topic echo");
}

}  // namespace
}  // namespace pmesh
