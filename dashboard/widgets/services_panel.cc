#include "dashboard/widgets/services_panel.h"

#include "dashboard/internal/format.h"

namespace pmesh::dashboard {
namespace {

// One service per row: name, alive/GONE, state, age of the last beat, message.
void draw_rows(Canvas& canvas, const std::vector<ServiceData>& services) {
  int row = 1;
  for (const ServiceData& s : services) {
    canvas.put(row, 0, s.service, s.alive ? Attr::Normal : Attr::Dim);
    canvas.put(row, 19, s.alive ? "alive" : "GONE", s.alive ? Attr::Good : Attr::Alarm);
    const Attr state_attr = s.state == ServiceState::Running    ? Attr::Normal
                            : s.state == ServiceState::Starting ? Attr::Notice
                                                                : Attr::Warn;
    canvas.put(row, 25, internal::state_name(s.state), s.alive ? state_attr : Attr::Dim);
    canvas.put(row, 34, internal::format("%4.1fs", s.fresh.age_s),
               s.fresh.stale ? Attr::Alarm : Attr::Dim);
    canvas.put(row, 40, s.message, Attr::Dim);
    ++row;
  }
}

// Short of rows: "name ok" entries wrapped across the rows there are; what does not fit is counted.
void draw_compact(Canvas& canvas, const std::vector<ServiceData>& services) {
  constexpr int kMoreWidth = 9;  // "+99 more"
  const int n = static_cast<int>(services.size());
  const int last_row = canvas.rows() - 1;
  int row = 1;
  int col = 0;
  for (int i = 0; i < n; ++i) {
    const ServiceData& s = services[static_cast<std::size_t>(i)];
    const std::string mark = s.alive ? "ok" : "GONE";
    const int width = static_cast<int>(s.service.size() + 1 + mark.size());
    const int need = width + (i < n - 1 ? kMoreWidth : 0);
    if (row == last_row && col + need > canvas.cols()) {
      canvas.put(row, col, internal::format("+%d more", n - i), Attr::Dim);
      return;
    }
    if (col > 0 && col + width > canvas.cols()) {
      ++row;
      col = 0;
    }
    canvas.put(row, col, s.service, s.alive ? Attr::Normal : Attr::Dim);
    canvas.put(row, col + static_cast<int>(s.service.size()) + 1, mark,
               s.alive ? Attr::Good : Attr::Alarm);
    col += width + 2;
  }
}

}  // namespace

std::string ServicesPanel::title() const {
  return "Services";
}

int ServicesPanel::preferred_rows(const RobotView& view, int) const {
  return 1 + std::max(1, static_cast<int>(view.services.size()));
}

void ServicesPanel::draw(Canvas& canvas, const RobotView& view) const {
  int alive = 0;
  for (const auto& s : view.services)
    alive += s.alive ? 1 : 0;
  internal::draw_header(
      canvas, title(),
      view.services.empty() ? std::string("none heard")
                            : internal::format("%d/%zu alive", alive, view.services.size()),
      alive == static_cast<int>(view.services.size()) ? Attr::Title : Attr::Alarm);
  if (view.services.empty()) {
    canvas.put(1, 0, "no heartbeats for this robot", Attr::Dim);
    return;
  }
  if (static_cast<int>(view.services.size()) <= canvas.rows() - 1) {
    draw_rows(canvas, view.services);
  } else {
    draw_compact(canvas, view.services);
  }
}

}  // namespace pmesh::dashboard
