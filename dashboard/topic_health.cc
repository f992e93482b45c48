#include "dashboard/topic_health.h"

#include <algorithm>

namespace pmesh::dashboard {

TopicHealth::TopicHealth(int64_t window_ns) : window_ns_(std::max<int64_t>(1, window_ns)) {}

void TopicHealth::on_sample(uint64_t writer_id, uint64_t seq, int64_t received_ns,
                            int64_t stamp_ns) {
  ++received_;
  last_received_ns_ = received_ns;
  last_stamp_ns_ = stamp_ns;
  recent_.push_back({received_ns, stamp_ns > 0 ? stamp_ns : received_ns});
  while (!recent_.empty() && recent_.front().received_ns < received_ns - window_ns_)
    recent_.pop_front();
  uint64_t& last = last_seq_[writer_id];
  // A sequence number that goes backwards is a restarted writer or a duplicate, not a loss.
  if (last != 0 && seq > last + 1) lost_ += seq - last - 1;
  last = seq;
}

double TopicHealth::rate_hz(int64_t now_ns) const {
  // The samples received within the window; their spacing by source stamps, which are exact,
  // where receive times are only as fine as the dashboard's polling.
  const int64_t from = now_ns - window_ns_;
  std::size_t n = 0;
  int64_t first = 0;
  int64_t last = 0;
  for (const Arrival& a : recent_) {
    if (a.received_ns < from || a.received_ns > now_ns) continue;
    first = n == 0 ? a.stamp_ns : std::min(first, a.stamp_ns);
    last = n == 0 ? a.stamp_ns : std::max(last, a.stamp_ns);
    ++n;
  }
  if (n == 0) return 0.0;
  if (n == 1 || last <= first)
    return 1e9 / static_cast<double>(window_ns_);  // one sample: no spacing yet
  return static_cast<double>(n - 1) * 1e9 / static_cast<double>(last - first);
}

double TopicHealth::age_s(int64_t now_ns) const {
  if (received_ == 0 && last_received_ns_ == 0) return 0.0;
  int64_t newest = last_received_ns_;
  if (last_stamp_ns_ > 0) newest = std::min(newest, last_stamp_ns_);
  return std::max(0.0, static_cast<double>(now_ns - newest) * 1e-9);
}

void TopicHealth::reset() {
  recent_.clear();
  received_ = 0;
  lost_ = 0;
}

}  // namespace pmesh::dashboard
