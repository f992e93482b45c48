// RateMeter: the arithmetic of `pmesh-topic hz`: from the arrival times and sequence numbers of
// samples it gives the rate, the shortest and longest interval between samples, and the samples
// lost (gaps in each writer's sequence numbers), per window and in total. No DDS in it.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>

namespace pmesh::topic_tool {

struct RateReport {
  uint64_t samples = 0;
  double rate_hz = 0;  // intervals / their total duration; 0 with fewer than two samples
  double min_interval_s = 0;
  double max_interval_s = 0;
  uint64_t seq_gaps = 0;  // samples missing from writers' sequence numbers
};

class RateMeter {
 public:
  using Clock = std::chrono::steady_clock;

  // One sample from writer `writer` with sequence number `seq`, received at `at`.
  void add(uint64_t writer, uint64_t seq, Clock::time_point at);

  // The window since the last call (or the start), and starts a new one.
  RateReport take_window();
  // Everything since the start.
  RateReport total() const { return report(total_); }

 private:
  struct Accumulator {
    uint64_t samples = 0;
    uint64_t intervals = 0;
    double interval_sum_s = 0;
    double min_s = 0, max_s = 0;
    uint64_t gaps = 0;
  };
  static void add_interval(Accumulator& a, double s);
  static RateReport report(const Accumulator& a);

  std::map<uint64_t, uint64_t> last_seq_;
  std::optional<Clock::time_point> last_at_;
  Accumulator window_;
  Accumulator total_;
};

}  // namespace pmesh::topic_tool
