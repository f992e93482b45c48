#include "sim_ode/route_width.h"

#include "sim_ode/free_space_grid.h"

namespace pmesh::sim {

std::optional<RouteWidth> widest_route(const WorldSpec& spec, double cell_m, double max_width_m) {
  if (!spec.goal) return std::nullopt;
  const Point2D start{spec.start.x, spec.start.y};
  auto length_at = [&](double clearance) {
    return FreeSpaceGrid(spec, GridOptions{cell_m, clearance}).route_length(start, *spec.goal);
  };
  std::optional<double> best = length_at(0);
  if (!best) return std::nullopt;
  double lo = 0, hi = max_width_m / 2;  // a route at clearance lo; none known at hi
  if (auto wide = length_at(hi)) return RouteWidth{max_width_m, *wide};
  while (hi - lo > cell_m / 2) {
    const double mid = (lo + hi) / 2;
    if (auto l = length_at(mid)) {
      lo = mid;
      best = l;
    } else {
      hi = mid;
    }
  }
  return RouteWidth{2 * lo, *best};
}

}  // namespace pmesh::sim
