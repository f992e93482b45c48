#include "sim_ode/mover_path.h"

#include <algorithm>
#include <cmath>

namespace pmesh::sim {

MoverPath::MoverPath(const MoverSpec& spec) : spec_(spec) {
  if (spec_.loop && spec_.path.size() >= 2) spec_.path.push_back(spec_.path.front());
  for (size_t i = 1; i < spec_.path.size(); ++i)
    length_ +=
        std::hypot(spec_.path[i].x - spec_.path[i - 1].x, spec_.path[i].y - spec_.path[i - 1].y);
}

MoverState MoverPath::along(double s, double direction) const {
  for (size_t i = 1; i < spec_.path.size(); ++i) {
    const Point2D& a = spec_.path[i - 1];
    const Point2D& b = spec_.path[i];
    const double seg = std::hypot(b.x - a.x, b.y - a.y);
    if (s <= seg || i + 1 == spec_.path.size()) {
      const double f = seg > 0 ? std::min(1.0, s / seg) : 0;
      MoverState m{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), 0, 0};
      if (seg > 0) {
        m.vx = direction * spec_.speed * (b.x - a.x) / seg;
        m.vy = direction * spec_.speed * (b.y - a.y) / seg;
      }
      return m;
    }
    s -= seg;
  }
  const Point2D& p = spec_.path.front();
  return {p.x, p.y, 0, 0};
}

MoverState MoverPath::at(double time_s) const {
  const double t = time_s - spec_.start_delay_s;
  if (spec_.path.empty()) return {};
  if (t <= 0 || length_ <= 0 || spec_.speed <= 0) {
    MoverState m = along(0, 1);
    m.vx = m.vy = 0;
    return m;
  }
  const double travelled = t * spec_.speed;
  if (spec_.loop) return along(std::fmod(travelled, length_), 1);
  const double phase = std::fmod(travelled, 2 * length_);
  return phase <= length_ ? along(phase, 1) : along(2 * length_ - phase, -1);
}

}  // namespace pmesh::sim
