#include "dashboard/widgets/stereo_panel.h"

#include "dashboard/internal/format.h"

namespace pmesh::dashboard {

std::string StereoPanel::title() const {
  return "Stereo";
}

int StereoPanel::preferred_rows(const RobotView&, int) const {
  return 2;
}

void StereoPanel::draw(Canvas& canvas, const RobotView& view) const {
  if (!view.stereo) {
    internal::draw_header(canvas, title(), internal::kNoData, Attr::Dim);
    return;
  }
  const StereoData& s = *view.stereo;
  const bool stale = s.fresh.stale;
  internal::draw_header(canvas, title(), internal::stale_tag(s.fresh), Attr::Alarm);
  canvas.put(1, 0, "front", Attr::Normal);
  if (s.obstacle) {
    canvas.put(1, 6, internal::format("%.2f m", s.front_distance_m),
               internal::distance_attr(s.front_distance_m, stale));
  } else {
    canvas.put(1, 6, "clear", stale ? Attr::Dim : Attr::Good);
  }
  canvas.put(1, 14, internal::format("age %.2fs", s.fresh.age_s),
             stale ? Attr::Alarm : Attr::Normal);
  // What the matcher had to work with; the rest of the line when the column is wide enough.
  canvas.put(1, 25,
             internal::format("match %u/%u  disp %.1fpx  %.1fms", s.matched_points,
                              s.contour_points, s.disparity_px, s.processing_time_s * 1e3),
             stale ? Attr::Dim : Attr::Normal);
}

}  // namespace pmesh::dashboard
