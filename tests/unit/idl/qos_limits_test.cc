// QoS values: durations beyond what the nanosecond clock holds, NaN and huge strengths are
// refused; WheelCommand's profile is exclusive ownership at the controller's strength, and the
// strength can be overridden.
#include <gtest/gtest.h>

#include "idl/runtime/qos_profile.h"

namespace pmesh {
namespace {

using std::chrono::milliseconds;

TEST(QosLimits, DurationsAreFinitePositiveAndAtMostADay) {
  for (const char* bad : {"deadline=nan", "deadline=inf5", "deadline=1e10", "lifespan=-1",
                          "lifespan=0", "deadline=86401", "deadline=1e300"}) {
    EXPECT_THROW(parse_qos_override(bad), std::invalid_argument) << bad;
  }
  const QosOverride o = parse_qos_override("deadline=86400");
  ASSERT_TRUE(o.deadline && *o.deadline);
  EXPECT_EQ((*o.deadline)->count(), 86400000000000);
}

TEST(QosLimits, TheErrorQuotesAShortExcerpt) {
  try {
    parse_qos_override("deadline=" + std::string(10000, '9'));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_LT(std::string(e.what()).size(), 200u);
  }
}

TEST(QosLimits, WheelCommandIsExclusiveAtTheControllersStrength) {
  const QosSettings s = default_qos(QosKind::Command, milliseconds(100));
  EXPECT_TRUE(s.exclusive_ownership);
  EXPECT_EQ(s.ownership_strength, kControllerStrength);
  EXPECT_LT(kOperatorStrength, kControllerStrength);
  EXPECT_GT(kTakeOverStrength, kControllerStrength);
  EXPECT_FALSE(default_qos(QosKind::SensorData, milliseconds(100)).exclusive_ownership);
  EXPECT_NE(describe(s).find("exclusive strength=100"), std::string::npos) << describe(s);
}

TEST(QosLimits, StrengthOverride) {
  const QosOverride o = parse_qos_override("WheelCommand:strength=300");
  const QosSettings s =
      apply_overrides(default_qos(QosKind::Command, milliseconds(100)), "WheelCommand", {o});
  EXPECT_EQ(s.ownership_strength, 300);
  for (const char* bad : {"strength=-1", "strength=nan", "strength=1e9", "strength=2000000"})
    EXPECT_THROW(parse_qos_override(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace pmesh
