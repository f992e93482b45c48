#include "services/fuzzy_controller/map_image.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace pmesh::fuzzy {
namespace {

using Rgb = std::array<unsigned char, 3>;

struct Box {
  int x0, y0, x1, y1;  // cell indices, inclusive
  bool empty() const { return x1 < x0 || y1 < y0; }
  void grow_to(int ix, int iy) {
    x0 = std::min(x0, ix), y0 = std::min(y0, iy), x1 = std::max(x1, ix), y1 = std::max(y1, iy);
  }
};

// Obstacle evidence darkens, free evidence lightens, from the unknown grey.
Rgb shade(float log_odds, float clamp) {
  const double t = std::clamp(static_cast<double>(log_odds) / clamp, -1.0, 1.0);
  const auto v = static_cast<unsigned char>(std::lround(160 - (t > 0 ? 160 * t : 95 * t)));
  return {v, v, v};
}

}  // namespace

std::string write_map_image(const MapImageContent& content, const std::string& path) {
  if (content.map == nullptr) return "no map to draw";
  const SonarMap& map = *content.map;
  const int n = map.size();
  Box box{n, n, -1, -1};
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix)
      if (map.log_odds(ix, iy) != 0.0f) box.grow_to(ix, iy);
  auto include = [&](double x, double y) {
    int ix, iy;
    if (map.cell_of(x, y, ix, iy)) box.grow_to(ix, iy);
  };
  const bool has_route = content.route != nullptr && content.route->found;
  if (has_route)
    for (const RoutePoint& p : content.route->points)
      include(p.x_m, p.y_m);
  if (content.pose) include(content.pose->x_m, content.pose->y_m);
  if (content.goal) include(content.goal->x_m, content.goal->y_m);
  if (box.empty()) return "nothing drawn yet";
  const int margin = static_cast<int>(std::ceil(content.margin_m / map.cell_m()));
  box = {std::max(0, box.x0 - margin), std::max(0, box.y0 - margin),
         std::min(n - 1, box.x1 + margin), std::min(n - 1, box.y1 + margin)};
  const int width = box.x1 - box.x0 + 1, height = box.y1 - box.y0 + 1;

  std::vector<Rgb> pixels(static_cast<size_t>(width) * height);
  // A cell's pixel: image rows go down, the map's y goes up.
  auto pixel = [&](int ix, int iy) -> Rgb& {
    return pixels[static_cast<size_t>(box.y1 - iy) * width + (ix - box.x0)];
  };
  const auto clamp = static_cast<float>(map.config().clamp);
  for (int iy = box.y0; iy <= box.y1; ++iy)
    for (int ix = box.x0; ix <= box.x1; ++ix)
      pixel(ix, iy) = map.occupied(ix, iy) ? Rgb{0, 0, 0} : shade(map.log_odds(ix, iy), clamp);
  auto mark = [&](double x, double y, Rgb c, int radius) {
    int cx, cy;
    if (!map.cell_of(x, y, cx, cy)) return;
    for (int iy = std::max(box.y0, cy - radius); iy <= std::min(box.y1, cy + radius); ++iy)
      for (int ix = std::max(box.x0, cx - radius); ix <= std::min(box.x1, cx + radius); ++ix)
        pixel(ix, iy) = c;
  };
  if (has_route)
    for (const RoutePoint& p : content.route->points)
      mark(p.x_m, p.y_m, {220, 30, 30}, 0);
  if (content.goal) mark(content.goal->x_m, content.goal->y_m, {20, 170, 40}, 1);
  if (content.pose) {
    mark(content.pose->x_m, content.pose->y_m, {30, 80, 230}, 1);
    // Its heading: a short line ahead of it.
    for (double s = 0.1; s <= 0.4; s += map.cell_m() / 2)
      mark(content.pose->x_m + s * std::cos(content.pose->theta_rad),
           content.pose->y_m + s * std::sin(content.pose->theta_rad), {30, 80, 230}, 0);
  }

  const std::string partial = path + ".partial";
  std::FILE* f = std::fopen(partial.c_str(), "wb");
  if (f == nullptr) return "cannot write " + partial + ": " + std::strerror(errno);
  std::fprintf(f, "P6\n# pioneer-mesh sonar map, %.2f m per pixel\n%d %d\n255\n", map.cell_m(),
               width, height);
  const size_t written = std::fwrite(pixels.data(), sizeof(Rgb), pixels.size(), f);
  const bool closed = std::fclose(f) == 0;
  if (written != pixels.size() || !closed) {
    std::remove(partial.c_str());
    return "cannot write " + partial;
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(partial.c_str());
    return "cannot rename " + partial + " to " + path + ": " + why;
  }
  return "";
}

}  // namespace pmesh::fuzzy
