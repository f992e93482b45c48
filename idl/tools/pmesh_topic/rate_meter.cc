#include "idl/tools/pmesh_topic/rate_meter.h"

#include <algorithm>

namespace pmesh::topic_tool {

void RateMeter::add_interval(Accumulator& a, double s) {
  a.min_s = a.intervals == 0 ? s : std::min(a.min_s, s);
  a.max_s = a.intervals == 0 ? s : std::max(a.max_s, s);
  ++a.intervals;
  a.interval_sum_s += s;
}

void RateMeter::add(uint64_t writer, uint64_t seq, Clock::time_point at) {
  uint64_t gaps = 0;
  auto [it, fresh] = last_seq_.try_emplace(writer, seq);
  if (!fresh) {
    if (seq > it->second + 1) gaps = seq - it->second - 1;
    it->second = std::max(it->second, seq);
  }
  for (Accumulator* a : {&window_, &total_}) {
    ++a->samples;
    a->gaps += gaps;
  }
  if (last_at_) {
    const double s = std::chrono::duration<double>(at - *last_at_).count();
    // An interval belongs to the window its second sample arrived in.
    add_interval(window_, s);
    add_interval(total_, s);
  }
  last_at_ = at;
}

RateReport RateMeter::take_window() {
  const RateReport r = report(window_);
  window_ = Accumulator{};
  return r;
}

RateReport RateMeter::report(const Accumulator& a) {
  RateReport r;
  r.samples = a.samples;
  r.seq_gaps = a.gaps;
  if (a.intervals > 0 && a.interval_sum_s > 0)
    r.rate_hz = static_cast<double>(a.intervals) / a.interval_sum_s;
  r.min_interval_s = a.min_s;
  r.max_interval_s = a.max_s;
  return r;
}

}  // namespace pmesh::topic_tool
