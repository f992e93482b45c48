#include "dashboard/widgets/robot_panel.h"

#include <cmath>
#include <numbers>

#include "dashboard/internal/format.h"

namespace pmesh::dashboard {
namespace {

double degrees(double rad) {
  return rad * 180.0 / std::numbers::pi;
}

Attr link_attr(LinkStatus link, bool stale) {
  if (stale) return Attr::Alarm;
  switch (link) {
    case LinkStatus::Connected:
      return Attr::Good;
    case LinkStatus::Connecting:
      return Attr::Notice;
    case LinkStatus::Reconnecting:
      return Attr::Warn;
    default:
      return Attr::Alarm;
  }
}

}  // namespace

std::string RobotPanel::title() const {
  return "Pose & link";
}

int RobotPanel::preferred_rows(const RobotView&, int) const {
  return 5;
}

void RobotPanel::draw(Canvas& canvas, const RobotView& view) const {
  const auto& st = view.state;
  const auto& tr = view.truth;
  if (!st && !tr) {
    internal::draw_header(canvas, title(), internal::kNoData, Attr::Dim);
    canvas.put(1, 0, "link  ? (no RobotState from the bridge)", Attr::Dim);
    return;
  }
  internal::draw_header(canvas, title(), st ? internal::stale_tag(st->fresh) : std::string(),
                        Attr::Alarm);
  if (st) {
    const Attr a = st->fresh.stale ? Attr::Dim : Attr::Normal;
    canvas.put(1, 0,
               internal::format("odom x %6.2f y %6.2f th %6.1f v %+.2f w %+.2f", st->x_m, st->y_m,
                                degrees(st->theta_rad), st->v_mps, st->omega_radps),
               a);
    canvas.put(2, 0, "link", Attr::Normal);
    const std::string link =
        st->fresh.stale ? std::string("LOST?") : std::string(internal::link_name(st->link));
    canvas.put(2, 5, link, link_attr(st->link, st->fresh.stale));
    canvas.put(2, 6 + static_cast<int>(link.size()),
               internal::format("sips %u bad %u recon %u", st->sips_received, st->bad_packets,
                                st->reconnects),
               a);
    canvas.put(
        3, 0,
        internal::format("bat %.1fV motors %s%s", st->battery_v, st->motors_enabled ? "on" : "off",
                         st->command_timeout ? "  CMD TIMEOUT" : ""),
        st->command_timeout && !st->fresh.stale ? Attr::Warn : a);
  } else {
    canvas.put(1, 0, "odom  -- (no RobotState)", Attr::Dim);
    canvas.put(2, 0, "link  ?", Attr::Dim);
  }
  if (tr) {
    const Attr a = tr->fresh.stale ? Attr::Dim : Attr::Normal;
    const std::string pose =
        internal::format("true x %6.2f y %6.2f th %6.1f", tr->x_m, tr->y_m, degrees(tr->theta_rad));
    canvas.put(4, 0, pose, a);
    const Attr clearance =
        tr->in_contact ? Attr::Alarm : internal::distance_attr(tr->clearance_m, tr->fresh.stale);
    canvas.put(4, static_cast<int>(pose.size()),
               internal::format(" clr %.2f hits %u", tr->clearance_m, tr->collision_count),
               clearance);
  }
}

}  // namespace pmesh::dashboard
