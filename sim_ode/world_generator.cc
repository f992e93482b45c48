#include "sim_ode/world_generator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

namespace pmesh::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kWallThickness = 0.1;
constexpr double kWallHeight = 0.8;

// SplitMix64: small, fast and fully specified, so a seed means the same world everywhere.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform(double a, double b) {
    return a + (b - a) * static_cast<double>(next() >> 11) * 0x1.0p-53;
  }
  int integer(int a, int b) {  // inclusive
    return a + static_cast<int>(next() % static_cast<uint64_t>(b - a + 1));
  }
  bool chance(double p) { return uniform(0, 1) < p; }

 private:
  uint64_t state_;
};

// Millimetres: what the world file keeps, so the spec checked is the spec written.
double mm(double v) {
  return std::round(v * 1000) / 1000;
}

class Builder {
 public:
  explicit Builder(WorldSpec& spec) : spec_(spec) {}

  void wall(Point2D a, Point2D b) {
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (length < 0.05) return;
    BoxSpec w;
    w.name = "wall" + std::to_string(walls_++);
    w.is_wall = true;
    w.x = mm((a.x + b.x) / 2);
    w.y = mm((a.y + b.y) / 2);
    w.size_x = mm(length);
    w.size_y = kWallThickness;
    w.height = kWallHeight;
    w.yaw = std::atan2(b.y - a.y, b.x - a.x);
    // Keep the yaw to what the file's two end points give back.
    const double dx = std::cos(w.yaw) * w.size_x / 2, dy = std::sin(w.yaw) * w.size_x / 2;
    w.yaw = std::atan2(mm(w.y + dy) - mm(w.y - dy), mm(w.x + dx) - mm(w.x - dx));
    spec_.boxes.push_back(w);
  }

  // A wall from a to b with openings, each (distance from a to the opening's centre, width);
  // every opening is recorded as a door.
  void wall_with_doors(Point2D a, Point2D b, std::vector<std::pair<double, double>> doors) {
    std::sort(doors.begin(), doors.end());
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    const double ux = (b.x - a.x) / length, uy = (b.y - a.y) / length;
    auto at = [&](double s) { return Point2D{a.x + ux * s, a.y + uy * s}; };
    double from = 0;
    for (const auto& [centre, width] : doors) {
      wall(at(from), at(centre - width / 2));
      const Point2D p = at(centre - width / 2), q = at(centre + width / 2);
      spec_.doors.push_back(
          {"door" + std::to_string(spec_.doors.size()), {mm(p.x), mm(p.y)}, {mm(q.x), mm(q.y)}});
      from = centre + width / 2;
    }
    wall(at(from), b);
  }

  // A closed rectangle of walls around [x0, x1] x [y0, y1] (inner faces on those lines).
  void enclosure(double x0, double y0, double x1, double y1) {
    const double h = kWallThickness / 2;
    wall({x0 - h, y0 - h}, {x1 + h, y0 - h});
    wall({x0 - h, y1 + h}, {x1 + h, y1 + h});
    wall({x0 - h, y0 - h}, {x0 - h, y1 + h});
    wall({x1 + h, y0 - h}, {x1 + h, y1 + h});
  }

  void box(double x, double y, double sx, double sy, double yaw, double height) {
    BoxSpec b;
    b.name = "box" + std::to_string(boxes_++);
    b.x = mm(x);
    b.y = mm(y);
    b.size_x = mm(sx);
    b.size_y = mm(sy);
    b.height = mm(height);
    b.yaw = std::round(yaw * 180 / kPi * 1000) / 1000 * kPi / 180;
    spec_.boxes.push_back(b);
  }

  void cylinder(double x, double y, double r, double height) {
    spec_.cylinders.push_back(
        {"cylinder" + std::to_string(spec_.cylinders.size()), mm(x), mm(y), mm(r), mm(height)});
  }

