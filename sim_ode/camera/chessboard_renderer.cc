#include "sim_ode/camera/chessboard_renderer.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <stdexcept>

namespace pmesh::sim {
namespace {

constexpr float kBlack = 35, kWhite = 220, kBackground = 125;

}  // namespace

ChessboardRenderer::ChessboardRenderer(ChessboardSpec board, int supersample)
    : board_(board), supersample_(std::max(1, supersample)) {}

std::array<Vec3, 4> ChessboardRenderer::outline() const {
  const double s = board_.square_m, m = (1 + board_.border_squares) * s;
  const double x1 = (board_.inner_corners.width - 1) * s + m;
  const double y1 = (board_.inner_corners.height - 1) * s + m;
  return {{{-m, -m, 0}, {x1, -m, 0}, {x1, y1, 0}, {-m, y1, 0}}};
}

void ChessboardRenderer::render(const PinholeCamera& camera, const Pose3& board_in_camera,
                                uint64_t noise_key, double noise_stddev, cv::Mat& out) const {
  const int w = camera.width(), h = camera.height();
  out.create(h, w, CV_8UC1);
  const auto& R = board_in_camera.R;
  const auto& t = board_in_camera.t;
  const double n[3] = {R[2], R[5], R[8]};  // the board's normal in the camera frame
  const double nt = n[0] * t[0] + n[1] * t[1] + n[2] * t[2];
  const double s = board_.square_m;
  const double sq_x0 = -s, sq_x1 = board_.inner_corners.width * s;
  const double sq_y0 = -s, sq_y1 = board_.inner_corners.height * s;
  const std::array<Vec3, 4> edge = outline();
  const float* rx = camera.ray_x().data();
  const float* ry = camera.ray_y().data();
  std::mt19937_64 rng(noise_key);
  std::normal_distribution<double> noise(0, noise_stddev > 0 ? noise_stddev : 1);
  const int ss = supersample_;
  const std::size_t stride = static_cast<std::size_t>(camera.ray_stride());

  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      // Sub-pixel rays from the table by linear interpolation (the ray field is smooth: its
      // curvature across one pixel is far below anything measurable).
      const int u1 = u + 1 < w ? u + 1 : u - 1, v1 = v + 1 < h ? v + 1 : v - 1;
      const std::size_t i = static_cast<std::size_t>(v) * stride + u;
      const double su = u1 > u ? 1 : -1, sv = v1 > v ? 1 : -1;
      const double dxu = (rx[static_cast<std::size_t>(v) * stride + u1] - rx[i]) * su;
      const double dyu = (ry[static_cast<std::size_t>(v) * stride + u1] - ry[i]) * su;
      const double dxv = (rx[static_cast<std::size_t>(v1) * stride + u] - rx[i]) * sv;
      const double dyv = (ry[static_cast<std::size_t>(v1) * stride + u] - ry[i]) * sv;
      double sum = 0;
      for (int a = 0; a < ss; ++a) {
        const double ov = (a + 0.5) / ss - 0.5;
        for (int b = 0; b < ss; ++b) {
          const double ou = (b + 0.5) / ss - 0.5;
          const double x = rx[i] + ou * dxu + ov * dxv;
          const double y = ry[i] + ou * dyu + ov * dyv;
          const double denom = n[0] * x + n[1] * y + n[2];
          double value = kBackground;
          if (std::abs(denom) > 1e-12) {
            const double k = nt / denom;
            if (k > 0) {
              const double p[3] = {k * x - t[0], k * y - t[1], k - t[2]};
              const double bx = R[0] * p[0] + R[3] * p[1] + R[6] * p[2];
              const double by = R[1] * p[0] + R[4] * p[1] + R[7] * p[2];
              if (bx >= edge[0][0] && bx <= edge[2][0] && by >= edge[0][1] && by <= edge[2][1]) {
                value = kWhite;
                if (bx >= sq_x0 && bx < sq_x1 && by >= sq_y0 && by < sq_y1) {
                  const int ci = static_cast<int>(std::floor(bx / s));
                  const int cj = static_cast<int>(std::floor(by / s));
                  if (((ci + cj) & 1) == 0) value = kBlack;
                }
              }
            }
          }
          sum += value;
        }
      }
      double g = sum / (ss * ss);
      if (noise_stddev > 0) g += noise(rng);
      out.at<uint8_t>(v, u) = static_cast<uint8_t>(std::clamp(g + 0.5, 0.0, 255.0));
    }
  }
}

