// StereoFrame samples to images and pipeline results to StereoObstacle samples (no DDS).
#include <gtest/gtest.h>

#include <vector>

#include "services/stereo_depth/stereo_depth_service.h"
#include "services/stereo_depth/synthetic_scene.h"

namespace pmesh::stereo {
namespace {

struct Frame {
  std::vector<uint8_t> left, right;
  pmesh_StereoFrame sample{};
};

Frame make_frame(uint32_t width, uint32_t height, uint32_t step, pmesh_PixelEncoding encoding) {
  Frame f;
  f.left.assign(static_cast<std::size_t>(step) * height, 7);
  f.right.assign(static_cast<std::size_t>(step) * height, 9);
  f.sample.width = width;
  f.sample.height = height;
  f.sample.step = step;
  f.sample.encoding = encoding;
  borrow_into(f.sample.left, std::span(f.left));
  borrow_into(f.sample.right, std::span(f.right));
  return f;
}

std::string error_of(const Frame& f) {
  cv::Mat l, r;
  try {
    decode_stereo_frame(f.sample, l, r);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(StereoFrameCodec, DecodesPaddedRows) {
  Frame f = make_frame(10, 4, 16, pmesh_MONO8);
  f.left[16 + 3] = 200;
  cv::Mat l, r;
  decode_stereo_frame(f.sample, l, r);
  EXPECT_EQ(l.size(), cv::Size(10, 4));
  EXPECT_EQ(l.at<uchar>(1, 3), 200);
  EXPECT_EQ(r.at<uchar>(3, 9), 9);
  Frame bgr = make_frame(10, 4, 30, pmesh_BGR8);
  decode_stereo_frame(bgr.sample, l, r);
  EXPECT_EQ(l.type(), CV_8UC3);
}

TEST(StereoFrameCodec, BadFramesAreClearErrors) {
  EXPECT_NE(error_of(make_frame(0, 0, 0, pmesh_MONO8)).find("empty"), std::string::npos);
  EXPECT_NE(error_of(make_frame(10, 4, 20, pmesh_BGR8)).find("step"), std::string::npos);
  Frame short_data = make_frame(10, 4, 10, pmesh_MONO8);
  short_data.sample.right._length = 30;
  EXPECT_NE(error_of(short_data).find("do not match"), std::string::npos);
  Frame huge = make_frame(10, 4, 10, pmesh_MONO8);
  huge.sample.width = 1u << 20;
  EXPECT_NE(error_of(huge).find("implausibly large"), std::string::npos);
  Frame bad_encoding = make_frame(10, 4, 10, pmesh_MONO8);
  bad_encoding.sample.encoding = static_cast<pmesh_PixelEncoding>(7);
  EXPECT_NE(error_of(bad_encoding).find("encoding"), std::string::npos);
}

TEST(StereoObstacleFill, CapsThePointsAndCarriesTheFrame) {
  StereoResult r;
  r.front.obstacle = true;
  r.front.distance_m = 1.25f;
  r.front.disparity_px = 40;
  r.stats.searched = 1000;
  r.stats.matched = 700;
  for (int i = 0; i < 2000; ++i)
    r.region_points.push_back({1.f + i * 0.001f, 0, 0.2f});
  std::vector<pmesh_Point3> points;
  pmesh_StereoObstacle out{};
  fill_obstacle(r, 77, 123456, 0.01, 512, points, out);
  EXPECT_EQ(out.frame_seq, 77u);
  EXPECT_EQ(out.stamp_ns, 123456);
  EXPECT_TRUE(out.obstacle);
  EXPECT_FLOAT_EQ(out.front_distance_m, 1.25f);
  EXPECT_EQ(out.contour_points, 1000u);
  EXPECT_EQ(out.matched_points, 700u);
  EXPECT_EQ(out.points._length, 512u);
  EXPECT_FLOAT_EQ(out.points._buffer[0].x, 1.f);  // nearest first
}

}  // namespace
}  // namespace pmesh::stereo
