#include "services/sip_bridge/sonar_tracker.h"

namespace pmesh::sip_bridge {

SonarTracker::SonarTracker(const RobotParameters& params) : params_(params) {}

void SonarTracker::reset(Clock::time_point now) {
  for (Latest& l : latest_)
    l = Latest{std::nullopt, now};
}

void SonarTracker::update(std::span<const arcos::SonarRange> fired, Clock::time_point now) {
  for (const arcos::SonarRange& s : fired) {
    if (s.index >= latest_.size()) {
      ++unknown_indices_;
      continue;
    }
    latest_[s.index] = Latest{s.range * params_.range_conv_factor, now};
  }
}

std::array<SonarSample, arcos::p3at::kSonarCount> SonarTracker::scan(Clock::time_point now) const {
  std::array<SonarSample, arcos::p3at::kSonarCount> out{};
  const double max_mm = params_.sonar_max_range_m * 1000.0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    SonarSample& s = out[i];
    const Latest& l = latest_[i];
    s.index = static_cast<uint8_t>(i);
    s.pose = params_.sonars[i];
    s.echo = l.range_mm.has_value() && *l.range_mm < max_mm;
    s.range_m = s.echo ? *l.range_mm / 1000.0 : params_.sonar_max_range_m;
    s.age_s = std::chrono::duration<double>(now - l.at).count();
  }
  return out;
}

}  // namespace pmesh::sip_bridge