std::vector<Pose3> chessboard_poses(const StereoRig& rig, const ChessboardRenderer& board,
                                    int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0, 1);
  const double deg = std::numbers::pi / 180;
  const ChessboardSpec& spec = board.board();
  const Vec3 centre = {(spec.inner_corners.width - 1) * spec.square_m / 2,
                       (spec.inner_corners.height - 1) * spec.square_m / 2, 0};
  const Pose3 to_right = rig.left_in_right();
  const PinholeCamera& left = rig.left();
  std::vector<Pose3> poses;
  for (int attempt = 0; static_cast<int>(poses.size()) < count && attempt < 100000; ++attempt) {
    const double z = 0.6 + 0.7 * uni(rng);
    const double tilt_x = (uni(rng) * 2 - 1) * 35 * deg;
    const double tilt_y = (uni(rng) * 2 - 1) * 35 * deg;
    const double roll = (uni(rng) * 2 - 1) * 20 * deg;
    const double tu = left.width() * (0.2 + 0.6 * uni(rng));
    const double tv = left.height() * (0.2 + 0.6 * uni(rng));
    double nx = 0, ny = 0;
    left.undistort(tu, tv, nx, ny);
    Pose3 pose = Pose3::rotation({1, 0, 0}, tilt_x) * Pose3::rotation({0, 1, 0}, tilt_y) *
                 Pose3::rotation({0, 0, 1}, roll);
    const Vec3 rc = pose.rotate(centre);
    pose.t = {z * nx - rc[0], z * ny - rc[1], z - rc[2]};
    bool inside = true;
    for (const Vec3& corner : board.outline()) {
      const Vec3 in_left = pose.apply(corner);
      const Vec3 in_right = to_right.apply(in_left);
      for (const auto& [cam, p] :
           {std::pair{&rig.left(), in_left}, std::pair{&rig.right(), in_right}}) {
        double u = 0, v = 0;
        inside = inside && cam->project(p, u, v) && u > 12 && v > 12 && u < cam->width() - 13 &&
                 v < cam->height() - 13;
      }
    }
    // Every square large enough in both images: the distance between neighbouring corners.
    for (int cam = 0; cam < 2 && inside; ++cam) {
      const PinholeCamera& camera = cam == 0 ? rig.left() : rig.right();
      const Pose3 to_camera = cam == 0 ? Pose3{} : to_right;
      auto pixel = [&](int i, int j, double& u, double& v) {
        return camera.project(
            to_camera.apply(pose.apply({i * spec.square_m, j * spec.square_m, 0})), u, v);
      };
      for (int j = 0; j < spec.inner_corners.height && inside; ++j) {
        for (int i = 0; i < spec.inner_corners.width && inside; ++i) {
          double u = 0, v = 0, ur = 0, vr = 0, ud = 0, vd = 0;
          inside = pixel(i, j, u, v) && pixel(i + 1, j, ur, vr) && pixel(i, j + 1, ud, vd) &&
                   std::hypot(ur - u, vr - v) >= spec.min_square_px &&
                   std::hypot(ud - u, vd - v) >= spec.min_square_px;
        }
      }
    }
    if (inside) poses.push_back(pose);
  }
  if (static_cast<int>(poses.size()) < count)
    throw std::runtime_error("cannot place the chessboard inside both images");
  return poses;
}

std::vector<ChessboardPairFiles> write_chessboard_set(const StereoRig& rig, int count,
                                                      const std::string& dir, uint64_t seed,
                                                      ChessboardSpec board_spec) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + ": cannot create the directory");
  const ChessboardRenderer board(board_spec);
  const std::vector<Pose3> poses = chessboard_poses(rig, board, count, seed);
  const Pose3 to_right = rig.left_in_right();
  std::vector<ChessboardPairFiles> files;
  cv::FileStorage list((fs::path(dir) / "pairs.xml").string(), cv::FileStorage::WRITE);
  if (!list.isOpened()) throw std::runtime_error(dir + "/pairs.xml: cannot open for writing");
  list << "imagelist"
       << "[";
  const double noise = rig.spec().noise_stddev;
  for (int k = 0; k < count; ++k) {
    char name[32];
    ChessboardPairFiles f;
    std::snprintf(name, sizeof name, "left_%02d.png", k);
    f.left = (fs::path(dir) / name).string();
    std::snprintf(name, sizeof name, "right_%02d.png", k);
    f.right = (fs::path(dir) / name).string();
    cv::Mat l, r;
    board.render(rig.left(), poses[k], seed * 1000 + 2 * k, noise, l);
    board.render(rig.right(), to_right * poses[k], seed * 1000 + 2 * k + 1, noise, r);
    if (!cv::imwrite(f.left, l)) throw std::runtime_error(f.left + ": cannot write");
    if (!cv::imwrite(f.right, r)) throw std::runtime_error(f.right + ": cannot write");
    list << fs::path(f.left).filename().string() << fs::path(f.right).filename().string();
    files.push_back(f);
  }
  list << "]";
  list.release();
  rig.calibration().save((fs::path(dir) / "true_calibration.yml").string());
  return files;
}

}  // namespace pmesh::sim
