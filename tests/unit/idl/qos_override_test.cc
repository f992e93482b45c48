// The --qos override language: good specs parse into what they say, bad ones are refused naming
// the bad part, and overrides apply per topic in order.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>

#include "idl/runtime/qos_profile.h"

namespace pmesh {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

std::string error_of(std::string_view spec) {
  try {
    parse_qos_override(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(QosOverride, ParsesEveryKey) {
  const auto o = parse_qos_override(
      "SonarScan: reliability=reliable, "
      "depth=5,durability=transient-local,deadline=0.25,lifespan=none");
  EXPECT_EQ(o.topic, "SonarScan");
  EXPECT_EQ(o.reliability, Reliability::Reliable);
  EXPECT_EQ(o.history_depth, 5);
  EXPECT_EQ(o.transient_local, true);
  ASSERT_TRUE(o.deadline.has_value());
  EXPECT_EQ(*o.deadline, std::optional<std::chrono::nanoseconds>(250ms));
  ASSERT_TRUE(o.lifespan.has_value());
  EXPECT_FALSE(o.lifespan->has_value());  // "none": explicitly no lifespan
}

TEST(QosOverride, WithoutTopicAppliesEverywhereAndLeavesOthersUnset) {
  const auto o = parse_qos_override("reliability=best-effort");
  EXPECT_TRUE(o.topic.empty());
  EXPECT_EQ(o.reliability, Reliability::BestEffort);
  EXPECT_FALSE(o.history_depth.has_value());
  EXPECT_FALSE(o.deadline.has_value());
  EXPECT_EQ(parse_qos_override("depth=0").history_depth, 0);  // keep all
  EXPECT_EQ(parse_qos_override("durability=volatile").transient_local, false);
}

TEST(QosOverride, BadSpecsNameWhatIsWrong) {
  EXPECT_THAT(error_of(""), HasSubstr("no key=value"));
  EXPECT_THAT(error_of(":depth=1"), HasSubstr("empty topic"));
  EXPECT_THAT(error_of("SonarScan:"), HasSubstr("no key=value"));
  EXPECT_THAT(error_of("depth"), HasSubstr("'depth' is not key=value"));
  EXPECT_THAT(error_of("colour=red"), HasSubstr("unknown key 'colour'"));
  EXPECT_THAT(error_of("reliability=maybe"), HasSubstr("'maybe' is not reliable or best-effort"));
  EXPECT_THAT(error_of("depth=-1"), HasSubstr("depth: '-1'"));
  EXPECT_THAT(error_of("depth=3x"), HasSubstr("depth: '3x'"));
  EXPECT_THAT(error_of("depth=1000000"), HasSubstr("depth"));
  EXPECT_THAT(error_of("deadline=0"), HasSubstr("deadline: '0' is not a positive number"));
  EXPECT_THAT(error_of("deadline=-2"), HasSubstr("deadline"));
  EXPECT_THAT(error_of("lifespan=soon"), HasSubstr("lifespan: 'soon'"));
  EXPECT_THAT(error_of("durability=persistent"),
              HasSubstr("'persistent' is not volatile or transient-local"));
}

TEST(QosOverride, ApplyPerTopicInOrderLaterWins) {
  const std::vector<QosOverride> overrides{
      parse_qos_override("depth=3"), parse_qos_override("SonarScan:reliability=reliable,depth=7"),
      parse_qos_override("WheelCommand:deadline=none")};
  const auto sensor = default_qos(QosKind::SensorData, 100ms);
  const auto sonar = apply_overrides(sensor, "SonarScan", overrides);
  EXPECT_EQ(sonar.reliability, Reliability::Reliable);
  EXPECT_EQ(sonar.history_depth, 7);
  EXPECT_EQ(sonar.deadline, sensor.deadline);
  const auto other = apply_overrides(sensor, "StereoObstacle", overrides);
  EXPECT_EQ(other.reliability, Reliability::BestEffort);
  EXPECT_EQ(other.history_depth, 3);
  const auto command =
      apply_overrides(default_qos(QosKind::Command, 100ms), "WheelCommand", overrides);
  EXPECT_FALSE(command.deadline.has_value());
  EXPECT_TRUE(command.lifespan.has_value());
}

TEST(QosProfile, TableOfDesignMd) {
  const auto sensor = default_qos(QosKind::SensorData, 100ms);
  EXPECT_EQ(sensor.reliability, Reliability::BestEffort);
  EXPECT_EQ(sensor.history_depth, 1);
  ASSERT_TRUE(sensor.deadline.has_value());
  EXPECT_GT(*sensor.deadline, 100ms);
  const auto command = default_qos(QosKind::Command, 100ms);
  EXPECT_EQ(command.reliability, Reliability::Reliable);
  EXPECT_TRUE(command.deadline && command.lifespan);
  const auto state = default_qos(QosKind::State, 100ms);
  EXPECT_EQ(state.reliability, Reliability::Reliable);
  EXPECT_TRUE(state.transient_local);
  EXPECT_EQ(describe(state), "reliable keep-last-1 transient-local");
}

}  // namespace
}  // namespace pmesh
