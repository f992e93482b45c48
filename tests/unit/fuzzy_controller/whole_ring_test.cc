// The bridge now publishes the whole ring, front (0-7) and rear (8-15): the controller must keep
// using the front ones by number, whatever the rear ring reads and in whatever order the readings
// come.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "services/fuzzy_controller/controller_core.h"
#include "services/fuzzy_controller/input_fusion.h"
#include "services/fuzzy_controller/safety_policy.h"
#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

using testing::ring;

constexpr std::array<double, 8> kCorridorFront = {0.86, 0.97, 1.3, 2.3, 2.3, 1.3, 0.97, 0.86};
constexpr std::array<double, 8> kClearRear = {5, 5, 5, 5, 5, 5, 5, 5};
// Something right behind and beside the back of the robot: nearer than any front reading, and
// on the same sides as the front pairs (8 and 15 look right and left like 7 and 0).
constexpr std::array<double, 8> kCrowdedRear = {0.2, 0.25, 0.18, 0.16, 0.16, 0.18, 0.25, 0.2};

TEST(WholeRing, RearReadingsNeverFeedTheFrontInputs) {
  const InputFusion fusion;
  const FusedInputs front_only =
      fusion.fuse(testing::scan(kCorridorFront), std::nullopt, testing::kNow);
  const FusedInputs with_rear =
      fusion.fuse(ring(kCorridorFront, kCrowdedRear), std::nullopt, testing::kNow);
  EXPECT_DOUBLE_EQ(with_rear.left_front.value_m, 0.86);
  EXPECT_DOUBLE_EQ(with_rear.right_front.value_m, 0.86);
  EXPECT_DOUBLE_EQ(with_rear.front.value_m, 2.3);
  EXPECT_DOUBLE_EQ(with_rear.left_front.value_m, front_only.left_front.value_m);
  EXPECT_DOUBLE_EQ(with_rear.right_front.value_m, front_only.right_front.value_m);
}

TEST(WholeRing, OrderOfTheReadingsDoesNotMatter) {
  SonarSnapshot s = ring(kCorridorFront, kCrowdedRear);
  std::reverse(s.readings.begin(), s.readings.end());  // rear ring first, highest number first
  const FusedInputs in = InputFusion().fuse(s, std::nullopt, testing::kNow);
  EXPECT_DOUBLE_EQ(in.left_front.value_m, 0.86);
  EXPECT_DOUBLE_EQ(in.right_front.value_m, 0.86);
  EXPECT_DOUBLE_EQ(in.front.value_m, 2.3);
}

TEST(WholeRing, SomethingBehindIsNoEmergencyAhead) {
  const SafetyPolicy safety;
  const SonarSnapshot s = ring(kCorridorFront, kCrowdedRear);
  EXPECT_FALSE(safety.check_scan(s, testing::kNow));
  EXPECT_FALSE(safety.check_emergency(s, 1.0));
}

TEST(WholeRing, TheControllerDrivesTheSameWithOrWithoutTheRearRing) {
  ControllerCore a(FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES), {});
  ControllerCore b(FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES), {});
  const Decision front_only = a.step(testing::scan(kCorridorFront), std::nullopt, testing::kNow);
  const Decision whole = b.step(ring(kCorridorFront, kCrowdedRear), std::nullopt, testing::kNow);
  EXPECT_EQ(whole.mode, front_only.mode);
  EXPECT_DOUBLE_EQ(whole.left_mps, front_only.left_mps);
  EXPECT_DOUBLE_EQ(whole.right_mps, front_only.right_mps);
  EXPECT_GT(whole.left_mps, 0.1);  // and it is driving, not stopped by the crowd behind
}

}  // namespace
}  // namespace pmesh::fuzzy
