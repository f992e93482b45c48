#include "services/stereo_depth/debug_images.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace pmesh::stereo {
namespace {

void write(const std::string& path, const cv::Mat& image) {
  if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write debug image " + path);
}

cv::Mat side_by_side(const cv::Mat& left, const cv::Mat& right) {
  cv::Mat both, colour;
  cv::hconcat(left, right, both);
  cv::cvtColor(both, colour, cv::COLOR_GRAY2BGR);
  return colour;
}

}  // namespace

void write_debug_images(const std::string& dir, const std::string& prefix, const StereoResult& r) {
  std::filesystem::create_directories(dir);
  const std::string base = (std::filesystem::path(dir) / prefix).string();

  cv::Mat rectified = side_by_side(r.left, r.right);
  for (int y = 20; y < rectified.rows; y += 40) {
    cv::line(rectified, {0, y}, {rectified.cols - 1, y}, cv::Scalar(0, 255, 0), 1);
  }
  write(base + "_rectified.png", rectified);
  write(base + "_morphology.png", r.morphology);
  write(base + "_contours.png", r.edges);

  cv::Mat matches = side_by_side(r.left, r.right);
  float dmax = 1;
  for (const Match& m : r.matches)
    dmax = std::max(dmax, m.disparity);
  for (std::size_t i = 0; i < r.matches.size(); ++i) {
    const Match& m = r.matches[i];
    // Near (large disparity) red, far blue.
    const double t = m.disparity / dmax;
    const cv::Scalar colour(255 * (1 - t), 64, 255 * t);
    matches.at<cv::Vec3b>(m.y, m.x) =
        cv::Vec3b(static_cast<uchar>(colour[0]), 64, static_cast<uchar>(colour[2]));
    if (i % 40 == 0) {
      const cv::Point right(static_cast<int>(m.x - m.disparity) + r.left.cols, m.y);
      cv::line(matches, {m.x, m.y}, right, colour, 1, cv::LINE_AA);
    }
  }
  write(base + "_matches.png", matches);
}

}  // namespace pmesh::stereo
