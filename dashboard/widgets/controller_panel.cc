#include "dashboard/widgets/controller_panel.h"

#include "dashboard/internal/format.h"

namespace pmesh::dashboard {
namespace {

Attr mode_attr(ControllerMode mode, bool stale) {
  if (stale) return Attr::Dim;
  switch (mode) {
    case ControllerMode::Normal:
      return Attr::Good;
    case ControllerMode::Degraded:
      return Attr::Warn;
    default:
      return Attr::Alarm;
  }
}

void input_row(Canvas& canvas, int row, const char* name, float metres, InputSource source,
               bool stale) {
  canvas.put(row, 0, name, Attr::Normal);
  if (source == InputSource::None) {
    canvas.put(row, 13, "  --   m  none (missing)", stale ? Attr::Dim : Attr::Alarm);
    return;
  }
  canvas.put(row, 13, internal::format("%5.2f m", metres), internal::distance_attr(metres, stale));
  canvas.put(row, 22, internal::source_name(source), stale ? Attr::Dim : Attr::Normal);
}

}  // namespace

std::string ControllerPanel::title() const {
  return "Controller";
}

int ControllerPanel::preferred_rows(const RobotView&, int) const {
  return 6;
}

void ControllerPanel::draw(Canvas& canvas, const RobotView& view) const {
  if (!view.trace) {
    internal::draw_header(canvas, title(), internal::kNoData, Attr::Dim);
    canvas.put(1, 0, "mode  ? (no ControllerTrace)", Attr::Dim);
    return;
  }
  const TraceData& t = *view.trace;
  const bool stale = t.fresh.stale;
  internal::draw_header(canvas, title(), internal::stale_tag(t.fresh), Attr::Alarm);
  canvas.put(1, 0, "mode", Attr::Normal);
  const std::string mode = internal::mode_name(t.mode);
  canvas.put(1, 6, mode, mode_attr(t.mode, stale));
  canvas.put(1, 7 + static_cast<int>(mode.size()), t.reason, Attr::Dim);
  input_row(canvas, 2, "left-front", t.left_front_m, t.left_front_source, stale);
  input_row(canvas, 3, "right-front", t.right_front_m, t.right_front_source, stale);
  input_row(canvas, 4, "front", t.front_m, t.front_source, stale);
  canvas.put(5, 0,
             internal::format("fuzzy %+.2f/%+.2f out %+.2f/%+.2f %.1fms", t.fuzzy_left_mps,
                              t.fuzzy_right_mps, t.left_mps, t.right_mps, t.inference_time_s * 1e3),
             stale ? Attr::Dim : Attr::Normal);
}

}  // namespace pmesh::dashboard
