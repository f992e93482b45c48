#include "dashboard/internal/format.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace pmesh::dashboard::internal {

std::string format(const char* fmt, ...) {
  char buffer[512];
  va_list args;
  va_start(args, fmt);
  const int n = std::vsnprintf(buffer, sizeof buffer, fmt, args);
  va_end(args);
  if (n < 0) return {};
  return std::string(buffer, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof buffer - 1));
}

void draw_header(Canvas& canvas, std::string_view title, std::string_view tag, Attr tag_attr) {
  const int w = canvas.cols();
  if (w <= 0 || canvas.rows() <= 0) return;
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string.
  std::string line = "-- ";
  line.append(title).append(" ");
  if (static_cast<int>(line.size()) < w)
    line.append(static_cast<std::size_t>(w) - line.size(), '-');
  canvas.put(0, 0, line, Attr::Title);
  if (!tag.empty()) {
    std::string t = " ";
    t.append(tag).append(" ");
    const int col =
        std::max(static_cast<int>(title.size()) + 4, w - static_cast<int>(t.size()) - 1);
    canvas.put(0, col, t, tag_attr);
  }
}

std::string stale_tag(const Freshness& f) {
  return f.stale ? format("STALE %.1fs", f.age_s) : std::string();
}

Attr distance_attr(float metres, bool stale) {
  if (stale) return Attr::Dim;
  if (metres < 0.3f) return Attr::Alarm;
  if (metres < 0.6f) return Attr::Warn;
  if (metres < 1.0f) return Attr::Notice;
  return Attr::Good;
}

std::string bar(float value, float full_scale, int width) {
  if (width < 3) return std::string(static_cast<std::size_t>(std::max(0, width)), ' ');
  if (width % 2 == 0) --width;
  const int half = width / 2;
  std::string out(static_cast<std::size_t>(width), ' ');
  out[static_cast<std::size_t>(half)] = '|';
  if (!std::isfinite(value) || full_scale <= 0) return out;
  const double cells = std::fabs(value) / full_scale * half;
  const bool over = cells > half + 1e-9;
  const int n = std::min(half, static_cast<int>(std::lround(cells)));
  for (int i = 1; i <= n; ++i) {
    out[static_cast<std::size_t>(value > 0 ? half + i : half - i)] = '#';
  }
  if (over) out[value > 0 ? out.size() - 1 : 0] = value > 0 ? '>' : '<';
  return out;
}

std::string sparkline(const std::vector<float>& values, float lo, float hi) {
  static constexpr std::string_view kLevels = "_.-~=+*#";
  std::string out;
  out.reserve(values.size());
  const float span = hi - lo;
  for (float v : values) {
    double f = span > 0 ? (v - lo) / span : 0.0;
    f = std::clamp(f, 0.0, 1.0);
    const auto level = static_cast<std::size_t>(std::lround(f * (kLevels.size() - 1)));
    out += kLevels[level];
  }
  return out;
}

const char* mode_name(ControllerMode mode) {
  switch (mode) {
    case ControllerMode::Normal:
      return "NORMAL";
    case ControllerMode::Degraded:
      return "DEGRADED";
    case ControllerMode::Stopped:
      return "STOPPED";
    case ControllerMode::Emergency:
      return "EMERGENCY";
  }
  return "UNKNOWN";
}

const char* source_name(InputSource source) {
  switch (source) {
    case InputSource::None:
      return "none";
    case InputSource::Sonar:
      return "sonar";
    case InputSource::Stereo:
      return "stereo";
  }
  return "?";
}

const char* link_name(LinkStatus link) {
  switch (link) {
    case LinkStatus::Disconnected:
      return "DISCONNECTED";
    case LinkStatus::Connecting:
      return "CONNECTING";
    case LinkStatus::Connected:
      return "CONNECTED";
    case LinkStatus::Reconnecting:
      return "RECONNECTING";
  }
  return "UNKNOWN";
}

const char* state_name(ServiceState state) {
  switch (state) {
    case ServiceState::Starting:
      return "STARTING";
    case ServiceState::Running:
      return "RUNNING";
    case ServiceState::Degraded:
      return "DEGRADED";
    case ServiceState::Stopping:
      return "STOPPING";
    case ServiceState::Stopped:
      return "STOPPED";
  }
  return "UNKNOWN";
}

std::string range_text(const SonarBeam& beam) {
  if (!beam.echo) return "far";
  if (beam.range_m >= 99.5f || beam.range_m < 0.0f) return "?";
  if (beam.range_m >= 10.0f) return format("%.1f", beam.range_m);
  return format("%.2f", beam.range_m);
}

}  // namespace pmesh::dashboard::internal
