#include "dashboard/widgets/stereo_panel.h"

#include "dashboard/internal/format.h"

namespace pmesh::dashboard {

std::string StereoPanel::title() const {
  return "Stereo";
}

int StereoPanel::preferred_rows(const RobotView& view, int) const {
  return view.truth ? 3 : 2;  // with the simulator's truth: the measured front beside the true one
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
  if (view.truth && canvas.rows() > 2) {
    const TruthData& t = *view.truth;
    canvas.put(2, 0, "true", Attr::Dim);
    canvas.put(2, 6, t.front_obstacle ? internal::format("%.2f m", t.front_distance_m) : "clear",
               Attr::Dim);
    if (t.front_obstacle && s.obstacle) {
      canvas.put(2, 14, internal::format("error %+.2f m", s.front_distance_m - t.front_distance_m),
                 stale ? Attr::Dim : Attr::Normal);
    }
  }
}

}  // namespace pmesh::dashboard
