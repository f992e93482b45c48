#include "deploy/experiments/probe/link_stats.h"

#include <algorithm>
#include <cmath>

namespace pmesh::probe {

void LinkStats::before_window(const LinkSample& sample) {
  Writer& w = writers_[sample.writer];
  w.last_before = std::max(w.last_before, sample.seq);
}

void LinkStats::add(const LinkSample& sample) {
  Writer& w = writers_[sample.writer];
  if (sample.seq <= w.last_before) return;  // a late copy of something from before the window
  if (w.first == 0) {
    // The span starts right after the last sample seen before the window, so that samples lost
    // between the window's start and the first arrival are counted too.
    w.first = w.last_before != 0 ? w.last_before + 1 : sample.seq;
  }
  w.first = std::min(w.first, sample.seq);
  w.last = std::max(w.last, sample.seq);
  if (!w.seen.insert(sample.seq).second) return;  // a duplicate: counted once
  latencies_ms_.push_back(static_cast<double>(sample.received_ns - sample.stamp_ns) * 1e-6);
  bytes_ += sample.bytes;
}

void LinkStats::set_deadline_count(uint64_t cumulative, bool window_open) {
  if (!window_open) {
    deadline_at_open_ = cumulative;
    return;
  }
  if (!deadline_opened_) {
    deadline_opened_ = true;
    deadline_at_open_ = std::min(deadline_at_open_, cumulative);
  }
  deadline_now_ = cumulative;
}

LinkSummary LinkStats::summary() const {
  LinkSummary s;
  for (const auto& [id, w] : writers_) {
    if (w.first == 0) continue;
    s.written += w.last - w.first + 1;
    s.received += w.seen.size();
    ++s.writers;
  }
  s.lost = s.written - s.received;
  s.delivered_share =
      s.written > 0 ? static_cast<double>(s.received) / static_cast<double>(s.written) : 0.0;
  std::vector<double> latencies = latencies_ms_;
  s.latency_p50_ms = quantile(latencies, 0.50);
  s.latency_p99_ms = quantile(latencies, 0.99);
  s.latency_max_ms =
      latencies.empty() ? 0.0 : *std::max_element(latencies.begin(), latencies.end());
  s.mean_bytes = s.received > 0 ? static_cast<double>(bytes_) / static_cast<double>(s.received) : 0;
  s.deadline_missed = deadline_opened_ ? deadline_now_ - deadline_at_open_ : 0;
  return s;
}

double quantile(std::vector<double>& values, double q) {
  if (values.empty()) return 0.0;
  // Nearest rank: the smallest value with at least q of the values at or below it.
  const auto n = values.size();
  std::size_t rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n)));
  rank = std::clamp<std::size_t>(rank, 1, n);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank - 1),
                   values.end());
  return values[rank - 1];
}

}  // namespace pmesh::probe
