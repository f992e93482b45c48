// The arithmetic behind pmesh-topic hz.
#include "idl/tools/pmesh_topic/rate_meter.h"

#include <gtest/gtest.h>

namespace pmesh::topic_tool {
namespace {

using namespace std::chrono_literals;

TEST(RateMeter, RateAndIntervalsOfAWindow) {
  RateMeter meter;
  const auto t0 = RateMeter::Clock::time_point{} + 100s;
  meter.add(1, 1, t0);
  meter.add(1, 2, t0 + 100ms);
  meter.add(1, 3, t0 + 150ms);
  meter.add(1, 4, t0 + 300ms);
  const auto w = meter.take_window();
  EXPECT_EQ(w.samples, 4u);
  EXPECT_NEAR(w.rate_hz, 3 / 0.3, 1e-9);
  EXPECT_NEAR(w.min_interval_s, 0.05, 1e-9);
  EXPECT_NEAR(w.max_interval_s, 0.15, 1e-9);
  EXPECT_EQ(w.seq_gaps, 0u);
  // The next window starts empty; an interval belongs to the window of its second sample.
  meter.add(1, 5, t0 + 500ms);
  const auto next = meter.take_window();
  EXPECT_EQ(next.samples, 1u);
  EXPECT_NEAR(next.rate_hz, 1 / 0.2, 1e-9);
  EXPECT_EQ(meter.total().samples, 5u);
}

TEST(RateMeter, GapsArePerWriter) {
  RateMeter meter;
  const auto t = RateMeter::Clock::now();
  meter.add(1, 10, t);
  meter.add(2, 1, t + 1ms);
  meter.add(1, 13, t + 2ms);  // 11 and 12 lost
  meter.add(2, 2, t + 3ms);
  meter.add(2, 6, t + 4ms);   // 3, 4, 5 lost
  meter.add(1, 12, t + 5ms);  // late, out of order: no gap, no negative count
  EXPECT_EQ(meter.total().seq_gaps, 5u);
}

TEST(RateMeter, NoRateFromOneSample) {
  RateMeter meter;
  EXPECT_EQ(meter.total().rate_hz, 0.0);
  meter.add(1, 1, RateMeter::Clock::now());
  EXPECT_EQ(meter.total().rate_hz, 0.0);
  EXPECT_EQ(meter.total().samples, 1u);
}

}  // namespace
}  // namespace pmesh::topic_tool
