#include "services/stereo_depth/front_distance_estimator.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace pmesh::stereo {
namespace {

float median(std::vector<float>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

FrontDistanceEstimator::FrontDistanceEstimator(FrontRegion region, Triangulator triangulator)
    : region_(region), triangulator_(triangulator) {
  if (region_.roi_left < 0 || region_.roi_right > 1 || region_.roi_left >= region_.roi_right ||
      region_.roi_top < 0 || region_.roi_bottom > 1 || region_.roi_top >= region_.roi_bottom) {
    throw std::invalid_argument(
        "front region ROI must be fractions with left < right, top < bottom");
  }
  if (region_.min_cluster < 1) throw std::invalid_argument("front region min_cluster must be >= 1");
}

void FrontDistanceEstimator::sort_nearest_first() {
  // Largest disparity first, ties in arrival order. The disparities are positive, so their bit
  // patterns order like unsigned integers: one sort of 64-bit keys (inverted bits, index) and a
  // gather costs a third of sorting the 16-byte candidates with a float comparison.
  keys_.clear();
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    uint32_t bits = 0;
    std::memcpy(&bits, &candidates_[i].disparity, sizeof bits);
    keys_.push_back((static_cast<uint64_t>(~bits) << 32) | i);
  }
  std::sort(keys_.begin(), keys_.end());
  sorted_.clear();
  for (const uint64_t key : keys_)
    sorted_.push_back(candidates_[key & 0xffffffffu]);
  candidates_.swap(sorted_);
}

bool FrontDistanceEstimator::in_roi(float x, float y, cv::Size size) const {
  return x >= static_cast<float>(region_.roi_left * size.width) &&
         x < static_cast<float>(region_.roi_right * size.width) &&
         y >= static_cast<float>(region_.roi_top * size.height) &&
         y < static_cast<float>(region_.roi_bottom * size.height);
}

bool FrontDistanceEstimator::in_box(const cv::Point3f& p) const {
  return p.x >= region_.min_forward_m && p.x <= region_.max_forward_m &&
         std::abs(p.y) <= region_.half_width_m && p.z >= region_.min_height_m &&
         p.z <= region_.max_height_m;
}

void FrontDistanceEstimator::check_too_near(const std::vector<cv::Point>& pixels,
                                            const std::vector<cv::Point>& contour,
                                            float max_disparity, cv::Size image_size,
                                            FrontDistance& front) const {
  // Placed at the range's limit, a point is as far as it can be: a floor point beyond the limit
  // comes out below the floor (excluded), one of an obstacle inside the box.
  int count = 0;
  for (const cv::Point& p : pixels) {
    const float x = static_cast<float>(p.x), y = static_cast<float>(p.y);
    if (!in_roi(x, y, image_size)) continue;
    const cv::Point3f robot = triangulator_.robot_point(x, y, max_disparity);
    // Its forward distance is an upper bound: only the near end of the box applies.
    cv::Point3f at_box = robot;
    at_box.x = std::max(at_box.x, static_cast<float>(region_.min_forward_m));
    if (in_box(at_box)) ++count;
  }
  front.beyond_range = count;
  if (count < region_.min_cluster) return;
  int in_roi_count = 0;
  for (const cv::Point& p : contour)
    in_roi_count += in_roi(static_cast<float>(p.x), static_cast<float>(p.y), image_size) ? 1 : 0;
  if (count < region_.too_near_share * in_roi_count) return;
  front.too_near = true;
  front.obstacle = true;
  const cv::Point3f ahead =
      triangulator_.robot_point(0.5f * static_cast<float>(image_size.width - 1),
                                0.5f * static_cast<float>(image_size.height - 1), max_disparity);
  front.distance_m = ahead.x;
  front.disparity_px = max_disparity;
  front.cluster_size = count;
}

FrontDistance FrontDistanceEstimator::estimate(const std::vector<Match>& matches,
                                               cv::Size image_size,
                                               std::vector<cv::Point3f>* points) {
  const float x0 = static_cast<float>(region_.roi_left * image_size.width);
  const float x1 = static_cast<float>(region_.roi_right * image_size.width);
  const float y0 = static_cast<float>(region_.roi_top * image_size.height);
  const float y1 = static_cast<float>(region_.roi_bottom * image_size.height);
  candidates_.clear();
  for (const Match& m : matches) {
    if (m.disparity <= 0) continue;  // at infinity or behind: not an obstacle
    if (m.x < x0 || m.x >= x1 || m.y < y0 || m.y >= y1) continue;
    const cv::Point3f p =
        triangulator_.robot_point(static_cast<float>(m.x), static_cast<float>(m.y), m.disparity);
    if (p.x < region_.min_forward_m || p.x > region_.max_forward_m) continue;
    if (std::abs(p.y) > region_.half_width_m) continue;
    if (p.z < region_.min_height_m || p.z > region_.max_height_m) continue;
    candidates_.push_back({m.disparity, p});
  }
  sort_nearest_first();
  if (points != nullptr) {
    points->clear();
    for (const Candidate& c : candidates_)
      points->push_back(c.robot);
  }
  FrontDistance out;
  out.candidates = static_cast<int>(candidates_.size());
  // Sorted by disparity, nearest first: the first point with enough company below it wins.
  const std::size_t need = static_cast<std::size_t>(region_.min_cluster);
  std::size_t end = 0;
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    const float d = candidates_[i].disparity;
    const float tol = static_cast<float>(
        std::max(region_.cluster_tolerance_px, region_.cluster_tolerance_rel * d));
    end = std::max(end, i);
    while (end < candidates_.size() && candidates_[end].disparity >= d - tol)
      ++end;
    if (end - i < need) continue;
    scratch_.clear();
    for (std::size_t k = i; k < end; ++k)
      scratch_.push_back(candidates_[k].robot.x);
    out.distance_m = median(scratch_);
    scratch_.clear();
    for (std::size_t k = i; k < end; ++k)
      scratch_.push_back(candidates_[k].disparity);
    out.disparity_px = median(scratch_);
    out.cluster_size = static_cast<int>(end - i);
    out.obstacle = true;
    break;
  }
  return out;
}

}  // namespace pmesh::stereo
