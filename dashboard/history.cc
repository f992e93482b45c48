#include "dashboard/history.h"

#include <algorithm>
#include <cmath>

namespace pmesh::dashboard {

History::History(std::size_t capacity, int64_t step_ns)
    : capacity_(std::max<std::size_t>(1, capacity)), step_ns_(std::max<int64_t>(1, step_ns)) {}

void History::add(int64_t t_ns, float value) {
  if (!std::isfinite(value)) return;
  const int64_t bucket = t_ns / step_ns_;
  if (!points_.empty() && bucket <= points_.back().bucket) {
    // Same step (or a clock step backwards): the newest value wins.
    points_.back().value = value;
    return;
  }
  points_.push_back({bucket, value});
  while (points_.size() > capacity_)
    points_.pop_front();
}

std::vector<float> History::last(std::size_t n) const {
  const std::size_t k = std::min(n, points_.size());
  std::vector<float> out;
  out.reserve(k);
  for (auto it = points_.end() - static_cast<std::ptrdiff_t>(k); it != points_.end(); ++it)
    out.push_back(it->value);
  return out;
}

}  // namespace pmesh::dashboard
