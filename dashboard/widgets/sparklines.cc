#include "dashboard/widgets/sparklines.h"

#include <algorithm>
#include <cmath>

#include "dashboard/internal/format.h"

namespace pmesh::dashboard {
namespace {

constexpr int kLabel = 17;  // "front   1.23 m  "

void line(Canvas& canvas, int row, const char* name, const std::vector<float>& values, float lo,
          float hi, const char* unit) {
  canvas.put(row, 0, name, Attr::Normal);
  if (values.empty()) {
    canvas.put(row, 7, "--", Attr::Dim);
    return;
  }
  canvas.put(row, 7, internal::format("%+6.2f%s", values.back(), unit), Attr::Bold);
  const int width = std::max(0, canvas.cols() - kLabel);
  std::vector<float> tail(
      values.end() - std::min<std::ptrdiff_t>(width, static_cast<std::ptrdiff_t>(values.size())),
      values.end());
  canvas.put(row, kLabel, internal::sparkline(tail, lo, hi), Attr::Good);
}

float top_of(const std::vector<float>& a, float floor) {
  float m = floor;
  for (float v : a)
    m = std::max(m, std::fabs(v));
  return m;
}

}  // namespace

std::string Sparklines::title() const {
  return "History (1 char = 0.25 s)";
}

int Sparklines::preferred_rows(const RobotView&, int) const {
  return 5;
}

void Sparklines::draw(Canvas& canvas, const RobotView& view) const {
  internal::draw_header(canvas, title());
  // Distances from 0 to the largest seen (at least 2 m); speeds symmetric about 0.
  const float far = std::max(top_of(view.front_history, 2.0f), top_of(view.stereo_history, 2.0f));
  const float fast =
      std::max(top_of(view.left_wheel_history, 0.1f), top_of(view.right_wheel_history, 0.1f));
  line(canvas, 1, "front", view.front_history, 0.0f, far, "m");
  line(canvas, 2, "stereo", view.stereo_history, 0.0f, far, "m");
  line(canvas, 3, "L v", view.left_wheel_history, -fast, fast, "");
  line(canvas, 4, "R v", view.right_wheel_history, -fast, fast, "");
}

}  // namespace pmesh::dashboard
