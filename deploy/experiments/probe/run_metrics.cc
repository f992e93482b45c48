#include "deploy/experiments/probe/run_metrics.h"

#include <algorithm>

namespace pmesh::probe {

void RunMetrics::Dwell::at(int64_t now_ns, int new_state, bool counting) {
  if (counting && state >= 0 && timed && now_ns > last_ns) ns[state] += now_ns - last_ns;
  last_ns = now_ns;
  timed = true;
  state = new_state;
}

bool RunMetrics::in_window(int64_t received_ns) const {
  return open_ && received_ns >= open_ns_ && (!complete_ || received_ns <= close_ns_);
}

void RunMetrics::on_truth(const TruthSample& s) {
  if (complete_) return;
  if (!open_) {
    if (s.distance_travelled_m < config_.moving_m && s.sim_time_s < config_.warmup_s) return;
    open_ = true;
    open_sim_s_ = s.sim_time_s;
    open_ns_ = s.received_ns;
    collisions_at_open_ = s.collision_count;
    distance_at_open_ = s.distance_travelled_m;
    min_clearance_ = s.clearance_m;
    // The dwell clocks start now, in the state they were last seen in.
    modes_.last_ns = s.received_ns;
    modes_.timed = true;
    timeout_.last_ns = s.received_ns;
    timeout_.timed = true;
  }
  ++truth_samples_;
  last_sim_s_ = s.sim_time_s;
  last_truth_ns_ = s.received_ns;
  collisions_ = s.collision_count;
  distance_ = s.distance_travelled_m;
  min_clearance_ = std::min(min_clearance_, s.clearance_m);
  if (s.sim_time_s - open_sim_s_ >= config_.duration_s) {
    complete_ = true;
    close_ns_ = s.received_ns;
    modes_.at(s.received_ns, modes_.state, true);
    timeout_.at(s.received_ns, timeout_.state, true);
  }
}

void RunMetrics::on_trace(const TraceSample& s) {
  if (complete_) return;
  if (open_) ++traces_;
  modes_.at(s.received_ns, static_cast<int>(s.mode), open_);
}

void RunMetrics::on_bridge(const BridgeSample& s) {
  if (complete_) return;
  timeout_.at(s.received_ns, s.command_timeout ? 1 : 0, open_);
}

void RunMetrics::on_link(const std::string& topic, const LinkSample& s) {
  LinkStats& link = links_[topic];
  if (!open_ || s.received_ns < open_ns_) {
    link.before_window(s);
  } else if (in_window(s.received_ns)) {
    link.add(s);
  }
}

void RunMetrics::on_deadline_count(const std::string& topic, uint64_t cumulative) {
  if (complete_) return;
  links_[topic].set_deadline_count(cumulative, open_);
}

double RunMetrics::share_s(const Dwell& d, int state) const {
  int64_t total = 0;
  for (const auto& [k, v] : d.ns)
    total += v;
  if (total <= 0) return 0.0;
  const auto it = d.ns.find(state);
  const double share = it == d.ns.end() ? 0.0 : static_cast<double>(it->second) / total;
  return share * (last_sim_s_ - open_sim_s_);
}

RunSummary RunMetrics::summary() const {
  RunSummary r;
  r.window_open = open_;
  r.complete = complete_;
  if (!open_) {
    for (const auto& [name, link] : links_)
      r.links[name] = LinkSummary{};
    return r;
  }
  r.window_start_sim_s = open_sim_s_;
  r.measured_sim_s = last_sim_s_ - open_sim_s_;
  r.measured_wall_s = static_cast<double>(last_truth_ns_ - open_ns_) * 1e-9;
  r.collisions = collisions_ - collisions_at_open_;
  r.min_clearance_m = min_clearance_;
  r.distance_m = distance_ - distance_at_open_;
  r.mean_speed_mps = r.measured_sim_s > 0 ? r.distance_m / r.measured_sim_s : 0.0;
  r.truth_samples = truth_samples_;
  // The dwell in the state being held now counts up to the last truth sample.
  Dwell modes = modes_;
  Dwell timeout = timeout_;
  if (!complete_) {
    modes.at(last_truth_ns_, modes.state, true);
    timeout.at(last_truth_ns_, timeout.state, true);
  }
  r.time_normal_s = share_s(modes, static_cast<int>(ControlMode::kNormal));
  r.time_degraded_s = share_s(modes, static_cast<int>(ControlMode::kDegraded));
  r.time_stopped_s = share_s(modes, static_cast<int>(ControlMode::kStopped));
  r.time_emergency_s = share_s(modes, static_cast<int>(ControlMode::kEmergency));
  r.time_command_timeout_s = share_s(timeout, 1);
  r.traces = traces_;
  for (const auto& [name, link] : links_)
    r.links[name] = link.summary();
  return r;
}

}  // namespace pmesh::probe
