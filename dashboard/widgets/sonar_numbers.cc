#include "dashboard/widgets/sonar_numbers.h"

#include "dashboard/internal/format.h"

namespace pmesh::dashboard {
namespace {
constexpr int kCellWidth = 10;  // "15 0.42   "
}

std::string SonarNumbers::title() const {
  return "Sonar ranges (m)";
}

int SonarNumbers::preferred_rows(const RobotView& view, int width) const {
  const int per_row = std::max(1, width / kCellWidth);
  const int n = view.sonar ? static_cast<int>(view.sonar->beams.size()) : 0;
  return 1 + std::max(1, (n + per_row - 1) / per_row);
}

void SonarNumbers::draw(Canvas& canvas, const RobotView& view) const {
  if (!view.sonar) {
    internal::draw_header(canvas, title(), internal::kNoData, Attr::Dim);
    return;
  }
  const SonarData& s = *view.sonar;
  internal::draw_header(canvas, title(), internal::stale_tag(s.fresh), Attr::Alarm);
  const int per_row = std::max(1, canvas.cols() / kCellWidth);
  int i = 0;
  for (const SonarBeam& beam : s.beams) {
    const int row = 1 + i / per_row;
    const int col = (i % per_row) * kCellWidth;
    const Attr attr = beam.echo ? internal::distance_attr(beam.range_m, s.fresh.stale) : Attr::Dim;
    canvas.put(row, col, internal::format("%d", beam.index), Attr::Dim);
    canvas.put(row, col + (beam.index >= 10 ? 3 : 2), internal::range_text(beam), attr);
    ++i;
  }
  if (s.beams.empty()) canvas.put(1, 0, "scan has no readings", Attr::Dim);
}

}  // namespace pmesh::dashboard
