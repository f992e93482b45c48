#include "services/stereo_depth/stereo_pipeline.h"

#include <algorithm>
#include <chrono>

namespace pmesh::stereo {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point& t) {
  const auto now = Clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

ContourOptions with_margin(ContourOptions c, const MatcherOptions& m) {
  c.margin = std::max(c.margin, m.window / 2);
  return c;
}

}  // namespace

StereoPipeline::StereoPipeline(const StereoCalibration& calibration, PipelineOptions options)
    : calibration_(calibration),
      options_(options),
      rectifier_(calibration_),
      contours_(with_margin(options.contours, options.matcher)),
      matcher_(options.matcher),
      front_(options.front, Triangulator(calibration_.Q, options.mount)) {}

const StereoResult& StereoPipeline::process(const cv::Mat& left, const cv::Mat& right) {
  StereoResult& r = result_;
  auto start = Clock::now();
  auto t = start;
  rectifier_.rectify(left, right, r.left, r.right);
  r.times.rectify = seconds_since(t);
  contours_.extract(r.left, r.morphology, r.edges, r.contour_pixels);
  r.times.contours = seconds_since(t);
  matcher_.set_images(r.left, r.right);
  matcher_.match(r.contour_pixels, r.matches, &r.stats);
  r.times.match = seconds_since(t);
  r.front = front_.estimate(r.matches, r.left.size(), &r.region_points);
  r.times.depth = seconds_since(t);
  r.times.total = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

}  // namespace pmesh::stereo
