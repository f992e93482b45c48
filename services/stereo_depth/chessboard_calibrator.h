// ChessboardCalibrator: stereo calibration from chessboard image pairs. Corners are found with
// sub-pixel refinement, each camera is calibrated (Zhang), then the pair (cv::stereoCalibrate)
// and rectified (Bouguet, cv::stereoRectify). The report says how good the result is and which
// pairs were left out and why.
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <utility>
#include <vector>

#include "services/stereo_depth/stereo_calibration.h"

namespace pmesh::stereo {

struct ImagePair {
  std::string left;
  std::string right;
};

struct CalibrationInput {
  std::vector<ImagePair> pairs;
  cv::Size board{9, 6};  // inner corners
  double square_size_m = 0.025;
  double alpha = 0;  // stereoRectify free scaling: 0 keeps only valid pixels, 1 keeps all
};

struct PairReport {
  ImagePair pair;
  bool used = false;
  std::string reason;  // why it was rejected
  double rms_px = 0;   // per-view RMS reprojection error (both cameras)
};

struct CalibrationReport {
  StereoCalibration calibration;
  double rms_px = 0;  // overall RMS reprojection error of cv::stereoCalibrate
  double left_rms_px = 0, right_rms_px = 0;  // single-camera calibrations
  double epipolar_error_px = 0;  // mean |y_left - y_right| of corners after rectification
  std::vector<PairReport> pairs;
  int used_pairs() const;
};

// Reads an OpenCV image list (the <imagelist> of stereo_calib.xml: left, right, left, right ...);
// relative names are taken relative to the list file's folder. Throws CalibrationError.
std::vector<ImagePair> read_image_list(const std::string& path);

// Throws CalibrationError when fewer than three pairs are usable.
CalibrationReport calibrate_stereo(const CalibrationInput& input);

}  // namespace pmesh::stereo
