#include "services/stereo_depth/synthetic_scene.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace pmesh::stereo {
namespace {

float sample(const cv::Mat& tex, double u, double v) {
  // Bilinear, wrapping around: the texture tiles each surface.
  const double fu = std::floor(u), fv = std::floor(v);
  const double a = u - fu, b = v - fv;
  auto at = [&](long x, long y) {
    x %= tex.cols;
    y %= tex.rows;
    if (x < 0) x += tex.cols;
    if (y < 0) y += tex.rows;
    return static_cast<double>(tex.at<uchar>(static_cast<int>(y), static_cast<int>(x)));
  };
  const long x = static_cast<long>(fu), y = static_cast<long>(fv);
  return static_cast<float>((1 - a) * (1 - b) * at(x, y) + a * (1 - b) * at(x + 1, y) +
                            (1 - a) * b * at(x, y + 1) + a * b * at(x + 1, y + 1));
}

}  // namespace

cv::Mat random_texture(cv::Size size, unsigned seed, double blur_sigma) {
  cv::RNG rng(seed);
  cv::Mat noise(size, CV_8UC1);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::Mat blurred;
  cv::GaussianBlur(noise, blurred, cv::Size(0, 0), blur_sigma, blur_sigma, cv::BORDER_REFLECT);
  cv::normalize(blurred, blurred, 20, 235, cv::NORM_MINMAX);
  return blurred;
}

cv::Mat shifted(const cv::Mat& image, int disparity) {
  cv::Mat padded;
  cv::copyMakeBorder(image, padded, 0, 0, 0, disparity, cv::BORDER_REFLECT);
  return padded.colRange(disparity, disparity + image.cols).clone();
}

SyntheticPair render_scene(const SyntheticScene& scene) {
  SyntheticPair out;
  const double cx = (scene.size.width - 1) / 2.0, cy = (scene.size.height - 1) / 2.0;
  const double f = scene.focal_px;
  out.calibration = StereoCalibration::rectified(scene.size, f, scene.baseline_m, cx, cy);
  const cv::Mat wall_tex = random_texture({512, 512}, scene.seed);
  const cv::Mat box_tex = random_texture({512, 512}, scene.seed + 1000);
  // Texture cells: about 2 pixels on the wall, 2 to 3 on the boxes.
  const double wall_cell = 2.0 * scene.wall_depth_m / f;
  out.disparity.create(scene.size, CV_32F);
  for (int view = 0; view < 2; ++view) {
    cv::Mat img(scene.size, CV_8UC1);
    const double offset = view == 0 ? 0.0 : scene.baseline_m;  // camera x position
    for (int v = 0; v < scene.size.height; ++v) {
      for (int u = 0; u < scene.size.width; ++u) {
        const double rx = (u - cx) / f, ry = (v - cy) / f;
        double depth = scene.wall_depth_m;
        int hit = -1;
        for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
          const SyntheticBox& b = scene.boxes[i];
          if (b.depth_m >= depth) continue;
          const double x = rx * b.depth_m + offset, y = ry * b.depth_m;
          if (x >= b.left_m && x < b.right_m && y >= b.top_m && y < b.bottom_m) {
            depth = b.depth_m;
            hit = static_cast<int>(i);
          }
        }
        const double x = rx * depth + offset, y = ry * depth;
        float value;
        if (hit < 0) {
          value = 0.8f * sample(wall_tex, x / wall_cell, y / wall_cell) + 10.f;
        } else {
          const double cell = 2.5 * scene.boxes[hit].depth_m / f;
          // Boxes are brighter than the wall: an intensity bump, as obstacles are in the method.
          value = 0.6f * sample(box_tex, (x - scene.boxes[hit].left_m) / cell,
                                (y - scene.boxes[hit].top_m) / cell) +
                  90.f;
        }
        img.at<uchar>(v, u) = cv::saturate_cast<uchar>(value);
        if (view == 0)
          out.disparity.at<float>(v, u) = static_cast<float>(f * scene.baseline_m / depth);
      }
    }
    (view == 0 ? out.left : out.right) = img;
  }
  return out;
}

}  // namespace pmesh::stereo
