// History: a short, evenly paced record of one value (front distance, a wheel speed) for the
// sparklines. Samples arrive at their topic's rate; the history keeps one point per `step`
// (the newest value within each step), so a sparkline column always spans the same time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

namespace pmesh::dashboard {

class History {
 public:
  explicit History(std::size_t capacity = 240, int64_t step_ns = 250'000'000);

  void add(int64_t t_ns, float value);
  void clear() { points_.clear(); }

  // The newest `n` points, oldest first (fewer when there are fewer).
  std::vector<float> last(std::size_t n) const;
  std::size_t size() const { return points_.size(); }

 private:
  struct Point {
    int64_t bucket;
    float value;
  };
  std::size_t capacity_;
  int64_t step_ns_;
  std::deque<Point> points_;
};

}  // namespace pmesh::dashboard
