// The pipeline end to end on synthetic pairs, and its answers to bad input.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "services/stereo_depth/stereo_pipeline.h"
#include "services/stereo_depth/synthetic_scene.h"

namespace pmesh::stereo {
namespace {

SyntheticPair box_pair() {
  SyntheticScene scene;
  scene.boxes.push_back({-0.3, 0.3, -0.2, 0.4, 1.4, {}});
  return render_scene(scene);
}

template <typename Fn>
std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(StereoPipeline, BadInputGivesClearErrors) {
  const SyntheticPair pair = box_pair();
  StereoPipeline pipeline(pair.calibration, PipelineOptions{});
  EXPECT_NE(error_of([&] { pipeline.process(cv::Mat(), pair.right); }).find("empty"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              pipeline.process(pair.left, pair.right.colRange(0, 600));
            }).find("differ in size"),
            std::string::npos);
  cv::Mat small_l, small_r;
  cv::resize(pair.left, small_l, {320, 240});
  cv::resize(pair.right, small_r, {320, 240});
  EXPECT_NE(
      error_of([&] { pipeline.process(small_l, small_r); }).find("does not match the calibration"),
      std::string::npos);
  cv::Mat wide_l(480, 640, CV_16UC1, cv::Scalar(0)), wide_r(480, 640, CV_16UC1, cv::Scalar(0));
  EXPECT_NE(error_of([&] { pipeline.process(wide_l, wide_r); }).find("unsupported type"),
            std::string::npos);
  // And it still works after all that.
  EXPECT_NO_THROW(pipeline.process(pair.left, pair.right));
}

TEST(StereoPipeline, BgrInputAndRealRectificationMaps) {
  SyntheticPair pair = box_pair();
  // A calibration that is not the identity (slightly rotated rectification) takes the remap path.
  StereoCalibration c = pair.calibration;
  cv::Rodrigues(cv::Vec3d(0, 0.002, 0), c.R1);
  c.R2 = c.R1.clone();
  StereoPipeline pipeline(c, PipelineOptions{});
  cv::Mat bl, br;
  cv::cvtColor(pair.left, bl, cv::COLOR_GRAY2BGR);
  cv::cvtColor(pair.right, br, cv::COLOR_GRAY2BGR);
  const StereoResult& r = pipeline.process(bl, br);
  EXPECT_EQ(r.left.type(), CV_8UC1);
  EXPECT_GT(r.contour_pixels.size(), 1000u);
  EXPECT_GT(r.matches.size(), 100u);
}

TEST(StereoPipeline, ContoursComeFromMorphologyAndCanny) {
  const SyntheticPair pair = box_pair();
  PipelineOptions o;
  o.contours.canny_low = 1000;  // nothing passes
  o.contours.canny_high = 2000;
  StereoPipeline none(pair.calibration, o);
  EXPECT_TRUE(none.process(pair.left, pair.right).contour_pixels.empty());
  StereoPipeline some(pair.calibration, PipelineOptions{});
  const StereoResult& r = some.process(pair.left, pair.right);
  EXPECT_GT(r.contour_pixels.size(), 1000u);
  EXPECT_EQ(r.stats.searched, r.contour_pixels.size());
  EXPECT_EQ(cv::countNonZero(r.edges) >= static_cast<int>(r.contour_pixels.size()), true);
}

}  // namespace
}  // namespace pmesh::stereo
