#include "services/stereo_depth/stereo_calibration.h"

#include <cmath>
#include <filesystem>

#include "idl/validation/bounded_file.h"

namespace pmesh::stereo {
namespace {

cv::Mat read_matrix(const cv::FileStorage& fs, const std::string& path, const char* field, int rows,
                    int cols) {
  const cv::FileNode node = fs[field];
  if (node.empty()) throw CalibrationError(path + ": missing field '" + field + "'");
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception& e) {
    throw CalibrationError(path + ": field '" + field + "' is not a matrix: " + e.what());
  }
  if (m.empty()) throw CalibrationError(path + ": field '" + field + "' is not a matrix");
  const bool rows_ok = rows < 0 || m.rows == rows;
  const bool cols_ok = cols < 0 || m.cols == cols;
  if (!rows_ok || !cols_ok) {
    throw CalibrationError(path + ": field '" + field + "' is " + std::to_string(m.rows) + "x" +
                           std::to_string(m.cols) + ", expected " +
                           (rows < 0 ? std::string("N") : std::to_string(rows)) + "x" +
                           (cols < 0 ? std::string("N") : std::to_string(cols)));
  }
  m.convertTo(m, CV_64F);
  // A NaN or an infinity anywhere would turn every depth into NaN, which compares false with
  // every threshold: "no obstacle" with one right ahead.
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      if (!std::isfinite(m.at<double>(r, c))) {
        throw CalibrationError(path + ": field '" + field + "' has a non-finite element at (" +
                               std::to_string(r) + ", " + std::to_string(c) + ")");
      }
    }
  }
  return m;
}

// Q maps (x, y, disparity) to a point; it can triangulate only with a focal length Q(2,3) and a
// baseline term Q(3,2) that are both non-zero. A zero or near-zero Q would give infinite depths.
void check_triangulation(const cv::Mat& Q, const std::string& path) {
  const double f = Q.at<double>(2, 3);
  const double inv_baseline = Q.at<double>(3, 2);
  if (!(std::abs(f) > 1e-6)) {
    throw CalibrationError(path + ": field 'Q' cannot triangulate: Q(2,3), the focal length, is " +
                           std::to_string(f));
  }
  if (!(std::abs(inv_baseline) > 1e-9)) {
    throw CalibrationError(path + ": field 'Q' cannot triangulate: Q(3,2), -1/baseline, is zero");
  }
}

}  // namespace

double StereoCalibration::focal_px() const {
  return P2.at<double>(0, 0);
}

double StereoCalibration::baseline_m() const {
  // P2(0,3) = -f * baseline for a right camera to the right of the left one (Bouguet).
  return std::abs(P2.at<double>(0, 3) / P2.at<double>(0, 0));
}

StereoCalibration StereoCalibration::rectified(cv::Size size, double focal_px, double baseline_m,
                                               double cx, double cy) {
  StereoCalibration c;
  c.image_size = size;
  c.K1 = (cv::Mat_<double>(3, 3) << focal_px, 0, cx, 0, focal_px, cy, 0, 0, 1);
  c.K2 = c.K1.clone();
  c.D1 = cv::Mat::zeros(1, 5, CV_64F);
  c.D2 = cv::Mat::zeros(1, 5, CV_64F);
  c.R = cv::Mat::eye(3, 3, CV_64F);
  c.T = (cv::Mat_<double>(3, 1) << -baseline_m, 0, 0);
  // E = [T]x R, F = K2^-T E K1^-1.
  const cv::Mat tx =
      (cv::Mat_<double>(3, 3) << 0, -c.T.at<double>(2), c.T.at<double>(1), c.T.at<double>(2), 0,
       -c.T.at<double>(0), -c.T.at<double>(1), c.T.at<double>(0), 0);
  c.E = tx * c.R;
  c.F = c.K2.inv().t() * c.E * c.K1.inv();
  c.R1 = cv::Mat::eye(3, 3, CV_64F);
  c.R2 = cv::Mat::eye(3, 3, CV_64F);
  c.P1 = (cv::Mat_<double>(3, 4) << focal_px, 0, cx, 0, 0, focal_px, cy, 0, 0, 0, 1, 0);
  c.P2 = c.P1.clone();
  c.P2.at<double>(0, 3) = -focal_px * baseline_m;
  // Same layout as cv::stereoRectify's Q with Tx = -baseline: W = d / baseline, Z = f b / d.
  const double tx_m = -baseline_m;
  c.Q = (cv::Mat_<double>(4, 4) << 1, 0, 0, -cx, 0, 1, 0, -cy, 0, 0, 0, focal_px, 0, 0, -1.0 / tx_m,
         0);
  return c;
}

