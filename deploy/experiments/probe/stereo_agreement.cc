#include "deploy/experiments/probe/stereo_agreement.h"

#include <cmath>
#include <cstdlib>

#include "deploy/experiments/probe/link_stats.h"

namespace pmesh::probe {

void StereoAgreement::on_truth(const FrontTruth& t) {
  truth_.push_back(t);
  while (!truth_.empty() && truth_.front().stamp_ns < t.stamp_ns - kKeepNs)
    truth_.pop_front();
  pair_ready(false);
}

void StereoAgreement::on_result(const StereoResultSample& r) {
  ++s_.results;
  if (r.too_near) {
    ++s_.too_near;
    return;
  }
  if (!r.obstacle || !std::isfinite(r.distance_m)) return;
  ++s_.with_distance;
  pending_.push_back(r);
  pair_ready(false);
}

void StereoAgreement::on_step(bool front_from_stereo) {
  ++s_.steps;
  if (front_from_stereo) ++s_.stereo_steps;
}

void StereoAgreement::finish() {
  pair_ready(true);
}

void StereoAgreement::pair_ready(bool all) {
  while (!pending_.empty() && !truth_.empty() &&
         (all || truth_.back().stamp_ns >= pending_.front().stamp_ns + kSettleNs)) {
    pair(pending_.front());
    pending_.pop_front();
  }
}

void StereoAgreement::pair(const StereoResultSample& r) {
  const FrontTruth* nearest = nullptr;
  int64_t best = 0;
  for (const FrontTruth& t : truth_) {
    const int64_t gap = std::llabs(t.stamp_ns - r.stamp_ns);
    if (!nearest || gap < best) {
      nearest = &t;
      best = gap;
    }
  }
  // Truth older than what is kept, or not yet sent: nothing to compare with.
  if (!nearest || best > kSettleNs) return;
  if (!nearest->obstacle) {
    ++s_.truth_clear;
    return;
  }
  ++s_.paired;
  errors_m_.push_back(std::abs(r.distance_m - nearest->distance_m));
}

StereoAgreementSummary StereoAgreement::summary() const {
  StereoAgreementSummary s = s_;
  std::vector<double> errors = errors_m_;
  s.error_median_m = quantile(errors, 0.5);
  s.error_p95_m = quantile(errors, 0.95);
  s.stereo_step_share =
      s.steps ? static_cast<double>(s.stereo_steps) / static_cast<double>(s.steps) : 0;
  return s;
}

}  // namespace pmesh::probe
