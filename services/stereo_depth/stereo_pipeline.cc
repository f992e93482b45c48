#include "services/stereo_depth/stereo_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace pmesh::stereo {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point& t) {
  const auto now = Clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

PipelineOptions with_range(PipelineOptions o, const StereoCalibration& c) {
  if (o.nearest_m > 0) {
    o.matcher.max_disparity = max_disparity_for(c, o.nearest_m, o.matcher.min_disparity);
    // Look beyond the range at the coarse level, to tell "too near" from "nothing".
    o.matcher.probe_beyond = o.matcher.coarse_to_fine;
  }
  return o;
}

ContourOptions with_margin(ContourOptions c, const MatcherOptions& m) {
  c.margin = std::max(c.margin, m.window / 2);
  return c;
}

}  // namespace

int max_disparity_for(const StereoCalibration& c, double nearest_m, int min_disparity) {
  if (!(nearest_m > 0)) throw std::invalid_argument("nearest distance must be positive");
  const double d = std::ceil(c.focal_px() * c.baseline_m() / nearest_m - 1e-9);
  const int widest = std::max(min_disparity + 1, c.image_size.width / 2);
  return static_cast<int>(std::clamp<double>(d, min_disparity + 1, widest));
}

StereoPipeline::StereoPipeline(const StereoCalibration& calibration, PipelineOptions options)
    : calibration_(calibration),
      options_(with_range(options, calibration)),
      rectifier_(calibration_),
      contours_(with_margin(options_.contours, options_.matcher)),
      matcher_(options_.matcher),
      front_(options_.front, Triangulator(calibration_.Q, options_.mount)) {
  if (options_.warm_up) warm_up();
}

void StereoPipeline::warm_up() {
  // A textured pair with contours (a brighter square), so every stage really runs: the remap,
  // morphology, edges, the matcher's buffers and caches at full and half resolution, the
  // triangulation. Its result is thrown away.
  const cv::Size size = calibration_.image_size;
  if (size.width < 32 || size.height < 32) return;
  cv::Mat left(size, CV_8UC1), right;
  cv::randu(left, 0, 160);
  left(cv::Rect(size.width / 4, size.height / 4, size.width / 2, size.height / 2)) += 80;
  const int shift = std::min(8, size.width / 8);
  right = cv::Mat::zeros(size, CV_8UC1);
  left.colRange(shift, size.width).copyTo(right.colRange(0, size.width - shift));
  process(left, right);
  ++warm_ups_;
}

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
  front_.check_too_near(matcher_.at_range_limit(), r.contour_pixels,
                        static_cast<float>(options_.matcher.max_disparity), r.left.size(), r.front);
  r.times.depth = seconds_since(t);
  r.times.total = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

}  // namespace pmesh::stereo
