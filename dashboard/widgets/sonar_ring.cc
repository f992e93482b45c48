#include "dashboard/widgets/sonar_ring.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

#include "dashboard/internal/format.h"

namespace pmesh::dashboard {
namespace {

// Where each beam goes in the picture, relative to the robot's centre column c: the ray runs
// from `from` (next to the outline) to `to`; the label sits at `label`. Indices follow ARCOS
// numbering: 0 is the left side, 1..6 sweep the front, 7 the right side; the rear ring goes on
// from 8 (right side) round the back (9..14, the front's mirror image below the outline) to 15
// (left side).
struct Slot {
  int from_row, from_dc;
  int to_row, to_dc;
  int label_row, label_dc;
};
constexpr std::array<Slot, 8> kSlots{{
    {7, -7, 7, -12, 7, -17},  // 0: left, +90 deg
    {6, -6, 3, -12, 2, -16},  // 1: +50 deg
    {5, -3, 2, -6, 1, -9},    // 2: +30 deg
    {5, -1, 2, -2, 1, -4},    // 3: +10 deg
    {5, 1, 2, 2, 1, 1},       // 4: -10 deg
    {5, 3, 2, 6, 1, 6},       // 5: -30 deg
    {6, 6, 3, 12, 2, 13},     // 6: -50 deg
    {7, 7, 7, 12, 7, 14},     // 7: right, -90 deg
}};
constexpr std::array<Slot, 8> kRearSlots{{
    {8, 7, 8, 12, 8, 14},       // 8: right, -90 deg
    {8, 6, 11, 12, 12, 13},     // 9: -130 deg
    {9, 3, 12, 6, 13, 6},       // 10: -150 deg
    {9, 1, 12, 2, 13, 1},       // 11: -170 deg
    {9, -1, 12, -2, 13, -4},    // 12: 170 deg
    {9, -3, 12, -6, 13, -9},    // 13: 150 deg
    {8, -6, 11, -12, 12, -16},  // 14: 130 deg
    {8, -7, 8, -12, 8, -17},    // 15: left, +90 deg
}};
constexpr int kRows = 10;      // header, 8 rows of picture, the "nearest" line
constexpr int kRowsRear = 15;  // with the rear ring drawn below the outline

const Slot* slot_of(int index, bool rear) {
  if (index >= 0 && index < 8) return &kSlots[static_cast<std::size_t>(index)];
  if (rear && index >= 8 && index < 16) return &kRearSlots[static_cast<std::size_t>(index - 8)];
  return nullptr;
}

bool has_rear_ring(const RobotView& view) {
  if (!view.sonar) return false;
  return std::any_of(view.sonar->beams.begin(), view.sonar->beams.end(),
                     [](const SonarBeam& b) { return b.index >= 8 && b.index < 16; });
}

char ray_char(int dr, int dc) {
  if (std::abs(dc) > 2 * std::abs(dr)) return '-';
  if (std::abs(dr) > 2 * std::abs(dc)) return '|';
  // Rows grow downwards: going up and left is '\', up and right is '/'.
  return (dr < 0) == (dc < 0) ? '\\' : '/';
}

}  // namespace

std::string SonarRing::title() const {
  return "Sonar ring";
}

int SonarRing::preferred_rows(const RobotView& view, int) const {
  return has_rear_ring(view) ? kRowsRear : kRows;
}

void SonarRing::draw(Canvas& canvas, const RobotView& view) const {
  if (!view.sonar) {
    internal::draw_header(canvas, title(), internal::kNoData, Attr::Dim);
  } else {
    internal::draw_header(canvas, title(), internal::stale_tag(view.sonar->fresh), Attr::Alarm);
  }
  const int c = canvas.cols() / 2;
  canvas.put(6, c - 5, "+---------+", Attr::Bold);
  canvas.put(7, c - 5, "|  P3-AT  |", Attr::Bold);
  canvas.put(8, c - 5, "+---------+", Attr::Bold);
  canvas.put(5, c - 0, "^", Attr::Dim);
  if (!view.sonar) return;
  const SonarData& s = *view.sonar;
  // The rear ring when the scan has it and there is room for it below the robot.
  const bool rear = has_rear_ring(view) && canvas.rows() >= kRowsRear;
  const int nearest_row = rear ? kRowsRear - 1 : kRows - 1;
  const bool stale = s.fresh.stale;
  const float max_range = s.max_range_m > 0 ? s.max_range_m : 5.0f;
  const SonarBeam* nearest = nullptr;
  for (const SonarBeam& beam : s.beams) {
    const Slot* found = slot_of(beam.index, rear);
    if (!found) continue;
    const Slot& slot = *found;
    const Attr attr =
        beam.echo ? internal::distance_attr(beam.range_m, stale) : (stale ? Attr::Dim : Attr::Good);
    // The ray, with the echo marked '*' at its fraction of the maximum range.
    const int dr = slot.to_row - slot.from_row;
    const int dc = slot.to_dc - slot.from_dc;
    const int steps = std::max(std::abs(dr), std::abs(dc));
    const char ch = ray_char(dr, dc);
    int mark = steps + 1;  // past the end: no echo
    if (beam.echo) {
      mark = std::clamp(static_cast<int>(std::floor(beam.range_m / max_range * (steps + 1))), 0,
                        steps);
    }
    for (int i = 0; i <= steps && i <= mark; ++i) {
      const double f = steps ? static_cast<double>(i) / steps : 0.0;
      const int row = slot.from_row + static_cast<int>(std::lround(dr * f));
      const int col = c + slot.from_dc + static_cast<int>(std::lround(dc * f));
      canvas.put(row, col, std::string(1, i == mark ? '*' : ch), attr);
    }
    canvas.put(slot.label_row, c + slot.label_dc, internal::range_text(beam), attr);
    if (beam.echo && (!nearest || beam.range_m < nearest->range_m)) nearest = &beam;
  }
  if (nearest) {
    canvas.put(nearest_row, 1,
               internal::format("nearest %.2f m (beam %d)  max %.1f m", nearest->range_m,
                                nearest->index, max_range),
               internal::distance_attr(nearest->range_m, stale));
  } else {
    canvas.put(nearest_row, 1, internal::format("no echo within %.1f m", max_range),
               stale ? Attr::Dim : Attr::Good);
  }
}

}  // namespace pmesh::dashboard
