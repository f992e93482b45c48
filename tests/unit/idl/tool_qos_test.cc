// The QoS of pmesh-topic's readers: the topic's profile, matching any writer the profile allows.
#include <gtest/gtest.h>

#include "idl/tools/pmesh_topic/tool_support.h"

namespace pmesh::topic_tool {
namespace {

TEST(ToolReaderQos, KeepsReliabilityAndDurabilityDropsDeadlineDeepensHistory) {
  const auto* command = json::find_topic("WheelCommand");
  ASSERT_NE(command, nullptr);
  const auto q = tool_reader_qos(*command, {});
  EXPECT_EQ(q.reliability, Reliability::Reliable);
  EXPECT_FALSE(q.deadline.has_value());  // a reader deadline longer than none matches every writer
  EXPECT_GT(q.history_depth, 1);
  const auto state = tool_reader_qos(*json::find_topic("ServiceStatus"), {});
  EXPECT_TRUE(state.transient_local);  // late joiners see the last status, as the dashboard does
  const auto frames = tool_reader_qos(*json::find_topic("StereoFrame"), {});
  EXPECT_EQ(frames.reliability, Reliability::BestEffort);
  EXPECT_LT(frames.history_depth, q.history_depth);  // big samples: a short history
}

TEST(ToolReaderQos, OverridesWin) {
  const auto q =
      tool_reader_qos(*json::find_topic("WheelCommand"),
                      {parse_qos_override("WheelCommand:reliability=best-effort,depth=3"),
                       parse_qos_override("SonarScan:depth=9")});
  EXPECT_EQ(q.reliability, Reliability::BestEffort);
  EXPECT_EQ(q.history_depth, 3);
}

TEST(RequireTopic, UnknownTopicIsAUsageErrorListingTheKnownOnes) {
  EXPECT_EQ(require_topic("SonarScan").name, "SonarScan");
  try {
    require_topic("Sonar");
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("known topics: ControllerTrace, RobotState"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pmesh::topic_tool