  void mover(MoverSpec m) {
    m.name = "mover" + std::to_string(spec_.movers.size());
    for (Point2D& p : m.path)
      p = {mm(p.x), mm(p.y)};
    m.speed = mm(m.speed);
    m.start_delay_s = mm(m.start_delay_s);
    m.radius = mm(m.radius);
    m.size_x = mm(m.size_x);
    m.size_y = mm(m.size_y);
    spec_.movers.push_back(m);
  }

  // Far enough (centre distance minus the obstacle's extent) from every point that must stay open.
  bool clear_of(double x, double y, double extent, const std::vector<Point2D>& keep_open,
                double margin) const {
    for (const Point2D& p : keep_open)
      if (std::hypot(x - p.x, y - p.y) - extent < margin) return false;
    return true;
  }

  // Does not touch the obstacles placed so far (bounding circles, with a gap).
  bool apart(double x, double y, double extent, double gap) const {
    for (const BoxSpec& b : spec_.boxes) {
      if (b.is_wall) continue;
      if (std::hypot(x - b.x, y - b.y) < extent + std::hypot(b.size_x, b.size_y) / 2 + gap)
        return false;
    }
    for (const CylinderSpec& c : spec_.cylinders)
      if (std::hypot(x - c.x, y - c.y) < extent + c.radius + gap) return false;
    return true;
  }

  // One random obstacle (box or cylinder) somewhere in [x0, x1] x [y0, y1], clear of keep_open;
  // false when none fit in a few tries.
  bool clutter(Rng& rng, double x0, double y0, double x1, double y1,
               const std::vector<Point2D>& keep_open, double* area) {
    for (int attempt = 0; attempt < 30; ++attempt) {
      const bool is_box = rng.chance(0.55);
      const double sx = rng.uniform(0.2, 1.0), sy = rng.uniform(0.2, 1.0);
      const double r = rng.uniform(0.1, 0.4);
      const double extent = is_box ? std::hypot(sx, sy) / 2 : r;
      const double x = rng.uniform(x0, x1), y = rng.uniform(y0, y1);
      const double yaw = rng.uniform(0, kPi);
      const double height = rng.uniform(0.4, 1.0);
      if (!clear_of(x, y, extent, keep_open, 0.9) || !apart(x, y, extent, 0.1)) continue;
      if (is_box) {
        box(x, y, sx, sy, yaw, height);
        if (area) *area += sx * sy;
      } else {
        cylinder(x, y, r, height);
        if (area) *area += kPi * r * r;
      }
      return true;
    }
    return false;
  }

 private:
  WorldSpec& spec_;
  int walls_ = 0, boxes_ = 0;
};

void corridor(Rng& rng, WorldSpec& spec, const GeneratorOptions& options) {
  Builder b(spec);
  const double length = mm(rng.uniform(10, 16)), width = mm(rng.uniform(1.6, 3.0));
  const double half = width / 2;
  b.enclosure(0, -half, length, half);
  spec.start = {0.7, 0, 0};
  spec.goal = Point2D{mm(length - 0.7), 0};
  int side = rng.chance(0.5) ? 1 : -1;
  for (double x = rng.uniform(2.2, 3.2); x < length - 1.8; x += rng.uniform(1.6, 2.8)) {
    // The way past stays at least 0.85 m wide on the open side.
    const double room = width - 0.85;
    if (room < 0.25) break;
    if (rng.chance(0.6)) {
      const double depth = rng.uniform(0.25, std::min(0.9, room));
      const double along = rng.uniform(0.3, 0.8);
      const double yaw = rng.uniform(-15, 15) * kPi / 180;
      b.box(x, side * (half - depth / 2), along, depth, yaw, rng.uniform(0.5, 1.0));
    } else {
      const double r = rng.uniform(0.12, std::min(0.35, room / 2));
      const double off = rng.uniform(0, std::max(0.0, std::min(0.25, room - 2 * r)));
      b.cylinder(x, side * (half - r - off), r, rng.uniform(0.5, 1.0));
    }
    if (!rng.chance(0.25)) side = -side;
  }
  if (!options.movers) return;
  if (rng.chance(0.5)) {  // a person walking across the corridor, back and forth
    MoverSpec m;
    m.radius = 0.25;
    m.height = 1.7;
    m.speed = 0.5;
    const double x = rng.uniform(4, length - 3);
    m.path = {{x, -half + 0.3}, {x, half - 0.3}};
    if (rng.chance(0.5)) std::swap(m.path[0], m.path[1]);
    m.start_delay_s = rng.uniform(0, 10);
    b.mover(m);
  } else if (rng.chance(0.5)) {  // a trolley pushed along it, towards the robot and back
    MoverSpec m;
    m.size_x = 0.6;
    m.size_y = 0.5;
    m.height = 1.0;
    m.speed = 0.3;
    const double y = (rng.chance(0.5) ? 1 : -1) * (half - 0.4);
    m.path = {{length - 1.2, y}, {2.5, y}};
    m.start_delay_s = rng.uniform(0, 10);
    b.mover(m);
  }
}

