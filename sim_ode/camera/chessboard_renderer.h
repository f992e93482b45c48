// ChessboardRenderer: images of a flat printed chessboard (white border, black corner squares)
// held before a plain background, as a pinhole camera with distortion sees it, supersampled so
// that the corners sit where they should to a small fraction of a pixel. With
// write_chessboard_set() the simulated rig can be calibrated like a real one and judged against
// its true calibration.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim_ode/camera/pinhole_camera.h"
#include "sim_ode/camera/pose3.h"
#include "sim_ode/camera/stereo_rig.h"

namespace pmesh::sim {

struct ChessboardSpec {
  cv::Size inner_corners{9, 6};  // as stereo-calibrate's --board-width/--board-height
  // Large enough that every square images over 24 px: stereo-calibrate's corner refinement
  // (cornerSubPix, 23 x 23 px window) is biased by neighbouring corners on smaller squares.
  double square_m = 0.05;       // stereo-calibrate --square-size 0.05
  double border_squares = 0.5;  // white border around the squares
  double min_square_px = 24;    // chessboard_poses() keeps poses whose squares image larger
};

class ChessboardRenderer {
 public:
  explicit ChessboardRenderer(ChessboardSpec board = {}, int supersample = 4);

  // `board_in_camera` takes the board frame (origin at the first inner corner, x along a row of
  // inner corners, y along a column, z away from the printed side) into the camera frame.
  // Renders CV_8UC1 in the camera's size.
  void render(const PinholeCamera& camera, const Pose3& board_in_camera, uint64_t noise_key,
              double noise_stddev, cv::Mat& out) const;

  // The board's outline (outside of the white border) in the board frame.
  std::array<Vec3, 4> outline() const;
  const ChessboardSpec& board() const { return board_; }

 private:
  ChessboardSpec board_;
  int supersample_;
};

// `count` board poses in the rig's left camera frame, varied in distance (0.6 to 1.3 m), tilt
// (up to 35 degrees about each in-plane axis, 20 about the view axis) and place in the image,
// each with the whole board inside both images and every square at least min_square_px wide in
// both. The same seed gives the same poses.
std::vector<Pose3> chessboard_poses(const StereoRig& rig, const ChessboardRenderer& board,
                                    int count, uint64_t seed);

// Writes left_NN.png and right_NN.png for `count` poses, pairs.xml (an OpenCV image list, for
// stereo-calibrate --list) and true_calibration.yml into `dir` (created when missing). Returns
// the image pairs written. Throws std::runtime_error when a file cannot be written.
struct ChessboardPairFiles {
  std::string left, right;
};
std::vector<ChessboardPairFiles> write_chessboard_set(const StereoRig& rig, int count,
                                                      const std::string& dir, uint64_t seed,
                                                      ChessboardSpec board = {});

}  // namespace pmesh::sim
