// MeshModel: samples grouped by robot, staleness, per-topic health and service liveness.
#include <gtest/gtest.h>

#include "dashboard/mesh_model.h"
#include "sample_builders.h"

namespace pmesh::dashboard {
namespace {

using testing::kSecond;
constexpr int64_t kT0 = 1'700'000'000 * kSecond;
constexpr std::array<float, 8> kRanges{0.4f, 0.9f, 1.2f, 1.5f, 2.5f, 3.0f, 0.7f, 0.25f};

std::size_t slot(MeshTopic t) {
  return static_cast<std::size_t>(t);
}
// By value: a reference into a temporary view would dangle.
TopicHealthRow row_of(const RobotView& v, MeshTopic t) {
  return v.health[slot(t)];
}

TEST(MeshModel, GroupsSamplesByRobot) {
  MeshModel model;
  testing::SonarSample a("alpha", kRanges, 1, kT0);
  auto b_state = testing::robot_state("beta", 0.1f, 0.2f, 1, kT0);
  model.on_sample(a.scan, kT0);
  model.on_sample(b_state, kT0);
  EXPECT_EQ(model.robots(), (std::vector<std::string>{"alpha", "beta"}));
  const RobotView alpha = model.view("alpha", kT0);
  ASSERT_TRUE(alpha.sonar);
  EXPECT_FALSE(alpha.state);
  ASSERT_EQ(alpha.sonar->beams.size(), 8u);
  EXPECT_FLOAT_EQ(alpha.sonar->beams[7].range_m, 0.25f);
  const RobotView beta = model.view("beta", kT0);
  EXPECT_FALSE(beta.sonar);
  ASSERT_TRUE(beta.state);
  EXPECT_FLOAT_EQ(beta.state->v_right_mps, 0.2f);
  EXPECT_FALSE(model.view("nobody", kT0).sonar);
}

TEST(MeshModel, DataGoesStaleAfterASecondWithoutNewSamples) {
  MeshModel model;
  model.on_sample(testing::robot_state("r", 0, 0, 1, kT0), kT0);
  EXPECT_FALSE(model.view("r", kT0 + kSecond / 2).state->fresh.stale);
  const RobotView later = model.view("r", kT0 + 3 * kSecond / 2);
  EXPECT_TRUE(later.state->fresh.stale);
  EXPECT_NEAR(later.state->fresh.age_s, 1.5, 1e-6);
}

TEST(MeshModel, AnOldSourceStampMakesDataStaleEvenWhenItJustArrived) {
  // A transient-local sample from a writer that went quiet long ago.
  MeshModel model;
  model.on_sample(testing::robot_state("r", 0, 0, 1, kT0 - 10 * kSecond), kT0);
  const RobotView v = model.view("r", kT0);
  EXPECT_TRUE(v.state->fresh.stale);
  EXPECT_NEAR(v.state->fresh.age_s, 10.0, 1e-6);
  EXPECT_NEAR(row_of(v, MeshTopic::RobotState).age_s, 10.0, 1e-6);
}

TEST(MeshModel, CountsSequenceGapsPerWriterAsLost) {
  MeshModel model;
  for (uint64_t seq : {1, 2, 5, 6, 10})
    model.on_sample(testing::robot_state("r", 0, 0, seq, kT0), kT0, 7);
  // A second writer starting at its own 1 is not a gap.
  model.on_sample(testing::robot_state("r", 0, 0, 1, kT0), kT0, 8);
  const TopicHealthRow row = row_of(model.view("r", kT0), MeshTopic::RobotState);
  EXPECT_TRUE(row.seen);
  EXPECT_EQ(row.received, 6u);
  EXPECT_EQ(row.lost, 2u + 3u);
}

TEST(MeshModel, RateIsSamplesPerSecondOverTheWindow) {
  MeshModel model;
  for (int i = 0; i < 100; ++i) {  // 10 Hz for 10 s
    const int64_t t = kT0 + i * kSecond / 10;
    model.on_sample(testing::robot_state("r", 0, 0, static_cast<uint64_t>(i + 1), t), t);
  }
  const RobotView v = model.view("r", kT0 + 99 * kSecond / 10);
  EXPECT_NEAR(v.health[slot(MeshTopic::RobotState)].rate_hz, 10.0, 0.5);
  EXPECT_FALSE(v.health[slot(MeshTopic::SonarScan)].seen);
  // Silence: the rate falls to zero once the window has passed.
  EXPECT_EQ(row_of(model.view("r", kT0 + 20 * kSecond), MeshTopic::RobotState).rate_hz, 0.0);
}

TEST(MeshModel, RateIsExactWhenSamplesArriveInBatchesAtEachPoll) {
  // Stamped at 10 Hz, taken by a dashboard polling at 4 Hz: receive times bunch up at the polls.
  MeshModel model;
  for (int i = 0; i < 60; ++i) {
    const int64_t stamp = kT0 + i * kSecond / 10;
    const int64_t poll = kT0 + ((stamp - kT0) / (kSecond / 4) + 1) * (kSecond / 4);
    model.on_sample(testing::robot_state("r", 0, 0, static_cast<uint64_t>(i + 1), stamp), poll);
  }
  const RobotView v = model.view("r", kT0 + 6 * kSecond);
  EXPECT_NEAR(row_of(v, MeshTopic::RobotState).rate_hz, 10.0, 1e-6);
}

TEST(MeshModel, ResetZeroesCountersButKeepsTheLatestSamples) {
  MeshModel model;
  for (uint64_t seq : {1, 4})
    model.on_sample(testing::robot_state("r", 0, 0, seq, kT0), kT0);
  model.on_reader_counters(MeshTopic::RobotState, {.matched_writers = 1, .deadline_missed = 5});
  EXPECT_EQ(row_of(model.view("r", kT0), MeshTopic::RobotState).deadline_missed, 5u);
  model.reset_counters();
  const RobotView v = model.view("r", kT0);
  EXPECT_EQ(v.health[slot(MeshTopic::RobotState)].lost, 0u);
  EXPECT_EQ(v.health[slot(MeshTopic::RobotState)].received, 0u);
  EXPECT_EQ(v.health[slot(MeshTopic::RobotState)].deadline_missed, 0u);
  EXPECT_EQ(v.health[slot(MeshTopic::RobotState)].writers, 1u);
  EXPECT_TRUE(v.state);
  model.on_reader_counters(MeshTopic::RobotState, {.matched_writers = 1, .deadline_missed = 7});
  EXPECT_EQ(row_of(model.view("r", kT0), MeshTopic::RobotState).deadline_missed, 2u);
  // The next gap counts again from the last sequence number seen.
  model.on_sample(testing::robot_state("r", 0, 0, 6, kT0), kT0);
  EXPECT_EQ(row_of(model.view("r", kT0), MeshTopic::RobotState).lost, 1u);
}

TEST(MeshModel, ServiceIsGoneAfterThreeSilentSecondsOrWhenStopped) {
  MeshModel model;
  model.on_sample(testing::service_status("r", "sip-bridge", ServiceState::Running, 1, kT0), kT0);
  model.on_sample(testing::service_status("r", "fuzzy-controller", ServiceState::Stopped, 1, kT0),
                  kT0);
  const RobotView now = model.view("r", kT0 + kSecond);
  ASSERT_EQ(now.services.size(), 2u);
  EXPECT_EQ(now.services[0].service, "fuzzy-controller");
  EXPECT_FALSE(now.services[0].alive);
  EXPECT_EQ(now.services[1].service, "sip-bridge");
  EXPECT_TRUE(now.services[1].alive);
  EXPECT_TRUE(model.view("r", kT0 + 2900 * kSecond / 1000).services[1].alive);
  EXPECT_FALSE(model.view("r", kT0 + 3100 * kSecond / 1000).services[1].alive);
}

TEST(MeshModel, KeepsQuarterSecondHistoriesOfFrontDistanceAndWheelSpeeds) {
  MeshModel model;
  for (int i = 0; i < 20; ++i) {  // 10 Hz for 2 s: 8 quarter-second points
    const int64_t t = kT0 + i * kSecond / 10;
    auto trace =
        testing::controller_trace("r", ControllerMode::Normal, static_cast<uint64_t>(i + 1), t);
    trace.front_m = static_cast<float>(i);
    model.on_sample(trace, t);
    model.on_sample(testing::robot_state("r", 0.1f * static_cast<float>(i), -0.2f,
                                         static_cast<uint64_t>(i + 1), t),
                    t);
  }
  const RobotView v = model.view("r", kT0 + 2 * kSecond);
  EXPECT_EQ(v.front_history.size(), 8u);
  EXPECT_FLOAT_EQ(v.front_history.back(), 19.0f);
  EXPECT_EQ(v.left_wheel_history.size(), 8u);
  EXPECT_FLOAT_EQ(v.right_wheel_history.front(), -0.2f);
}

TEST(MeshModel, NonFiniteValuesAreShownAsZeroNotPassedOn) {
  MeshModel model;
  auto s = testing::robot_state("r", std::numeric_limits<float>::quiet_NaN(), 0, 1, kT0);
  s.x_m = std::numeric_limits<double>::infinity();
  model.on_sample(s, kT0);
  EXPECT_EQ(model.view("r", kT0).state->v_left_mps, 0.0f);
  EXPECT_EQ(model.view("r", kT0).state->x_m, 0.0);
}

}  // namespace
}  // namespace pmesh::dashboard
