#include "sim_ode/trajectory_plotter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "sim_ode/geometry2d.h"
#include "sim_ode/mover_path.h"
#include "sim_ode/world_footprint.h"

namespace pmesh::sim {
namespace {

struct Frame {
  double min_x, max_y, ppm;
  cv::Point px(double x, double y) const {
    return {static_cast<int>(std::lround((x - min_x) * ppm)),
            static_cast<int>(std::lround((max_y - y) * ppm))};
  }
};

const cv::Scalar kWall(60, 60, 60), kBox(150, 150, 150), kTrue(200, 90, 20), kOdom(0, 140, 255),
    kCollision(0, 0, 220), kStart(40, 160, 40), kText(30, 30, 30), kGrid(235, 235, 235),
    kMover(180, 60, 170), kGoal(0, 180, 0), kDoor(0, 200, 220);

void draw_polygon(cv::Mat& img, const Frame& f, const std::array<Vec2, 4>& corners,
                  const cv::Scalar& color) {
  std::vector<cv::Point> pts;
  for (const Vec2& c : corners)
    pts.push_back(f.px(c.x, c.y));
  cv::fillConvexPoly(img, pts, color, cv::LINE_AA);
}

void draw_path(cv::Mat& img, const Frame& f, const std::vector<TrajectorySample>& samples,
               bool truth, const cv::Scalar& color, int thickness) {
  std::vector<cv::Point> pts;
  for (const auto& s : samples) {
    const Pose2D& p = truth ? s.truth : s.odometry;
    pts.push_back(f.px(p.x, p.y));
  }
  if (pts.size() >= 2) cv::polylines(img, pts, false, color, thickness, cv::LINE_AA);
}

}  // namespace

void write_trajectory_png(const std::string& path, const WorldSpec& world,
                          const std::vector<TrajectorySample>& samples,
                          const std::vector<CollisionEvent>& collisions,
                          const PlotOptions& options) {
  const WorldFootprint footprint = world_footprint(world);
  const std::vector<OrientedRect>& rects = footprint.boxes;
  Bounds2D bounds = footprint.bounds;
  auto grow = [&](double x, double y) { bounds.grow(x, y); };
  for (const auto& s : samples) {
    grow(s.truth.x, s.truth.y);
    grow(s.odometry.x, s.odometry.y);
  }
  grow(world.start.x, world.start.y);
  if (world.goal) grow(world.goal->x, world.goal->y);
  for (const MoverSpec& m : world.movers)
    for (const Point2D& p : m.path)
      grow(p.x, p.y);
  double min_x = bounds.min_x, min_y = bounds.min_y, max_x = bounds.max_x, max_y = bounds.max_y;
  min_x -= options.margin_m;
  min_y -= options.margin_m;
  max_x += options.margin_m;
  max_y += options.margin_m + 0.6;  // room for the legend
  const double extent = std::max(max_x - min_x, max_y - min_y);
  const double ppm = std::min(options.pixels_per_metre, options.max_size_px / extent);
  const Frame f{min_x, max_y, ppm};
  const int width = static_cast<int>(std::ceil((max_x - min_x) * ppm));
  const int height = static_cast<int>(std::ceil((max_y - min_y) * ppm));
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));

  // A one-metre grid under everything.
  for (double x = std::ceil(min_x); x <= max_x; x += 1.0)
    cv::line(img, f.px(x, min_y), f.px(x, max_y), kGrid, 1);
  for (double y = std::ceil(min_y); y <= max_y; y += 1.0)
    cv::line(img, f.px(min_x, y), f.px(max_x, y), kGrid, 1);

  for (size_t i = 0; i < world.boxes.size(); ++i) {
    draw_polygon(img, f, rects[i].corners(), world.boxes[i].is_wall ? kWall : kBox);
  }
  for (const CylinderSpec& c : world.cylinders) {
    cv::circle(img, f.px(c.x, c.y), std::max(1, static_cast<int>(c.radius * ppm)), kBox, cv::FILLED,
               cv::LINE_AA);
  }
  for (const DoorSpec& d : world.doors)
    cv::line(img, f.px(d.a.x, d.a.y), f.px(d.b.x, d.b.y), kDoor, 2, cv::LINE_AA);
  // Moving obstacles: the path (thin) and the footprint where each was at the end of the run.
  const double end_time = samples.empty() ? 0 : samples.back().time_s;
  for (const MoverSpec& m : world.movers) {
    std::vector<cv::Point> pts;
    for (const Point2D& p : m.path)
      pts.push_back(f.px(p.x, p.y));
    if (m.loop) pts.push_back(pts.front());
    cv::polylines(img, pts, false, kMover, 1, cv::LINE_AA);
    const MoverState at = MoverPath(m).at(end_time);
    if (m.radius > 0) {
      cv::circle(img, f.px(at.x, at.y), std::max(1, static_cast<int>(m.radius * ppm)), kMover,
                 cv::FILLED, cv::LINE_AA);
    } else {
      draw_polygon(img, f, OrientedRect{at.x, at.y, m.size_x / 2, m.size_y / 2, m.yaw}.corners(),
                   kMover);
    }
  }
  if (world.goal) {
    const cv::Point g = f.px(world.goal->x, world.goal->y);
    cv::circle(img, g, std::max(2, static_cast<int>(0.3 * ppm)), kGoal, 2, cv::LINE_AA);
    cv::drawMarker(img, g, kGoal, cv::MARKER_CROSS, 10, 2);
  }
  draw_path(img, f, samples, false, kOdom, 1);
  draw_path(img, f, samples, true, kTrue, 2);

  const Pose2D start = samples.empty() ? world.start : samples.front().truth;
  cv::circle(img, f.px(start.x, start.y), 6, kStart, 2, cv::LINE_AA);
  if (!samples.empty()) {
    const Pose2D& end = samples.back().truth;
    const OrientedRect body{end.x, end.y, 0.254, 0.2485, end.theta};
    const auto corners = body.corners();
    for (int i = 0; i < 4; ++i) {
      cv::line(img, f.px(corners[i].x, corners[i].y),
               f.px(corners[(i + 1) % 4].x, corners[(i + 1) % 4].y), kTrue, 1, cv::LINE_AA);
    }
    cv::line(img, f.px(end.x, end.y),
             f.px(end.x + 0.3 * std::cos(end.theta), end.y + 0.3 * std::sin(end.theta)), kTrue, 1,
             cv::LINE_AA);
  }
  for (const CollisionEvent& c : collisions) {
    const cv::Point p = f.px(c.x, c.y);
    cv::line(img, p + cv::Point(-6, -6), p + cv::Point(6, 6), kCollision, 2, cv::LINE_AA);
    cv::line(img, p + cv::Point(-6, 6), p + cv::Point(6, -6), kCollision, 2, cv::LINE_AA);
  }

  // Legend and a one-metre scale bar along the top.
  const double font = 0.45;
  int x0 = 10, y0 = 18;
  auto legend = [&](const cv::Scalar& color, const std::string& text) {
    cv::line(img, {x0, y0 - 4}, {x0 + 22, y0 - 4}, color, 2, cv::LINE_AA);
    cv::putText(img, text, {x0 + 28, y0}, cv::FONT_HERSHEY_SIMPLEX, font, kText, 1, cv::LINE_AA);
    x0 += 40 + static_cast<int>(text.size()) * 8;
  };
  legend(kTrue, "true path");
  legend(kOdom, "odometry");
  legend(kCollision, "collision (" + std::to_string(collisions.size()) + ")");
  if (!world.movers.empty()) legend(kMover, "moving obstacle");
  if (world.goal) legend(kGoal, "goal (0.3 m)");
  const int bar = static_cast<int>(std::lround(ppm));
  const int bx = 10, by = 38;
  cv::line(img, {bx, by}, {bx + bar, by}, kText, 2);
  cv::line(img, {bx, by - 4}, {bx, by + 4}, kText, 2);
  cv::line(img, {bx + bar, by - 4}, {bx + bar, by + 4}, kText, 2);
  cv::putText(img, "1 m", {bx + bar + 6, by + 5}, cv::FONT_HERSHEY_SIMPLEX, font, kText, 1,
              cv::LINE_AA);
  cv::putText(img, world.name, {bx + bar + 50, by + 5}, cv::FONT_HERSHEY_SIMPLEX, font, kText, 1,
              cv::LINE_AA);

  bool ok = false;
  try {
    ok = cv::imwrite(path, img);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write trajectory picture " + path + ": " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write trajectory picture " + path);
}

}  // namespace pmesh::sim