void room(Rng& rng, WorldSpec& spec) {
  Builder b(spec);
  const double wx = mm(rng.uniform(6, 10)), wy = mm(rng.uniform(6, 10));
  b.enclosure(0, 0, wx, wy);
  spec.start = {0.8, 0.8, kPi / 4};
  spec.goal = Point2D{mm(wx - 0.8), mm(wy - 0.8)};
  const double density = rng.uniform(0.04, 0.10);
  const std::vector<Point2D> keep{{spec.start.x, spec.start.y}, *spec.goal};
  double area = 0;
  while (area < density * wx * wy)
    if (!b.clutter(rng, 0.3, 0.3, wx - 0.3, wy - 0.3, keep, &area)) break;
}

void doorways(Rng& rng, WorldSpec& spec) {
  Builder b(spec);
  const int rooms = rng.integer(2, 4);
  const double h = mm(rng.uniform(3, 5));
  std::vector<double> x{0};
  for (int i = 0; i < rooms; ++i)
    x.push_back(mm(x.back() + rng.uniform(3, 5)));
  b.enclosure(0, 0, x.back(), h);
  spec.start = {0.8, mm(h / 2), 0};
  spec.goal = Point2D{mm(x.back() - 0.8), mm(rng.uniform(0.8, h - 0.8))};
  std::vector<Point2D> keep{{spec.start.x, spec.start.y}, *spec.goal};
  for (int i = 1; i < rooms; ++i) {
    const double w = mm(rng.uniform(0.7, 1.2));
    const double c = mm(rng.uniform(w / 2 + 0.3, h - w / 2 - 0.3));
    b.wall_with_doors({x[i], -kWallThickness / 2}, {x[i], h + kWallThickness / 2},
                      {{c + kWallThickness / 2, w}});
    keep.push_back({x[i], c});
  }
  for (int i = 0; i < rooms; ++i) {
    const int n = rng.integer(0, 2);
    for (int k = 0; k < n; ++k)
      b.clutter(rng, x[i] + 0.4, 0.4, x[i + 1] - 0.4, h - 0.4, keep, nullptr);
  }
}

