// The main loop's pacing and duration, on a fake sleep: no wall-clock thresholds.
#include "sim_ode/sim_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace pmesh::sim {
namespace {

TEST(SimPacer, ParsesSpeed) {
  EXPECT_EQ(SimPacer::parse_speed("max"), std::nullopt);
  EXPECT_EQ(SimPacer::parse_speed("2.5"), 2.5);
  EXPECT_EQ(SimPacer::parse_speed("0.5"), 0.5);
  for (const char* bad : {"0", "-1", "fast", "2x", "", "inf"}) {
    EXPECT_THROW(SimPacer::parse_speed(bad), std::invalid_argument) << bad;
  }
}

TEST(SimRunner, MaxSpeedNeverSleepsAndEndsAtTheDuration) {
  Simulation sim(WorldSpec{});
  RunOptions options;
  options.speed = std::nullopt;
  options.duration_s = 3.0;
  int sleeps = 0;
  std::vector<double> truth_times;
  const RunSummary s =
      SimRunner(sim, nullptr, options)
          .run([&](std::chrono::nanoseconds) { return ++sleeps, true; }, [] { return false; },
               [&](const Simulation& x) { truth_times.push_back(x.sim_seconds()); });
  EXPECT_EQ(sleeps, 0);
  EXPECT_DOUBLE_EQ(s.sim_s, 3.0);
  EXPECT_GT(s.real_time_factor, 0);
  // Truth every 100 simulated ms from 0 to 3 s, and once more at the end.
  ASSERT_EQ(truth_times.size(), 32u);
  for (size_t i = 0; i + 1 < truth_times.size(); ++i)
    EXPECT_NEAR(truth_times[i], 0.1 * i, 1e-9);
  EXPECT_NE(s.line().find("sim 3.0 s"), std::string::npos) << s.line();
}

TEST(SimRunner, PacedRunSleepsAndStopsWhenToldTo) {
  Simulation sim(WorldSpec{});
  sim.set_velocity(300);
  RunOptions options;
  options.speed = 1.0;
  options.duration_s = 100.0;
  int sleeps = 0;
  // The loop asks to sleep until each slice is due; saying "stop" on the fifth ends the run early.
  const RunSummary s =
      SimRunner(sim, nullptr, options)
          .run([&](std::chrono::nanoseconds) { return ++sleeps < 5; }, [] { return false; }, {});
  EXPECT_GE(sleeps, 5);
  EXPECT_LT(s.sim_s, 100.0);
  // The runner stopped the robot on the way out.
  EXPECT_EQ(sim.controller().velocity_setpoint(), 0);
}

TEST(SimRunner, StopRequestEndsTheRun) {
  Simulation sim(WorldSpec{});
  RunOptions options;
  options.speed = std::nullopt;
  int polls = 0;
  const RunSummary s = SimRunner(sim, nullptr, options)
                           .run([](auto) { return true; }, [&] { return ++polls > 50; }, {});
  EXPECT_NEAR(s.sim_s, 0.5, 1e-9);  // 50 slices of 10 ms
}

}  // namespace
}  // namespace pmesh::sim
