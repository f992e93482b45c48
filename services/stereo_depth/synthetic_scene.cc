#include "services/stereo_depth/synthetic_scene.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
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

// A soft square wave of period 1 in [-1, 1] (edges a few percent of the period wide, so that
// the images are not aliased).
double square_wave(double t) {
  return std::clamp(4.0 * std::sin(2 * M_PI * t), -1.0, 1.0);
}

// The periodic part of a surface at surface point (a, b), metres, in [0, 1].
double periodic(const SurfaceTexture& t, double a, double b) {
  switch (t.kind) {
    case SurfaceTexture::kStripes:
      return 0.5 + 0.5 * square_wave(a / t.period_m);
    case SurfaceTexture::kCheckers:
      return 0.5 + 0.5 * square_wave(a / t.period_m) * square_wave(b / t.period_m);
    case SurfaceTexture::kTiles: {
      // Light tiles between dark grout lines 6 % of a tile wide.
      auto grout = [&](double c) {
        const double f = c / t.period_m - std::floor(c / t.period_m);
        const double dist = std::min(f, 1 - f) * t.period_m;  // to the nearest line, metres
        return std::clamp((dist - 0.03 * t.period_m) / (0.02 * t.period_m), 0.0, 1.0);
      };
      return 0.15 + 0.85 * std::min(grout(a), grout(b));
    }
    case SurfaceTexture::kRandom:
      break;
  }
  return 0;
}

// The texture value (the random texture's scale, 20..235) at surface point (a, b), metres; `cell`
// is the random texture's cell size on the surface.
float paint(const SurfaceTexture& t, const cv::Mat& tex, double a, double b, double cell) {
  const float random = sample(tex, a / cell, b / cell);
  if (t.kind == SurfaceTexture::kRandom) return random;
  const double p = 20 + 215 * periodic(t, a, b);
  return static_cast<float>((1 - t.noise) * p + t.noise * random);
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
  const cv::Mat floor_tex = random_texture({512, 512}, scene.seed + 2000);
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
        // The floor: y = floor_below_m, so depth floor_below_m / ry on rays below the horizon.
        bool floor = false;
        if (scene.floor_below_m > 0 && ry > 0 && scene.floor_below_m / ry < depth) {
          depth = scene.floor_below_m / ry;
          floor = true;
        }
        for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
          const SyntheticBox& b = scene.boxes[i];
          if (b.depth_m >= depth) continue;
          const double x = rx * b.depth_m + offset, y = ry * b.depth_m;
          if (x >= b.left_m && x < b.right_m && y >= b.top_m && y < b.bottom_m) {
            depth = b.depth_m;
            hit = static_cast<int>(i);
            floor = false;
          }
        }
        const double x = rx * depth + offset, y = ry * depth;
        float value;
        if (floor) {
          // Floor coordinates: across (x) and ahead (depth); texture cells of about 2 pixels at
          // 2 m.
          value = 0.7f * paint(scene.floor, floor_tex, x, depth, 4.0 / f) + 30.f;
        } else if (hit < 0) {
          value = 0.8f * paint(scene.wall, wall_tex, x, y, wall_cell) + 10.f;
        } else {
          const SyntheticBox& b = scene.boxes[hit];
          const double cell = 2.5 * b.depth_m / f;
          // Boxes are brighter than the wall: an intensity bump, as obstacles are in the method.
          value = 0.6f * paint(b.texture, box_tex, x - b.left_m, y - b.top_m, cell) + 90.f;
        }
        img.at<uchar>(v, u) = cv::saturate_cast<uchar>(value);
        if (view == 0)
          out.disparity.at<float>(v, u) = static_cast<float>(f * scene.baseline_m / depth);
      }
    }
    if (scene.camera_noise > 0) {
      cv::Mat noise(scene.size, CV_32F), sum;
      cv::RNG rng(scene.seed * 7919u + static_cast<unsigned>(view) + 17u);
      rng.fill(noise, cv::RNG::NORMAL, 0, scene.camera_noise);
      img.convertTo(sum, CV_32F);
      sum += noise;
      sum.convertTo(img, CV_8U);
    }
    (view == 0 ? out.left : out.right) = img;
  }
  return out;
}

}  // namespace pmesh::stereo

namespace pmesh::stereo {

std::vector<NamedScene> periodic_scenes() {
  // The camera of the box scenes (f 400 px, baseline 0.12 m, 0.4 m above the floor); the
  // obstacle is a box 0.6 m wide, 0.5 m tall, 1.5 m ahead, before a wall at 4 m. Periods in
  // pixels at the box's depth: period_m * 400 / 1.5.
  // Real repetitive patterns differ from period to period only a little, and each camera adds
  // its own noise: 5 % random texture, sensor noise of 2 gray levels.
  constexpr double kNoise = 0.05;
  auto base = [] {
    SyntheticScene s;
    s.wall_depth_m = 4.0;
    s.camera_noise = 2.0;
    return s;
  };
  const SyntheticBox box{-0.3, 0.3, -0.1, 0.4, 1.5, {}};
  std::vector<NamedScene> out;
  static const char* stripe_names[] = {"stripes 8 px", "stripes 12 px", "stripes 16 px",
                                       "stripes 24 px"};
  int named = 0;
  for (double period_px : {8.0, 12.0, 16.0, 24.0}) {
    SyntheticScene s = base();
    SyntheticBox b = box;
    b.texture = {SurfaceTexture::kStripes, period_px * 1.5 / 400, kNoise};
    s.wall = {SurfaceTexture::kStripes, period_px * 4.0 / 400, kNoise};
    s.boxes.push_back(b);
    out.push_back({stripe_names[named++], s});
  }
  for (double period_px : {12.0, 20.0}) {
    SyntheticScene s = base();
    SyntheticBox b = box;
    b.texture = {SurfaceTexture::kCheckers, period_px * 1.5 / 400, kNoise};
    s.wall = {SurfaceTexture::kCheckers, period_px * 4.0 / 400, kNoise};
    s.boxes.push_back(b);
    out.push_back({period_px < 16 ? "checkers 12 px" : "checkers 20 px", s});
  }
  {
    // Floor tiles of 0.3 m, a randomly textured box on them, the wall striped.
    SyntheticScene s = base();
    s.floor_below_m = 0.4;
    s.floor.noise = kNoise;
    s.wall = {SurfaceTexture::kStripes, 12 * 4.0 / 400, kNoise};
    s.boxes.push_back(box);
    out.push_back({"tiled floor", s});
  }
  {
    // A shelf: six identical boxes 0.15 m wide, 0.05 m apart (a 0.2 m period, 53 px at 1.5 m),
    // each with the same random texture, before a randomly textured wall.
    SyntheticScene s = base();
    for (int i = 0; i < 6; ++i) {
      const double l = -0.6 + 0.2 * i;
      s.boxes.push_back({l, l + 0.15, -0.1, 0.4, 1.5, {}});
    }
    out.push_back({"shelf of identical boxes", s});
  }
  return out;
}

}  // namespace pmesh::stereo
