#include "sim_ode/start_pose_check.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "sim_ode/truth_monitor.h"

namespace pmesh::sim {
namespace {

std::string at(const Pose2D& pose) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.2f, %.2f)", pose.x, pose.y);
  return text;
}

}  // namespace

std::string start_pose_problem(const WorldSpec& spec, const Pose2D& pose) {
  const TruthMonitor truth(spec);
  std::string nearest;
  if (truth.clearance_at(pose, &nearest) <= 0) {
    return "the robot's footprint at " + at(pose) + " overlaps obstacle '" + nearest + "'";
  }
  // The world's extent: everything standing in it, walls, boxes and cylinders.
  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x;
  double min_y = min_x, max_y = -min_x;
  auto extend = [&](double x, double y) {
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
    min_y = std::min(min_y, y);
    max_y = std::max(max_y, y);
  };
  bool walls = false;
  for (const BoxSpec& b : spec.boxes) {
    walls = walls || b.is_wall;
    const OrientedRect r{b.x, b.y, b.size_x / 2, b.size_y / 2, b.yaw};
    for (const Vec2& c : r.corners())
      extend(c.x, c.y);
  }
  for (const CylinderSpec& c : spec.cylinders) {
    extend(c.x - c.radius, c.y - c.radius);
    extend(c.x + c.radius, c.y + c.radius);
  }
  // An extent narrower than the robot encloses nothing (a lone wall ahead, seen across its
  // thickness): along such an axis there is no inside to be outside of.
  constexpr double kRobotLength = 0.626;  // with bumpers
  const bool bounded_x = max_x - min_x > kRobotLength, bounded_y = max_y - min_y > kRobotLength;
  const bool outside = (bounded_x && (pose.x < min_x || pose.x > max_x)) ||
                       (bounded_y && (pose.y < min_y || pose.y > max_y));
  if (walls && outside) {
    char box[128];
    std::snprintf(box, sizeof box, "x %.2f..%.2f m, y %.2f..%.2f m", min_x, max_x, min_y, max_y);
    return "the start " + at(pose) + " is outside the world (its walls and obstacles span " + box +
           ")";
  }
  return {};
}

}  // namespace pmesh::sim
