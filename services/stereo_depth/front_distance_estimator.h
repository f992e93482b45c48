// FrontDistanceEstimator: the stereo output of the published method, the distance to the
// nearest obstacle in front of the robot. Of the matched contour points inside a region (an
// image ROI and a box in the robot frame, so the floor, the ceiling and what is beside the
// robot's path do not count), the largest disparity wins, but only when enough other points
// agree with it: one stray match cannot stop the robot.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

#include "services/stereo_depth/triangulator.h"
#include "services/stereo_depth/window_matcher.h"

namespace pmesh::stereo {

struct FrontRegion {
  // Image region of interest, as fractions of the width and height.
  double roi_left = 0.0, roi_right = 1.0, roi_top = 0.0, roi_bottom = 1.0;
  // Box in the robot frame (x forward, y left, z up), metres.
  double min_forward_m = 0.05, max_forward_m = 3.5;
  double half_width_m = 0.4;
  double min_height_m = 0.03, max_height_m = 2.0;
  // Outlier rejection: the chosen disparity needs at least min_cluster points within
  // max(cluster_tolerance_px, cluster_tolerance_rel * d) below it.
  int min_cluster = 12;
  double cluster_tolerance_px = 1.5;
  double cluster_tolerance_rel = 0.03;
  // Too near to measure: at least min_cluster points and this share of the region's contour
  // pixels must lie beyond the range (a few confident coarse matches beyond it happen by chance
  // on any frame; a real obstacle that near fills much of the view).
  double too_near_share = 0.05;
};

struct FrontDistance {
  bool obstacle = false;
  float distance_m =
      0;  // forward (robot x) distance of the nearest obstacle, median of its cluster
  float disparity_px = 0;  // median disparity of that cluster
  int cluster_size = 0;
  int candidates = 0;  // matched points inside the region
  // Too near to measure: at least min_cluster contour points of the region have their best
  // match at the largest disparity searched, so something is nearer than the range reaches.
  // Then obstacle is set too, distance_m is the nearest distance measurable (an upper bound)
  // and disparity_px the largest disparity searched.
  bool too_near = false;
  int beyond_range = 0;  // those points
};

class FrontDistanceEstimator {
 public:
  FrontDistanceEstimator(FrontRegion region, Triangulator triangulator);

  // `points`, when given, receives the robot-frame points inside the region, nearest first.
  FrontDistance estimate(const std::vector<Match>& matches, cv::Size image_size,
                         std::vector<cv::Point3f>* points = nullptr);

  // Marks `front` too near when enough of `beyond` (contour pixels whose match lies at or beyond
  // `max_disparity`, the range's limit) fall inside the region when placed at that disparity,
  // out of the frame's `contour` pixels in the image ROI.
  void check_too_near(const std::vector<cv::Point>& beyond, const std::vector<cv::Point>& contour,
                      float max_disparity, cv::Size image_size, FrontDistance& front) const;

  const Triangulator& triangulator() const { return triangulator_; }

 private:
  struct Candidate {
    float disparity;
    cv::Point3f robot;
  };
  FrontRegion region_;
  Triangulator triangulator_;
  void sort_nearest_first();
  bool in_roi(float x, float y, cv::Size image_size) const;
  bool in_box(const cv::Point3f& robot) const;

  std::vector<Candidate> candidates_;  // reused, like the rest
  std::vector<Candidate> sorted_;
  std::vector<uint64_t> keys_;
  std::vector<float> scratch_;
};

}  // namespace pmesh::stereo
