#include "services/stereo_depth/chessboard_calibrator.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>

namespace pmesh::stereo {
namespace {

bool find_corners(const cv::Mat& gray, cv::Size board, std::vector<cv::Point2f>& corners) {
  const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
  if (!cv::findChessboardCorners(gray, board, corners, flags)) return false;
  cv::cornerSubPix(gray, corners, cv::Size(11, 11), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 0.01));
  return true;
}

}  // namespace

int CalibrationReport::used_pairs() const {
  int n = 0;
  for (const auto& p : pairs)
    n += p.used ? 1 : 0;
  return n;
}

std::vector<ImagePair> read_image_list(const std::string& path) {
  if (!std::filesystem::exists(path)) throw CalibrationError(path + ": image list not found");
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw CalibrationError(path + ": not an OpenCV XML/YAML file: " + e.what());
  }
  if (!fs.isOpened()) throw CalibrationError(path + ": cannot open");
  cv::FileNode node = fs.getFirstTopLevelNode();
  if (node.type() != cv::FileNode::SEQ) {
    throw CalibrationError(path + ": the first node must be a sequence of image names");
  }
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::vector<std::string> names;
  for (const auto& item : node) {
    std::filesystem::path p(static_cast<std::string>(item));
    names.push_back(p.is_absolute() ? p.string() : (dir / p).string());
  }
  if (names.size() % 2 != 0) {
    throw CalibrationError(path + ": odd number of images (" + std::to_string(names.size()) +
                           "); the list alternates left and right");
  }
  std::vector<ImagePair> pairs;
  for (std::size_t i = 0; i < names.size(); i += 2)
    pairs.push_back({names[i], names[i + 1]});
  return pairs;
}

CalibrationReport calibrate_stereo(const CalibrationInput& input) {
  CalibrationReport report;
  std::vector<std::vector<cv::Point2f>> left_points, right_points;
  std::vector<std::size_t> used_index;
  cv::Size size;
  for (const ImagePair& pair : input.pairs) {
    PairReport pr{pair, false, "", 0};
    const cv::Mat l = cv::imread(pair.left, cv::IMREAD_GRAYSCALE);
    const cv::Mat r = cv::imread(pair.right, cv::IMREAD_GRAYSCALE);
    std::vector<cv::Point2f> cl, cr;
    if (l.empty()) {
      pr.reason = "cannot read " + pair.left;
    } else if (r.empty()) {
      pr.reason = "cannot read " + pair.right;
    } else if (l.size() != r.size()) {
      pr.reason = "left and right differ in size";
    } else if (!size.empty() && l.size() != size) {
      pr.reason = "image size differs from the first pair's";
    } else if (!find_corners(l, input.board, cl)) {
      pr.reason = "chessboard not found in the left image";
    } else if (!find_corners(r, input.board, cr)) {
      pr.reason = "chessboard not found in the right image";
    } else {
      size = l.size();
      pr.used = true;
      left_points.push_back(cl);
      right_points.push_back(cr);
      used_index.push_back(report.pairs.size());
    }
    report.pairs.push_back(pr);
  }
  if (left_points.size() < 3) {
    throw CalibrationError("only " + std::to_string(left_points.size()) +
                           " usable chessboard pairs; at least 3 are needed");
  }
  std::vector<cv::Point3f> board;
  for (int y = 0; y < input.board.height; ++y) {
    for (int x = 0; x < input.board.width; ++x) {
      board.emplace_back(static_cast<float>(x * input.square_size_m),
                         static_cast<float>(y * input.square_size_m), 0.f);
    }
  }
  const std::vector<std::vector<cv::Point3f>> object(left_points.size(), board);

  StereoCalibration& c = report.calibration;
  c.image_size = size;
  // Each camera alone first (Zhang), then both together starting from those intrinsics.
  std::vector<cv::Mat> rv, tv;
  report.left_rms_px = cv::calibrateCamera(object, left_points, size, c.K1, c.D1, rv, tv);
  report.right_rms_px = cv::calibrateCamera(object, right_points, size, c.K2, c.D2, rv, tv);
  cv::Mat per_view;
  report.rms_px = cv::stereoCalibrate(
      object, left_points, right_points, c.K1, c.D1, c.K2, c.D2, size, c.R, c.T, c.E, c.F, per_view,
      cv::CALIB_USE_INTRINSIC_GUESS,
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-6));
  for (std::size_t i = 0; i < used_index.size(); ++i) {
    const double e1 = per_view.at<double>(static_cast<int>(i), 0);
    const double e2 = per_view.at<double>(static_cast<int>(i), 1);
    report.pairs[used_index[i]].rms_px = std::sqrt(0.5 * (e1 * e1 + e2 * e2));
  }
  cv::stereoRectify(c.K1, c.D1, c.K2, c.D2, size, c.R, c.T, c.R1, c.R2, c.P1, c.P2, c.Q,
                    cv::CALIB_ZERO_DISPARITY, input.alpha, size);

  // Rectified, matching corners lie on the same row: their row difference is the epipolar error.
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < left_points.size(); ++i) {
    std::vector<cv::Point2f> ul, ur;
    cv::undistortPoints(left_points[i], ul, c.K1, c.D1, c.R1, c.P1);
    cv::undistortPoints(right_points[i], ur, c.K2, c.D2, c.R2, c.P2);
    for (std::size_t k = 0; k < ul.size(); ++k) {
      sum += std::abs(ul[k].y - ur[k].y);
      ++count;
    }
  }
  report.epipolar_error_px = count ? sum / static_cast<double>(count) : 0;
  return report;
}

}  // namespace pmesh::stereo
