// The mesh layer's QoS profiles behave as the top-level README's table says, over real DDS on
// loopback.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "idl/runtime/reader.h"
#include "idl/runtime/writer.h"
#include "tests/support/test_environment.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;

TEST(QosBehaviour, KeepLastOneKeepsOnlyTheNewest) {
  Participant participant(testing::test_participant_config("keep-last"));
  Writer<pmesh_RobotState> writer(participant);
  Reader<pmesh_RobotState> reader(participant, {.qos = std::nullopt, .robot = "keep-last"});
  ASSERT_TRUE(writer.wait_for_readers(1, 10s));
  for (int i = 0; i < 5; ++i) {
    pmesh_RobotState state{};
    state.x_m = i;
    writer.write(state);
  }
  std::this_thread::sleep_for(300ms);  // let all five arrive before taking
  std::vector<double> seen;
  reader.take_each(
      [&](const pmesh_RobotState& s, const dds_sample_info_t&) { seen.push_back(s.x_m); }, 5s);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0], 4.0);
}

TEST(QosBehaviour, TransientLocalReachesALateReader) {
  Participant participant(testing::test_participant_config("late"));
  Writer<pmesh_ServiceStatus> writer(participant);
  pmesh_ServiceStatus status{};
  set_text(status.service, "early-bird");
  status.uptime_s = 42;
  writer.write(status);
  std::this_thread::sleep_for(200ms);
  Reader<pmesh_ServiceStatus> reader(participant, {.qos = std::nullopt, .robot = "late"});
  double uptime = 0;
  for (int i = 0; i < 50 && uptime == 0; ++i) {
    reader.take_each(
        [&](const pmesh_ServiceStatus& s, const dds_sample_info_t&) { uptime = s.uptime_s; },
        200ms);
  }
  EXPECT_EQ(uptime, 42);
}

TEST(QosBehaviour, DeadlineMissedRisesWhenTheWriterGoesQuiet) {
  Participant participant(testing::test_participant_config("quiet"));
  Writer<pmesh_SonarScan> writer(participant);
  Reader<pmesh_SonarScan> reader(participant, {.qos = std::nullopt, .robot = "quiet"});
  ASSERT_TRUE(writer.wait_for_readers(1, 10s));
  pmesh_SonarScan scan{};
  writer.write(scan);
  reader.take_each([](const auto&, const auto&) {}, 2s);
  const uint64_t before = reader.status().deadline_missed;
  // The sonar deadline is 250 ms; stay quiet for well over it.
  std::this_thread::sleep_for(1s);
  EXPECT_GT(reader.status().deadline_missed, before);
}

}  // namespace
}  // namespace pmesh
