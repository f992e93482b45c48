// Where stereo-depth gets raw stereo pairs when it is not listening to StereoFrame: image files
// (one pair, or a list of pairs) or a stereo camera through OpenCV's VideoCapture
// (capture_source.h), so the service runs on a real stereo camera as well as on the mesh.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "services/stereo_depth/chessboard_calibrator.h"

namespace pmesh::stereo {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The next pair; false when the source is exhausted. Throws std::runtime_error for a pair
  // that cannot be read (the caller logs it and goes on).
  virtual bool next(cv::Mat& left, cv::Mat& right) = 0;
};

class FileFrameSource : public FrameSource {
 public:
  FileFrameSource(std::vector<ImagePair> pairs, bool loop);
  bool next(cv::Mat& left, cv::Mat& right) override;

 private:
  std::vector<ImagePair> pairs_;
  bool loop_;
  std::size_t index_ = 0;
};

// Reads a list of pairs: an OpenCV image list (XML/YAML, like stereo_calib.xml), or a text file
// with "left right" per line ('#' starts a comment); relative paths are relative to the file.
std::vector<ImagePair> read_pair_list(const std::string& path);

}  // namespace pmesh::stereo
