#include "deploy/experiments/probe/link_stats.h"

#include <gtest/gtest.h>

namespace pmesh::probe {
namespace {

LinkSample sample(uint64_t seq, uint64_t writer = 1, int64_t latency_ns = 1'000'000) {
  return LinkSample{.writer = writer,
                    .seq = seq,
                    .stamp_ns = static_cast<int64_t>(seq) * 100'000'000,
                    .received_ns = static_cast<int64_t>(seq) * 100'000'000 + latency_ns,
                    .bytes = 100};
}

TEST(LinkStats, EverythingDeliveredIsAShareOfOne) {
  LinkStats link;
  for (uint64_t s = 1; s <= 10; ++s)
    link.add(sample(s));
  const LinkSummary sum = link.summary();
  EXPECT_EQ(sum.written, 10u);
  EXPECT_EQ(sum.received, 10u);
  EXPECT_EQ(sum.lost, 0u);
  EXPECT_DOUBLE_EQ(sum.delivered_share, 1.0);
  EXPECT_DOUBLE_EQ(sum.latency_p50_ms, 1.0);
  EXPECT_DOUBLE_EQ(sum.mean_bytes, 100.0);
}

TEST(LinkStats, GapsAreLostAndDuplicatesCountOnce) {
  LinkStats link;
  for (uint64_t s : {1, 2, 4, 4, 7, 10})
    link.add(sample(s));
  const LinkSummary sum = link.summary();
  EXPECT_EQ(sum.written, 10u);
  EXPECT_EQ(sum.received, 5u);
  EXPECT_EQ(sum.lost, 5u);
  EXPECT_DOUBLE_EQ(sum.delivered_share, 0.5);
}

TEST(LinkStats, TheSpanStartsAfterTheLastSampleBeforeTheWindow) {
  LinkStats link;
  link.before_window(sample(5));
  link.add(sample(5));  // a late copy from before the window: ignored
  link.add(sample(8));  // 6 and 7 were lost inside the window
  link.add(sample(9));
  const LinkSummary sum = link.summary();
  EXPECT_EQ(sum.written, 4u);
  EXPECT_EQ(sum.received, 2u);
}

TEST(LinkStats, WritersAreCountedApart) {
  LinkStats link;
  for (uint64_t s = 1; s <= 4; ++s)
    link.add(sample(s, 1));
  for (uint64_t s = 100; s <= 103; s += 3)
    link.add(sample(s, 2));  // 100, 103
  const LinkSummary sum = link.summary();
  EXPECT_EQ(sum.writers, 2u);
  EXPECT_EQ(sum.written, 8u);
  EXPECT_EQ(sum.received, 6u);
}

TEST(LinkStats, LatencyQuantilesByNearestRank) {
  LinkStats link;
  for (uint64_t s = 1; s <= 100; ++s)
    link.add(sample(s, 1, static_cast<int64_t>(s) * 1'000'000));
  const LinkSummary sum = link.summary();
  EXPECT_DOUBLE_EQ(sum.latency_p50_ms, 50.0);
  EXPECT_DOUBLE_EQ(sum.latency_p99_ms, 99.0);
  EXPECT_DOUBLE_EQ(sum.latency_max_ms, 100.0);
}

TEST(LinkStats, DeadlineMissesCountFromTheWindowsStart) {
  LinkStats link;
  link.set_deadline_count(3, false);
  link.set_deadline_count(5, true);
  link.set_deadline_count(9, true);
  EXPECT_EQ(link.summary().deadline_missed, 6u);
}

TEST(LinkStats, NothingReceivedIsAllZero) {
  const LinkSummary sum = LinkStats{}.summary();
  EXPECT_EQ(sum.written, 0u);
  EXPECT_DOUBLE_EQ(sum.delivered_share, 0.0);
  EXPECT_DOUBLE_EQ(sum.latency_p99_ms, 0.0);
}

}  // namespace
}  // namespace pmesh::probe
