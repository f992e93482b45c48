// LinkStats: what one topic's link delivered during a run, counted from the samples a reader
// received: per writer, the span of sequence numbers (what was written) against the distinct
// sequence numbers seen (what arrived), and each sample's latency from its source stamp to its
// reception. Plain C++, no DDS: the probe's adapter feeds it.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <vector>

namespace pmesh::probe {

// One received sample, as the adapter saw it.
struct LinkSample {
  uint64_t writer = 0;      // which writer (any stable id of it)
  uint64_t seq = 0;         // the writer's sequence number, from 1
  int64_t stamp_ns = 0;     // source stamp
  int64_t received_ns = 0;  // when the probe took it (same clock: one host)
  uint64_t bytes = 0;       // payload size, for the expected loss of fragmented samples
};

struct LinkSummary {
  uint64_t written = 0;        // sequence numbers spanned in the window (over every writer)
  uint64_t received = 0;       // distinct ones received
  uint64_t lost = 0;           // written - received
  double delivered_share = 0;  // received / written; 0 when nothing was written
  double latency_p50_ms = 0;   // source stamp to reception; 0 when nothing arrived
  double latency_p99_ms = 0;
  double latency_max_ms = 0;
  double mean_bytes = 0;
  uint64_t deadline_missed = 0;  // the reader's requested-deadline-missed count in the window
  uint32_t writers = 0;
};

class LinkStats {
 public:
  // A sample received before the window opened: only remembered as where the span starts.
  void before_window(const LinkSample& sample);
  // A sample received inside the window.
  void add(const LinkSample& sample);
  // The reader's cumulative deadline-missed count, at the window's start and as it goes.
  void set_deadline_count(uint64_t cumulative, bool window_open);

  LinkSummary summary() const;

 private:
  struct Writer {
    uint64_t last_before = 0;  // last seq seen before the window, 0 when none
    uint64_t first = 0;        // first seq counted in the window (span start), 0 when none
    uint64_t last = 0;
    std::set<uint64_t> seen;
  };
  std::map<uint64_t, Writer> writers_;
  std::vector<double> latencies_ms_;
  uint64_t bytes_ = 0;
  uint64_t deadline_at_open_ = 0;
  uint64_t deadline_now_ = 0;
  bool deadline_opened_ = false;
};

// The q-quantile (0..1) of `values` by nearest rank; 0 for none. Reorders `values`.
double quantile(std::vector<double>& values, double q);

}  // namespace pmesh::probe
