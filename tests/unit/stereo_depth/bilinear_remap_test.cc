// BilinearRemap gives cv::remap's bilinear result bit for bit: with real calibration maps, with
// maps that reach outside the image (constant border), and on odd sizes.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "services/stereo_depth/internal/bilinear_remap.h"

namespace pmesh::stereo::internal {
namespace {

cv::Mat noise(cv::Size size, uint64_t seed) {
  cv::Mat m(size, CV_8U);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  return m;
}

// Both paths (the CPU's and the plain loop) against cv::remap.
void expect_same_as_opencv(const cv::Mat& source, const cv::Mat& map1, const cv::Mat& map2) {
  cv::Mat want;
  cv::remap(source, want, map1, map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  BilinearRemap remap(map1, map2, source.size());
  cv::Mat got;
  remap.apply(source, got);
  ASSERT_EQ(got.size(), want.size());
  EXPECT_EQ(cv::countNonZero(got != want), 0) << "accelerated: " << BilinearRemap::accelerated();
  // The plain loop on the same tables, through a second instance's public result: remap a copy
  // with the scalar function directly.
  cv::Mat padded = cv::Mat::zeros(source.rows + 2, source.cols + 4, CV_8U);
  source.copyTo(padded(cv::Rect(1, 1, source.cols, source.rows)));
  std::vector<int32_t> offsets;
  std::vector<uint16_t> weights;
  for (int y = 0; y < map1.rows; ++y) {
    for (int x = 0; x < map1.cols; ++x) {
      const cv::Vec2s xy = map1.at<cv::Vec2s>(y, x);
      const bool outside =
          xy[0] >= source.cols || xy[0] + 1 < 0 || xy[1] >= source.rows || xy[1] + 1 < 0;
      offsets.push_back(outside ? 0 : (xy[1] + 1) * static_cast<int>(padded.step1()) + xy[0] + 1);
      weights.push_back(outside ? 0 : map2.at<uint16_t>(y, x) & 1023);
    }
  }
  cv::Mat scalar(map1.size(), CV_8U);
  bilinear_remap_scalar(padded.ptr<uint8_t>(), padded.step1(), offsets.data(), weights.data(),
                        offsets.size(), scalar.ptr<uint8_t>());
  EXPECT_EQ(cv::countNonZero(scalar != want), 0);
}

TEST(BilinearRemap, SameAsCvRemapWithRealCalibrationMaps) {
  // A strongly distorted camera rotated a little: parts of the output come from outside.
  const cv::Size size(640, 480);
  const cv::Mat K = (cv::Mat_<double>(3, 3) << 530, 0, 322, 0, 531, 241, 0, 0, 1);
  const cv::Mat D = (cv::Mat_<double>(1, 5) << -0.28, 0.09, 0.001, -0.0005, 0);
  cv::Mat R;
  cv::Rodrigues(cv::Vec3d(0.01, -0.03, 0.005), R);
  cv::Mat map1, map2;
  cv::initUndistortRectifyMap(K, D, R, K, size, CV_16SC2, map1, map2);
  const std::string aloe = "/usr/share/doc/opencv-doc/examples/data/aloeL.jpg";
  cv::Mat image = cv::imread(aloe, cv::IMREAD_GRAYSCALE);
  if (image.empty()) {
    image = noise(size, 1);
  } else {
    cv::resize(image, image, size);
  }
  expect_same_as_opencv(image, map1, map2);
  expect_same_as_opencv(noise(size, 2), map1, map2);
}

TEST(BilinearRemap, SameAsCvRemapAtAndBeyondEveryBorder) {
  // Float maps that sweep from well outside to well inside, with every fraction.
  const cv::Size out(203, 61), source(97, 45);
  cv::Mat fx(out, CV_32F), fy(out, CV_32F);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      fx.at<float>(y, x) = -3.0f + x * (source.width + 6.0f) / out.width + (y % 7) / 31.0f;
      fy.at<float>(y, x) = -2.5f + y * (source.height + 5.0f) / out.height + (x % 5) / 29.0f;
    }
  }
  cv::Mat map1, map2;
  cv::convertMaps(fx, fy, map1, map2, CV_16SC2);
  expect_same_as_opencv(noise(source, 3), map1, map2);
  expect_same_as_opencv(cv::Mat(source, CV_8U, cv::Scalar(255)), map1, map2);
}

TEST(BilinearRemap, RejectsImagesOfAnotherSize) {
  cv::Mat map1(10, 10, CV_16SC2, cv::Scalar(0, 0)), map2(10, 10, CV_16UC1, cv::Scalar(0));
  BilinearRemap remap(map1, map2, cv::Size(10, 10));
  cv::Mat out;
  EXPECT_THROW(remap.apply(cv::Mat(9, 10, CV_8U, cv::Scalar(0)), out), cv::Exception);
}

}  // namespace
}  // namespace pmesh::stereo::internal
