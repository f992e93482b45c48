// StereoAgreement: how well the live stereo front distance agrees with the simulator's truth.
// Each StereoObstacle is stamped with its frame's exposure time, and SimTruth carries the true
// distance to the nearest obstacle in the same front region at its own stamp (one clock: the
// simulator's), so a result is paired with the truth sample nearest its exposure once the truth
// has moved past it. Also the share of the controller's steps whose front came from stereo.
// Plain C++, no DDS.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

namespace pmesh::probe {

struct FrontTruth {
  int64_t stamp_ns = 0;
  bool obstacle = false;  // something inside the front region
  double distance_m = 0;  // forward distance to it, when obstacle
};

struct StereoResultSample {
  int64_t stamp_ns = 0;  // the frame's exposure
  bool obstacle = false;
  bool too_near = false;  // nearer than the camera measures: no distance
  double distance_m = 0;
};

struct StereoAgreementSummary {
  uint64_t results = 0;        // StereoObstacle samples seen
  uint64_t with_distance = 0;  // of those, with a measured front distance
  uint64_t too_near = 0;       // reported too near to measure
  uint64_t paired = 0;         // with a distance while the truth saw something too
  uint64_t truth_clear = 0;    // with a distance while the truth saw nothing in the region
  double error_median_m = 0;   // |stereo - truth| over the paired results; 0 when none
  double error_p95_m = 0;
  uint64_t steps = 0;         // controller steps seen
  uint64_t stereo_steps = 0;  // of those, with the front from stereo
  double stereo_step_share = 0;
};

class StereoAgreement {
 public:
  void on_truth(const FrontTruth& t);
  void on_result(const StereoResultSample& r);
  void on_step(bool front_from_stereo);
  // Pairs what is still waiting with the truth there is (call once at the end).
  void finish();
  StereoAgreementSummary summary() const;

 private:
  void pair_ready(bool all);
  void pair(const StereoResultSample& r);

  // Truth samples kept for pairing: a few seconds' worth is plenty (results arrive within one
  // frame period or two of their exposure).
  static constexpr int64_t kKeepNs = 5'000'000'000;
  // A result is paired once truth has arrived this far past its exposure, so that the truth
  // sample on either side of it is known.
  static constexpr int64_t kSettleNs = 100'000'000;

  std::deque<FrontTruth> truth_;
  std::deque<StereoResultSample> pending_;
  std::vector<double> errors_m_;
  StereoAgreementSummary s_;
};

}  // namespace pmesh::probe
