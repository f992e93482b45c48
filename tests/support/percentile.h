// The nearest-rank percentile of a sample, as the benchmarks and the closed-loop tests report
// their latencies and errors: the smallest value with at least the share p of the sample at or
// below it (p 0.5 the median, 0.99 the p99). NaN for an empty sample, so that a figure that was
// never measured cannot pass for zero.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace pmesh::testing {

inline double percentile(std::vector<double> sample, double p) {
  if (sample.empty()) return NAN;
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(sample.size())));
  const std::size_t i = std::min(rank == 0 ? 0 : rank - 1, sample.size() - 1);
  std::nth_element(sample.begin(), sample.begin() + static_cast<std::ptrdiff_t>(i), sample.end());
  return sample[i];
}

}  // namespace pmesh::testing
