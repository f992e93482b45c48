// Calibration files that load but cannot measure: NaN or infinite matrix elements, a Q that
// cannot triangulate (zero, or no baseline), and a "file" that never ends. Each is refused
// naming the file and the field; a NaN depth would otherwise compare false with every
// threshold and report no obstacle with one right ahead.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include "services/stereo_depth/stereo_calibration.h"

namespace pmesh::stereo {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("pmesh_calib_limits_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string error_after(const std::function<void(StereoCalibration&)>& spoil) {
  StereoCalibration c = StereoCalibration::rectified({640, 480}, 400, 0.12, 320, 240);
  spoil(c);
  const std::string path = temp_path("c.yml");
  c.save(path);
  std::string error;
  try {
    StereoCalibration::load(path);
  } catch (const CalibrationError& e) {
    error = e.what();
  }
  std::filesystem::remove(path);
  return error;
}

TEST(CalibrationLimits, AGoodRigLoads) {
  EXPECT_EQ(error_after([](StereoCalibration&) {}), "");
}

TEST(CalibrationLimits, NanInAMatrixIsRefusedNamingTheField) {
  const std::string e = error_after([](StereoCalibration& c) {
    c.Q.at<double>(2, 3) = std::numeric_limits<double>::quiet_NaN();
  });
  EXPECT_NE(e.find("field 'Q' has a non-finite element at (2, 3)"), std::string::npos) << e;
  const std::string k = error_after([](StereoCalibration& c) {
    c.K1.at<double>(0, 0) = std::numeric_limits<double>::infinity();
  });
  EXPECT_NE(k.find("field 'K1' has a non-finite element"), std::string::npos) << k;
}

TEST(CalibrationLimits, AZeroQIsRefused) {
  const std::string e =
      error_after([](StereoCalibration& c) { c.Q = cv::Mat::zeros(4, 4, CV_64F); });
  EXPECT_NE(e.find("field 'Q' cannot triangulate"), std::string::npos) << e;
}

TEST(CalibrationLimits, AQWithoutBaselineIsRefused) {
  const std::string e = error_after([](StereoCalibration& c) { c.Q.at<double>(3, 2) = 0; });
  EXPECT_NE(e.find("Q(3,2)"), std::string::npos) << e;
}

TEST(CalibrationLimits, ADeviceIsRefused) {
  try {
    StereoCalibration::load("/dev/zero");
    FAIL() << "/dev/zero loaded";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pmesh::stereo
