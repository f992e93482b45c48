#include "dashboard/topic_health.h"

#include <algorithm>

namespace pmesh::dashboard {

TopicHealth::TopicHealth(int64_t window_ns) : window_ns_(std::max<int64_t>(1, window_ns)) {}

void TopicHealth::on_sample(uint64_t writer_id, uint64_t seq, int64_t received_ns,
                            int64_t stamp_ns) {
  if (received_ == 0 && counting_since_ns_ == 0) counting_since_ns_ = received_ns;
  ++received_;
  last_received_ns_ = received_ns;
  last_stamp_ns_ = stamp_ns;
  recent_.push_back(received_ns);
  while (!recent_.empty() && recent_.front() < received_ns - window_ns_)
    recent_.pop_front();
  uint64_t& last = last_seq_[writer_id];
  // A sequence number that goes backwards is a restarted writer or a duplicate, not a loss.
  if (last != 0 && seq > last + 1) lost_ += seq - last - 1;
  last = seq;
}

double TopicHealth::rate_hz(int64_t now_ns) const {
  const int64_t from = now_ns - window_ns_;
  const auto n = std::count_if(recent_.begin(), recent_.end(),
                               [&](int64_t t) { return t >= from && t <= now_ns; });
  if (n == 0) return 0.0;
  // Until the window has filled, divide by the time actually watched (at least a second, so
  // that one early sample does not read as a high rate).
  const int64_t watched =
      std::clamp<int64_t>(now_ns - counting_since_ns_, 1'000'000'000, window_ns_);
  return static_cast<double>(n) * 1e9 / static_cast<double>(watched);
}

double TopicHealth::age_s(int64_t now_ns) const {
  if (received_ == 0 && last_received_ns_ == 0) return 0.0;
  int64_t newest = last_received_ns_;
  if (last_stamp_ns_ > 0) newest = std::min(newest, last_stamp_ns_);
  return std::max(0.0, static_cast<double>(now_ns - newest) * 1e-9);
}

void TopicHealth::reset(int64_t now_ns) {
  recent_.clear();
  received_ = 0;
  lost_ = 0;
  counting_since_ns_ = now_ns;
}

}  // namespace pmesh::dashboard
