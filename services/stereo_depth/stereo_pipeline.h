// StereoPipeline: the whole published method for one raw stereo pair, as a plain library:
// rectify (precomputed maps), gray, morphology, Canny, contour pixels, window matching along
// rows, triangulation and the front distance. No DDS here; the service is a thin shell around it.
#pragma once

#include <opencv2/core.hpp>

#include <cstddef>
#include <vector>

#include "services/stereo_depth/contour_extractor.h"
#include "services/stereo_depth/front_distance_estimator.h"
#include "services/stereo_depth/rectifier.h"
#include "services/stereo_depth/stereo_calibration.h"
#include "services/stereo_depth/triangulator.h"
#include "services/stereo_depth/window_matcher.h"

namespace pmesh::stereo {

struct PipelineOptions {
  ContourOptions contours;
  MatcherOptions matcher;
  FrontRegion front;
  CameraMount mount;
  // > 0: the disparity range follows from the rig: the largest disparity searched is
  // f B / nearest_m (rounded up), the disparity of the nearest distance that matters (the
  // camera's blind zone), instead of matcher.max_disparity. Anything nearer is reported as too
  // near to measure (FrontDistance::too_near), never as a distance.
  double nearest_m = 0;
  // Run one made-up frame through every stage at construction (see StereoPipeline::warm_up).
  bool warm_up = true;
};

// The largest disparity of a rig for a nearest distance: ceil(f B / nearest_m), at least
// min_disparity + 1 and at most half the image width. Throws std::invalid_argument for a
// nearest distance that is not positive.
int max_disparity_for(const StereoCalibration& calibration, double nearest_m, int min_disparity);

// Seconds spent in each stage of the last frame.
struct StageTimes {
  double rectify = 0;
  double contours = 0;
  double match = 0;  // including the per-frame preparation of the matcher
  double depth = 0;
  double total = 0;
};

struct StereoResult {
  cv::Mat left, right;  // rectified gray
  cv::Mat morphology;   // left, after the opening and closings
  cv::Mat edges;        // left contours (Canny)
  std::vector<cv::Point> contour_pixels;
  std::vector<Match> matches;
  MatchStats stats;
  std::vector<cv::Point3f> region_points;  // robot frame, inside the front region, nearest first
  FrontDistance front;
  StageTimes times;
};

class StereoPipeline {
 public:
  // Throws std::invalid_argument for inconsistent options.
  StereoPipeline(const StereoCalibration& calibration, PipelineOptions options);

  // Runs one frame of the calibration's size through every stage, so that allocations and
  // OpenCV's lazy initialisation happen now and not on the first real frame. Done by the
  // constructor when options.warm_up is set; counted in warm_ups().
  void warm_up();
  int warm_ups() const { return warm_ups_; }

  // Processes one raw pair (CV_8UC1 or CV_8UC3 BGR, the calibration's size). Throws
  // std::invalid_argument naming the problem for bad input. The result lives until the next call.
  const StereoResult& process(const cv::Mat& left, const cv::Mat& right);

  const StereoCalibration& calibration() const { return calibration_; }
  // The options in use (matcher.max_disparity as derived from nearest_m, when that is set).
  const PipelineOptions& options() const { return options_; }

 private:
  StereoCalibration calibration_;
  PipelineOptions options_;
  Rectifier rectifier_;
  ContourExtractor contours_;
  WindowMatcher matcher_;
  FrontDistanceEstimator front_;
  StereoResult result_;
  int warm_ups_ = 0;
};

}  // namespace pmesh::stereo
