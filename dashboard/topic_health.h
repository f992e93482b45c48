// TopicHealth: how one topic is doing for one robot: how many samples arrived, their rate over
// a sliding window, when the last one arrived, and how many went missing (gaps in each writer's
// sequence numbers). Plain bookkeeping; the DDS adapter feeds it receive times.
#pragma once

#include <cstdint>
#include <deque>
#include <map>

namespace pmesh::dashboard {

class TopicHealth {
 public:
  TopicHealth() : TopicHealth(5'000'000'000) {}
  explicit TopicHealth(int64_t window_ns);

  // One sample from writer `writer_id` (any number naming the writer) with sequence `seq` and
  // source stamp `stamp_ns` (0: none), received at `received_ns`.
  void on_sample(uint64_t writer_id, uint64_t seq, int64_t received_ns, int64_t stamp_ns = 0);

  // Samples per second over the window ending at `now_ns` (0 before the first sample).
  double rate_hz(int64_t now_ns) const;
  uint64_t received() const { return received_; }
  uint64_t lost() const { return lost_; }
  int64_t last_received_ns() const { return last_received_ns_; }
  // How old the newest sample is at `now_ns`: by its source stamp or its arrival, whichever is
  // older (a transient-local sample can arrive now and be old).
  double age_s(int64_t now_ns) const;
  bool seen() const { return received_ > 0; }

  // Zeroes the counters and the rate window (the last-received time stays: it is not a counter).
  void reset();

 private:
  int64_t window_ns_;
  struct Arrival {
    int64_t received_ns;
    int64_t stamp_ns;  // the source stamp, or the receive time when the sample had none
  };
  std::deque<Arrival> recent_;  // samples received within the window
  std::map<uint64_t, uint64_t> last_seq_;
  uint64_t received_ = 0;
  uint64_t lost_ = 0;
  int64_t last_received_ns_ = 0;
  int64_t last_stamp_ns_ = 0;
};

}  // namespace pmesh::dashboard
