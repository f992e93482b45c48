#include "sim_ode/world_writer.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace pmesh::sim {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", v);
  std::string s = text;
  // Trim trailing zeros for readability ("1.500" -> "1.5", "2.000" -> "2"), keep "-0" out.
  while (!s.empty() && s.back() == '0')
    s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::string pt(double x, double y) {
  std::string s = "[";
  s += num(x);
  s += ", ";
  s += num(y);
  s += "]";
  return s;
}

}  // namespace

std::string world_to_yaml(const WorldSpec& spec, const std::string& comment) {
  std::ostringstream out;
  if (!comment.empty()) {
    std::istringstream lines(comment);
    std::string line;
    while (std::getline(lines, line))
      out << "# " << line << "\n";
  }
  out << "name: " << spec.name << "\n";
  if (!spec.kind.empty())
    out << "generated: {kind: " << spec.kind << ", seed: " << spec.seed << "}\n";
  out << "gravity: [" << num(spec.gravity[0]) << ", " << num(spec.gravity[1]) << ", "
      << num(spec.gravity[2]) << "]\n";
  out << "floor: {friction: " << num(spec.floor_friction) << "}\n";
  out << "start: {x: " << num(spec.start.x) << ", y: " << num(spec.start.y)
      << ", theta_deg: " << num(spec.start.theta * kRadToDeg) << "}\n";
  if (spec.goal) out << "goal: {x: " << num(spec.goal->x) << ", y: " << num(spec.goal->y) << "}\n";
  bool walls = false, boxes = false;
  for (const BoxSpec& b : spec.boxes) {
    if (!b.is_wall) continue;
    if (!walls) out << "walls:\n";
    walls = true;
    const double dx = std::cos(b.yaw) * b.size_x / 2, dy = std::sin(b.yaw) * b.size_x / 2;
    out << "  - {name: " << b.name << ", from: " << pt(b.x - dx, b.y - dy)
        << ", to: " << pt(b.x + dx, b.y + dy) << ", thickness: " << num(b.size_y)
        << ", height: " << num(b.height) << "}\n";
  }
  for (const BoxSpec& b : spec.boxes) {
    if (b.is_wall) continue;
    if (!boxes) out << "boxes:\n";
    boxes = true;
    out << "  - {name: " << b.name << ", center: " << pt(b.x, b.y) << ", size: [" << num(b.size_x)
        << ", " << num(b.size_y) << ", " << num(b.height)
        << "], yaw_deg: " << num(b.yaw * kRadToDeg) << "}\n";
  }
  if (!spec.cylinders.empty()) out << "cylinders:\n";
  for (const CylinderSpec& c : spec.cylinders) {
    out << "  - {name: " << c.name << ", center: " << pt(c.x, c.y) << ", radius: " << num(c.radius)
        << ", height: " << num(c.height) << "}\n";
  }
  if (!spec.movers.empty()) out << "movers:\n";
  for (const MoverSpec& m : spec.movers) {
    out << "  - {name: " << m.name << ", ";
    if (m.radius > 0)
      out << "radius: " << num(m.radius);
    else
      out << "size: " << pt(m.size_x, m.size_y) << ", yaw_deg: " << num(m.yaw * kRadToDeg);
    out << ", height: " << num(m.height) << ", speed: " << num(m.speed)
        << ", loop: " << (m.loop ? "true" : "false") << ", start_delay: " << num(m.start_delay_s)
        << ", path: [";
    for (size_t i = 0; i < m.path.size(); ++i)
      out << (i ? ", " : "") << pt(m.path[i].x, m.path[i].y);
    out << "]}\n";
  }
  if (!spec.doors.empty()) out << "doors:\n";
  for (const DoorSpec& d : spec.doors) {
    out << "  - {name: " << d.name << ", from: " << pt(d.a.x, d.a.y) << ", to: " << pt(d.b.x, d.b.y)
        << "}\n";
  }
  return out.str();
}

void write_world_file(const std::string& path, const WorldSpec& spec, const std::string& comment) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the world file");
  out << world_to_yaml(spec, comment);
  out.close();
  if (!out) throw std::runtime_error(path + ": error writing the world file");
}

}  // namespace pmesh::sim
