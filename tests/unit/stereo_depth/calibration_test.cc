// stereo calibration on OpenCV's sample chessboard pairs, and the calibration file format.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "services/stereo_depth/chessboard_calibrator.h"
#include "services/stereo_depth/stereo_calibration.h"
#include "tests/unit/stereo_depth/test_data.h"

namespace pmesh::stereo {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("pmesh-stereo-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

TEST(StereoCalibrate, OpenCvSamplePairsCalibrateUnderOnePixel) {
  CalibrationInput input;
  for (int i : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14}) {
    char l[32], r[32];
    std::snprintf(l, sizeof l, "left%02d.jpg", i);
    std::snprintf(r, sizeof r, "right%02d.jpg", i);
    const std::string lp = testing::data_file(l), rp = testing::data_file(r);
    ASSERT_FALSE(lp.empty()) << "opencv-doc sample " << l << " missing";
    input.pairs.push_back({lp, rp});
  }
  input.pairs.push_back({"/nonexistent/left99.jpg", "/nonexistent/right99.jpg"});
  input.square_size_m = 0.025;
  const CalibrationReport report = calibrate_stereo(input);
  std::printf("stereo RMS %.3f px, epipolar %.3f px, %d pairs used, baseline %.4f m\n",
              report.rms_px, report.epipolar_error_px, report.used_pairs(),
              report.calibration.baseline_m());
  EXPECT_LT(report.rms_px, 1.0);
  EXPECT_LT(report.epipolar_error_px, 1.0);
  EXPECT_GE(report.used_pairs(), 10);
  // The unreadable pair is reported, with the reason.
  ASSERT_FALSE(report.pairs.back().used);
  EXPECT_NE(report.pairs.back().reason.find("cannot read"), std::string::npos);
  for (const PairReport& p : report.pairs) {
    if (p.used) {
      EXPECT_LT(p.rms_px, 2.0) << p.pair.left;
    }
  }
  // The sample rig: a baseline of a few board squares, camera to the right.
  EXPECT_GT(report.calibration.baseline_m(), 0.01);
  EXPECT_LT(report.calibration.baseline_m(), 0.5);

  const std::string path = temp_path("calib.yml");
  report.calibration.save(path);
  const StereoCalibration loaded = StereoCalibration::load(path);
  EXPECT_EQ(loaded.image_size, cv::Size(640, 480));
  EXPECT_LT(cv::norm(loaded.Q, report.calibration.Q, cv::NORM_INF), 1e-9);
  EXPECT_LT(cv::norm(loaded.P2, report.calibration.P2, cv::NORM_INF), 1e-9);
  std::filesystem::remove(path);
}

TEST(StereoCalibrate, ReadsTheOpenCvImageList) {
  const std::string list = testing::data_file("stereo_calib.xml");
  ASSERT_FALSE(list.empty());
  const auto pairs = read_image_list(list);
  ASSERT_EQ(pairs.size(), 13u);
  EXPECT_NE(pairs[0].left.find("left01.jpg"), std::string::npos);
  EXPECT_NE(pairs[0].right.find("right01.jpg"), std::string::npos);
}

TEST(StereoCalibrate, TooFewPairsIsAClearError) {
  CalibrationInput input;
  input.pairs.push_back({"/nonexistent/a.jpg", "/nonexistent/b.jpg"});
  try {
    calibrate_stereo(input);
    FAIL() << "expected CalibrationError";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("usable chessboard pairs"), std::string::npos);
  }
}

TEST(StereoCalibrationFile, MissingFileNamesThePath) {
  try {
    StereoCalibration::load("/nonexistent/calibration.yml");
    FAIL() << "expected CalibrationError";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/calibration.yml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
  }
}

TEST(StereoCalibrationFile, MissingFieldIsNamed) {
  const std::string path = temp_path("partial.yml");
  {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    fs << "image_width" << 640 << "image_height" << 480 << "K1" << cv::Mat::eye(3, 3, CV_64F);
  }
  try {
    StereoCalibration::load(path);
    FAIL() << "expected CalibrationError";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("'D1'"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(StereoCalibrationFile, GarbageIsAClearError) {
  const std::string path = temp_path("garbage.yml");
  std::ofstream(path) << "%YAML:1.0\n---\nthis: [is, not\n";
  EXPECT_THROW(StereoCalibration::load(path), CalibrationError);
  std::filesystem::remove(path);
}

TEST(StereoCalibrationFile, RectifiedRigTriangulatesAsFTOverD) {
  const StereoCalibration c = StereoCalibration::rectified({640, 480}, 400, 0.12, 320, 240);
  EXPECT_DOUBLE_EQ(c.focal_px(), 400);
  EXPECT_NEAR(c.baseline_m(), 0.12, 1e-12);
  const cv::Mat q = c.Q * (cv::Mat_<double>(4, 1) << 320, 240, 48, 1);
  EXPECT_NEAR(q.at<double>(2) / q.at<double>(3), 400 * 0.12 / 48, 1e-9);
}

}  // namespace
}  // namespace pmesh::stereo
