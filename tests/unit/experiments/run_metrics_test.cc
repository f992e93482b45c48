#include "deploy/experiments/probe/run_metrics.h"

#include <gtest/gtest.h>

#include "deploy/experiments/probe/metrics_json.h"

namespace pmesh::probe {
namespace {

constexpr int64_t kMs = 1'000'000;

// One truth sample every 100 ms of simulated (and wall) time.
TruthSample truth(int step, double distance, uint32_t collisions = 0, double clearance = 1.0) {
  return TruthSample{.sim_time_s = step * 0.1,
                     .x_m = distance,
                     .y_m = 0,
                     .v_mps = 0.3,
                     .clearance_m = clearance,
                     .distance_travelled_m = distance,
                     .collision_count = collisions,
                     .received_ns = step * 100 * kMs};
}

TEST(RunMetrics, TheWindowOpensWhenTheRobotMovesAndClosesAfterTheDuration) {
  RunMetrics m(RunConfig{.duration_s = 2.0, .warmup_s = 10, .moving_m = 0.01});
  for (int i = 0; i < 5; ++i)
    m.on_truth(truth(i, 0.0, 1));  // standing: not yet
  EXPECT_FALSE(m.window_open());
  for (int i = 5; i <= 40; ++i)
    m.on_truth(truth(i, (i - 4) * 0.03, i >= 12 ? 2 : 1, i == 20 ? 0.1 : 1.0));
  EXPECT_TRUE(m.complete());
  const RunSummary s = m.summary();
  EXPECT_NEAR(s.window_start_sim_s, 0.5, 1e-9);
  EXPECT_NEAR(s.measured_sim_s, 2.0, 1e-9);
  EXPECT_EQ(s.collisions, 1u);  // the one before the window does not count
  EXPECT_NEAR(s.min_clearance_m, 0.1, 1e-6);
  EXPECT_NEAR(s.distance_m, 0.6, 1e-9);
  EXPECT_NEAR(s.mean_speed_mps, 0.3, 1e-9);
}

TEST(RunMetrics, TheWindowOpensAtTheWarmupEvenIfTheRobotNeverMoves) {
  RunMetrics m(RunConfig{.duration_s = 1.0, .warmup_s = 2.0, .moving_m = 0.01});
  for (int i = 0; i <= 35; ++i)
    m.on_truth(truth(i, 0.0));
  EXPECT_TRUE(m.complete());
  EXPECT_NEAR(m.summary().window_start_sim_s, 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(m.summary().distance_m, 0.0);
}

TEST(RunMetrics, TimeInEachModeIsItsShareOfTheWindow) {
  RunMetrics m(RunConfig{.duration_s = 4.0, .warmup_s = 0, .moving_m = 0.0});
  m.on_trace(TraceSample{.mode = ControlMode::kNormal, .received_ns = 0});
  m.on_bridge(BridgeSample{.command_timeout = false, .received_ns = 0});
  for (int i = 0; i <= 40; ++i) {
    m.on_truth(truth(i, i * 0.03));
    if (i == 10)
      m.on_trace(TraceSample{.mode = ControlMode::kDegraded, .received_ns = i * 100 * kMs});
    if (i == 30)
      m.on_trace(TraceSample{.mode = ControlMode::kStopped, .received_ns = i * 100 * kMs});
    if (i == 30) m.on_bridge(BridgeSample{.command_timeout = true, .received_ns = i * 100 * kMs});
  }
  const RunSummary s = m.summary();
  EXPECT_NEAR(s.time_normal_s, 1.0, 1e-6);
  EXPECT_NEAR(s.time_degraded_s, 2.0, 1e-6);
  EXPECT_NEAR(s.time_stopped_s, 1.0, 1e-6);
  EXPECT_NEAR(s.time_command_timeout_s, 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(s.time_emergency_s, 0.0);
}

TEST(RunMetrics, LinkSamplesCountOnlyInsideTheWindow) {
  RunMetrics m(RunConfig{.duration_s = 1.0, .warmup_s = 0.5, .moving_m = 100});
  m.expect_link("StereoObstacle");
  auto link = [&](uint64_t seq, int64_t at_ms) {
    m.on_link("StereoObstacle", LinkSample{.writer = 7,
                                           .seq = seq,
                                           .stamp_ns = at_ms * kMs - kMs,
                                           .received_ns = at_ms * kMs,
                                           .bytes = 10});
  };
  link(1, 100);  // before the window (it opens at 0.5 s)
  m.on_truth(truth(0, 0));
  m.on_truth(truth(5, 0));
  link(2, 600);
  link(4, 800);
  m.on_truth(truth(15, 0));  // closes the window at 1.5 s
  link(5, 1600);             // after it
  const RunSummary s = m.summary();
  ASSERT_TRUE(s.complete);
  const LinkSummary& l = s.links.at("StereoObstacle");
  EXPECT_EQ(l.written, 3u);  // 2, 3, 4
  EXPECT_EQ(l.received, 2u);
  EXPECT_DOUBLE_EQ(l.latency_p50_ms, 1.0);
}

TEST(RunMetrics, TheJsonNamesEveryFigure) {
  RunMetrics m(RunConfig{});
  m.expect_link("StereoFrame");
  const std::string json = to_json(m.summary());
  for (const char* key :
       {"\"complete\": false", "\"collisions\"", "\"min_clearance_m\"", "\"time_degraded_s\"",
        "\"StereoFrame\": {", "\"delivered_share\"", "\"latency_p99_ms\"", "\"deadline_missed\""})
    EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
}

}  // namespace
}  // namespace pmesh::probe
