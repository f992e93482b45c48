#include "services/fuzzy_controller/input_fusion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace pmesh::fuzzy {

const char* to_string(Source source) {
  switch (source) {
    case Source::None:
      return "none";
    case Source::Sonar:
      return "sonar";
    case Source::Stereo:
      return "stereo";
  }
  return "?";
}

InputFusion::InputFusion(FusionConfig config) : config_(std::move(config)) {}

double InputFusion::clamp(double v) const {
  return std::clamp(v, 0.0, config_.universe_max_m);
}

bool InputFusion::echo_in_path(const SonarSnapshot& sonar, const SonarRange& r) const {
  const double w = config_.front_path_half_width_m;
  if (!(w > 0)) return true;
  // The cone's lateral extent at the measured range; sin is monotonic over a forward cone.
  const double half = sonar.beam_width_rad / 2;
  const double lo = r.y_m + r.range_m * std::sin(r.heading_rad - half);
  const double hi = r.y_m + r.range_m * std::sin(r.heading_rad + half);
  return lo <= w && hi >= -w;
}

FusedInput InputFusion::sonar_min(const SonarSnapshot& sonar, const std::vector<int>& group,
                                  bool path_only) const {
  double nearest = std::numeric_limits<double>::infinity();
  bool any = false;
  for (const SonarRange& r : sonar.readings) {
    if (!in_group(group, r.index)) continue;
    if (!fresh_reading(r, config_.max_reading_age_s)) continue;
    any = true;
    if (path_only && r.echo && !echo_in_path(sonar, r)) continue;  // beside the robot: clear ahead
    const double range = r.echo ? r.range_m : sonar.max_range_m;
    nearest = std::min(nearest, range);
  }
  if (!any) return {};
  return {clamp(std::isfinite(nearest) ? nearest : sonar.max_range_m), Source::Sonar};
}

FusedInputs InputFusion::fuse(const SonarSnapshot& sonar,
                              const std::optional<StereoSnapshot>& stereo, int64_t now_ns) const {
  FusedInputs out;
  out.left_front = sonar_min(sonar, config_.left_sonars, false);
  out.right_front = sonar_min(sonar, config_.right_sonars, false);
  const FusedInput front_sonar = sonar_min(sonar, config_.front_sonars, true);
  out.front = front_sonar;

  if (!stereo) return out;
  char note[128];
  const double age_s = static_cast<double>(now_ns - stereo->stamp_ns) * 1e-9;
  const double d = stereo->front_distance_m;
  if (!(age_s <= config_.stereo_max_age_s)) {
    std::snprintf(note, sizeof note, "stereo stale (%.2f s old)", age_s);
  } else if (stereo->too_near) {
    // Nearer than the camera measures: near, whatever the distance field says.
    const bool sonar_nearer =
        front_sonar.source == Source::Sonar && front_sonar.value_m < config_.stereo_blind_zone_m;
    out.front =
        sonar_nearer ? front_sonar : FusedInput{clamp(config_.stereo_blind_zone_m), Source::Stereo};
    if (!sonar_nearer) out.stereo_seq = stereo->seq;
    out.note = "stereo: obstacle too near to measure";
    return out;
  } else if (!stereo->obstacle) {
    std::snprintf(note, sizeof note, "stereo sees nothing in range");
  } else if (!std::isfinite(d) || d > config_.stereo_max_range_m) {
    std::snprintf(note, sizeof note, "stereo distance %.2f m out of range", d);
  } else if (d < config_.stereo_blind_zone_m) {
    std::snprintf(note, sizeof note, "stereo distance %.2f m inside the blind zone", d);
  } else if (front_sonar.source == Source::Sonar &&
             front_sonar.value_m < config_.stereo_blind_zone_m) {
    std::snprintf(note, sizeof note, "sonar sees %.2f m, inside the camera's blind zone",
                  front_sonar.value_m);
  } else {
    out.front = {clamp(d), Source::Stereo};
    out.stereo_seq = stereo->seq;
    return out;
  }
  out.note = note;
  return out;
}

}  // namespace pmesh::fuzzy