void office(Rng& rng, WorldSpec& spec, const GeneratorOptions& options) {
  Builder b(spec);
  const double length = mm(rng.uniform(12, 18)), wc = mm(rng.uniform(1.8, 2.4));
  const double depth = mm(rng.uniform(3, 4));
  const double half = wc / 2, t = kWallThickness, ht = t / 2;
  spec.start = {0.7, 0, 0};
  std::vector<Point2D> keep{{spec.start.x, spec.start.y}};
  struct Room {
    double x0, x1, y0, y1;
  };
  std::vector<Room> far_rooms;
  for (int side : {1, -1}) {
    std::vector<double> x{0};
    while (length - x.back() > 3.0)
      x.push_back(mm(std::min(length, x.back() + rng.uniform(3, 5))));
    if (length - x.back() > 0.01) x.back() = length;
    std::vector<std::pair<double, double>> doors;
    for (size_t i = 0; i + 1 < x.size(); ++i) {
      const double w = mm(rng.uniform(0.8, 1.1));
      const double c = mm(rng.uniform(x[i] + w / 2 + 0.3, x[i + 1] - w / 2 - 0.3));
      doors.push_back({c + ht, w});
      keep.push_back({c, side * half});
      keep.push_back({c, side * (half + 0.7)});
      const Room r{x[i], x[i + 1], side > 0 ? half + t : -half - t - depth,
                   side > 0 ? half + t + depth : -half - t};
      if (x[i + 1] > length * 0.6) far_rooms.push_back(r);
      if (i > 0) b.wall({x[i], side * (half + t)}, {x[i], side * (half + t + depth)});
    }
    // The corridor's wall on this side, with a door into each room, and the rooms' back wall.
    b.wall_with_doors({-ht, side * (half + ht)}, {length + ht, side * (half + ht)}, doors);
    b.wall({-ht, side * (half + t + depth + ht)}, {length + ht, side * (half + t + depth + ht)});
  }
  const double outer = half + t + depth + t;
  b.wall({-ht, -outer}, {-ht, outer});
  b.wall({length + ht, -outer}, {length + ht, outer});
  const Room goal_room = far_rooms[static_cast<size_t>(rng.integer(0, int(far_rooms.size()) - 1))];
  spec.goal = Point2D{mm((goal_room.x0 + goal_room.x1) / 2), mm((goal_room.y0 + goal_room.y1) / 2)};
  keep.push_back(*spec.goal);
  const int clutter = rng.integer(2, 6);
  for (int k = 0; k < clutter; ++k) {
    const Room& r = far_rooms[static_cast<size_t>(rng.integer(0, int(far_rooms.size()) - 1))];
    b.clutter(rng, r.x0 + 0.4, r.y0 + 0.4, r.x1 - 0.4, r.y1 - 0.4, keep, nullptr);
  }
  if (options.movers && rng.chance(0.5)) {  // a person walking along the corridor
    MoverSpec m;
    m.radius = 0.25;
    m.height = 1.7;
    m.speed = 0.5;
    const double y = rng.uniform(-0.3, 0.3) * (wc - 1.0);
    m.path = {{length - 1.0, y}, {3.0, y}};
    m.start_delay_s = rng.uniform(0, 10);
    b.mover(m);
  }
}

}  // namespace

const char* to_string(WorldKind kind) {
  switch (kind) {
    case WorldKind::Corridor:
      return "corridor";
    case WorldKind::Room:
      return "room";
    case WorldKind::Doorways:
      return "doorways";
    case WorldKind::Office:
      return "office";
  }
  return "?";
}

std::optional<WorldKind> parse_world_kind(const std::string& text) {
  for (WorldKind k : {WorldKind::Corridor, WorldKind::Room, WorldKind::Doorways, WorldKind::Office})
    if (text == to_string(k)) return k;
  return std::nullopt;
}

GeneratedWorld generate_world(WorldKind kind, uint64_t seed, const GeneratorOptions& options) {
  const WorldValidity validity(options.grid);
  std::string last_problem;
  for (int draw = 0; draw < options.max_draws; ++draw) {
    // Each draw its own stream, from the kind, the seed and the draw number.
    Rng rng(seed * 0x100000001b3ULL + static_cast<uint64_t>(kind) * 0x9e37ULL +
            static_cast<uint64_t>(draw) * 0x632be59bd9b4e019ULL);
    WorldSpec spec;
    spec.kind = to_string(kind);
    spec.seed = seed;
    spec.name = spec.kind + "_" + std::to_string(seed);
    switch (kind) {
      case WorldKind::Corridor:
        corridor(rng, spec, options);
        break;
      case WorldKind::Room:
        room(rng, spec);
        break;
      case WorldKind::Doorways:
        doorways(rng, spec);
        break;
      case WorldKind::Office:
        office(rng, spec, options);
        break;
    }
    const Validity v = validity.check(spec);
    if (v.ok) return {spec, draw + 1, v.route_length_m};
    last_problem = v.problem;
  }
  throw std::runtime_error(std::string("no valid ") + to_string(kind) + " world for seed " +
                           std::to_string(seed) + " in " + std::to_string(options.max_draws) +
                           " draws (last: " + last_problem + ")");
}

}  // namespace pmesh::sim