StereoCalibration StereoCalibration::load(const std::string& path) {
  if (!std::filesystem::exists(path)) throw CalibrationError(path + ": calibration file not found");
  try {
    // OpenCV reads the file itself: a device that never ends must not reach it.
    validation::check_regular_file(path, validation::kMaxCalibrationFileBytes, "calibration file");
  } catch (const validation::FileLimitError& e) {
    throw CalibrationError(e.what());
  }
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) {
      throw CalibrationError(path + ": cannot open as OpenCV YAML/XML");
    }
  } catch (const cv::Exception& e) {
    throw CalibrationError(path + ": not a valid OpenCV YAML/XML file: " + e.what());
  }
  StereoCalibration c;
  const cv::FileNode w = fs["image_width"];
  const cv::FileNode h = fs["image_height"];
  if (w.empty() || !w.isInt())
    throw CalibrationError(path + ": missing integer field 'image_width'");
  if (h.empty() || !h.isInt())
    throw CalibrationError(path + ": missing integer field 'image_height'");
  c.image_size = cv::Size(static_cast<int>(w), static_cast<int>(h));
  if (c.image_size.width <= 0 || c.image_size.height <= 0 || c.image_size.width > 16384 ||
      c.image_size.height > 16384) {
    throw CalibrationError(path + ": image_width and image_height must be within [1, 16384]");
  }
  c.K1 = read_matrix(fs, path, "K1", 3, 3);
  c.D1 = read_matrix(fs, path, "D1", -1, -1);
  c.K2 = read_matrix(fs, path, "K2", 3, 3);
  c.D2 = read_matrix(fs, path, "D2", -1, -1);
  c.R = read_matrix(fs, path, "R", 3, 3);
  c.T = read_matrix(fs, path, "T", 3, 1);
  c.E = read_matrix(fs, path, "E", 3, 3);
  c.F = read_matrix(fs, path, "F", 3, 3);
  c.R1 = read_matrix(fs, path, "R1", 3, 3);
  c.R2 = read_matrix(fs, path, "R2", 3, 3);
  c.P1 = read_matrix(fs, path, "P1", 3, 4);
  c.P2 = read_matrix(fs, path, "P2", 3, 4);
  c.Q = read_matrix(fs, path, "Q", 4, 4);
  check_triangulation(c.Q, path);
  if (!(c.P2.at<double>(0, 0) > 0))
    throw CalibrationError(path + ": field 'P2' has no focal length");
  if (c.P2.at<double>(0, 3) == 0) {
    throw CalibrationError(path + ": field 'P2' has zero baseline (is it a horizontal rig?)");
  }
  return c;
}

void StereoCalibration::save(const std::string& path) const {
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw CalibrationError(path + ": cannot open for writing");
  fs << "image_width" << image_size.width << "image_height" << image_size.height;
  fs << "K1" << K1 << "D1" << D1 << "K2" << K2 << "D2" << D2;
  fs << "R" << R << "T" << T << "E" << E << "F" << F;
  fs << "R1" << R1 << "R2" << R2 << "P1" << P1 << "P2" << P2 << "Q" << Q;
}

}  // namespace pmesh::stereo
