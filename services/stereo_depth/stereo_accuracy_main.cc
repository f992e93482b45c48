// stereo-accuracy: the accuracy figures of the matcher options on Middlebury's Aloe pair (beside
// StereoBM and StereoSGBM on the same contour pixels), and the front-distance error on synthetic
// box scenes at 0.5 to 3 m.
#include <CLI/CLI.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "idl/validation/cli_checks.h"
#include "services/stereo_depth/disparity_accuracy.h"
#include "services/stereo_depth/frame_codec.h"
#include "services/stereo_depth/stereo_pipeline.h"
#include "services/stereo_depth/stereo_presets.h"
#include "services/stereo_depth/synthetic_scene.h"

namespace {

using namespace pmesh::stereo;

struct Mode {
  const char* name;
  bool zero_mean, subpixel, lr_check, coarse_to_fine;
  double max_edge_slope = 0;
  bool lr_full_reverse = false;  // the LR check's search back refined at full resolution too
  float uniqueness = 0;
};

const Mode kModes[] = {
    {"published (raw cosine)", false, false, false, false},
    {"zero-mean (NCC)", true, false, false, false},
    {"NCC + subpixel", true, true, false, false},
    {"NCC + subpixel + LR check", true, true, true, false},
    {"NCC + subpixel + LR + coarse-to-fine", true, true, true, true},
    {"NCC + coarse-to-fine", true, false, false, true},
    {"NCC + subpixel + LR + no horizontal edges", true, true, true, false, 2.0},
    {"NCC+sub+LR+c2f+no horiz. edges", true, true, true, true, 2.0},
    {"best: the above + uniqueness", true, true, true, true, 2.0, false, kBestUniqueness},
    {"best, LR search back refined", true, true, true, true, 2.0, true, kBestUniqueness},
};

float g_uniqueness = kBestUniqueness;  // --uniqueness: the margin of the modes that use one

void set_mode(const Mode& mode, PipelineOptions& o) {
  o.matcher.zero_mean = mode.zero_mean;
  o.matcher.subpixel = mode.subpixel;
  o.matcher.lr_check = mode.lr_check;
  o.matcher.coarse_to_fine = mode.coarse_to_fine;
  o.matcher.lr_full_reverse = mode.lr_full_reverse;
  o.matcher.uniqueness = mode.uniqueness > 0 ? g_uniqueness : 0.f;
  o.contours.max_edge_slope = mode.max_edge_slope;
}

// StereoBM (15x15) and StereoSGBM (5x5) disparities of a pair, CV_32F, invalid < 0.
void dense_pair(const cv::Mat& left, const cv::Mat& right, int max_disparity, cv::Mat& bm_disp,
                cv::Mat& sgbm_disp) {
  const int num = ((max_disparity + 1 + 15) / 16) * 16;
  cv::Mat d16;
  auto bm = cv::StereoBM::create(num, 15);
  bm->compute(left, right, d16);
  bm_disp = dense_to_float(d16);
  auto sgbm = cv::StereoSGBM::create(0, num, 5, 8 * 25, 32 * 25, 1, 0, 10, 100, 2,
                                     cv::StereoSGBM::MODE_SGBM);
  sgbm->compute(left, right, d16);
  sgbm_disp = dense_to_float(d16);
}

std::string cell(const AccuracyFigures& f) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f / %.1f / %.2f", 100 * f.matched_share(),
                100 * f.within_share(), 100 * f.gross_share());
  return buf;
}

// The repetitive-texture scenes: matched share, within 1 px (of the matched) and gross errors
// (> 3 px, share of the contour pixels) for the matcher without and with the uniqueness test,
// StereoBM and StereoSGBM, all on the same contour pixels of the best preset.
void periodic_table(int max_disparity, float uniqueness) {
  std::printf(
      "\nRepetitive textures (640x480, f 400 px, baseline 0.12 m), matched %% / within 1 px %% / "
      "gross (> 3 px) %% of contour pixels:\n");
  std::printf(
      "| scene | contour px | no uniqueness | best (uniqueness %.0f %%) | StereoBM | SGBM |\n",
      uniqueness);
  std::printf("|---|---|---|---|---|---|\n");
  std::size_t gross[4] = {};
  for (const NamedScene& named : periodic_scenes()) {
    const SyntheticPair pair = render_scene(named.scene);
    cv::Mat bm_disp, sgbm_disp;
    dense_pair(pair.left, pair.right, max_disparity, bm_disp, sgbm_disp);
    AccuracyFigures f[4];
    std::size_t contour = 0;
    for (int u = 0; u < 2; ++u) {
      PipelineOptions o;
      o.matcher.max_disparity = max_disparity;
      apply_preset("best", o);
      o.matcher.uniqueness = u == 0 ? 0.f : uniqueness;
      StereoPipeline pipeline(pair.calibration, o);
      const StereoResult& r = pipeline.process(pair.left, pair.right);
      f[u] = evaluate_matches(r.matches, r.contour_pixels, pair.disparity);
      if (u == 1) {
        contour = r.contour_pixels.size();
        f[2] = evaluate_dense(bm_disp, r.contour_pixels, pair.disparity);
        f[3] = evaluate_dense(sgbm_disp, r.contour_pixels, pair.disparity);
      }
    }
    for (int i = 0; i < 4; ++i)
      gross[i] += f[i].gross;
    std::printf("| %s | %zu | %s | %s | %s | %s |\n", named.name, contour, cell(f[0]).c_str(),
                cell(f[1]).c_str(), cell(f[2]).c_str(), cell(f[3]).c_str());
  }
  std::printf("gross errors in all scenes: no uniqueness %zu, best %zu, StereoBM %zu, SGBM %zu\n",
              gross[0], gross[1], gross[2], gross[3]);
}

void print(const char* name, const AccuracyFigures& f) {
  std::printf(
      "  %-40s pixels %6zu  matched %6zu (%5.1f%%)  within 1 px %5.1f%%  mean error %.2f px  "
      "gross %.2f%%\n",
      name, f.pixels, f.matched, 100 * f.matched_share(), 100 * f.within_share(), f.mean_abs_error,
      100 * f.gross_share());
}

// The Aloe pair through each frame encoding: bytes of the pair, encode and decode time of the
// pair (median of 15, one core), and the best preset's accuracy on the decoded pair.
void compression_table(const MiddleburyPair& aloe, const StereoCalibration& identity) {
  cv::setNumThreads(1);
  std::printf("\nCompressed frames: Aloe %dx%d gray pair, best preset\n", aloe.left.cols,
              aloe.left.rows);
  std::printf(
      "| encoding | pair bytes | encode ms | decode ms | matched | within 1 px | gross | mean err "
      "|\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  struct Row {
    const char* name;
    FrameEncoding encoding;
    int quality;
  };
  const Row rows[] = {{"raw", FrameEncoding::kRaw, 0},
                      {"JPEG 95", FrameEncoding::kJpeg, 95},
                      {"JPEG 85", FrameEncoding::kJpeg, 85},
                      {"JPEG 70", FrameEncoding::kJpeg, 70},
                      {"PNG (level 1)", FrameEncoding::kPng, 0}};
  using Clock = std::chrono::steady_clock;
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  PipelineOptions o;
  apply_preset("best", o);
  StereoPipeline pipeline(identity, o);
  for (const Row& row : rows) {
    const FrameCodec codec(row.encoding, row.quality > 0 ? row.quality : 85);
    std::vector<uint8_t> lb, rb;
    std::vector<double> enc, dec;
    cv::Mat l = aloe.left, r = aloe.right;
    for (int i = 0; i < 15; ++i) {
      const auto t0 = Clock::now();
      codec.encode(aloe.left, lb);
      codec.encode(aloe.right, rb);
      const auto t1 = Clock::now();
      if (row.encoding != FrameEncoding::kRaw) {
        l = FrameCodec::decode(lb.data(), lb.size(), aloe.left.cols, aloe.left.rows, "left");
        r = FrameCodec::decode(rb.data(), rb.size(), aloe.left.cols, aloe.left.rows, "right");
      }
      const auto t2 = Clock::now();
      enc.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      dec.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    }
    const StereoResult& res = pipeline.process(l, r);
    const AccuracyFigures f = evaluate_matches(res.matches, res.contour_pixels, aloe.truth);
    std::printf("| %s | %zu | %.2f | %.2f | %.1f %% | %.1f %% | %.2f %% | %.2f px |\n", row.name,
                lb.size() + rb.size(), median(enc), median(dec), 100 * f.matched_share(),
                100 * f.within_share(), 100 * f.gross_share(), f.mean_abs_error);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"stereo-accuracy: accuracy of the stereo matcher on Aloe and synthetic scenes"};
  std::string data = "/usr/share/doc/opencv-doc/examples/data";
  int width = 640;
  int max_disparity = 127;
  app.add_option("--data-dir", data, "folder with aloeL.jpg, aloeR.jpg, aloeGT.png")
      ->capture_default_str();
  app.add_option("--width", width, "width the Aloe pair is scaled to")
      ->check(pmesh::validation::checked(pmesh::validation::Range::closed(64, 8192)))
      ->capture_default_str();
  app.add_option("--max-disparity", max_disparity, "largest disparity searched")
      ->check(pmesh::validation::checked(pmesh::validation::Range::closed(1, 1023)))
      ->capture_default_str();
  bool periodic_only = false, compression_only = false;
  app.add_flag("--compression-only", compression_only, "only the compressed-frame table");
  float uniqueness = kBestUniqueness;
  app.add_option("--uniqueness", uniqueness, "uniqueness margin of the best modes, percent")
      ->check(pmesh::validation::checked(pmesh::validation::Range::closed(0, 1000, "%")))
      ->capture_default_str();
  app.add_flag("--periodic-only", periodic_only, "only the repetitive-texture scenes");
  CLI11_PARSE(app, argc, argv);
  try {
    g_uniqueness = uniqueness;
    if (periodic_only) {
      periodic_table(max_disparity, uniqueness);
      return 0;
    }
    const MiddleburyPair aloe =
        load_middlebury(data + "/aloeL.jpg", data + "/aloeR.jpg", data + "/aloeGT.png", width);
    if (compression_only) {
      compression_table(
          aloe, StereoCalibration::rectified(aloe.left.size(), 500, 0.1, aloe.left.cols / 2.0,
                                             aloe.left.rows / 2.0));
      return 0;
    }
    std::printf("Aloe at %dx%d (scale %.4f), disparities 0..%d\n", aloe.left.cols, aloe.left.rows,
                aloe.scale, max_disparity);
    const StereoCalibration identity = StereoCalibration::rectified(
        aloe.left.size(), 500, 0.1, aloe.left.cols / 2.0, aloe.left.rows / 2.0);
    // Dense matchers once; each mode is compared with them on its own contour pixels.
    const int num = ((max_disparity + 1 + 15) / 16) * 16;
    cv::Mat d16;
    auto bm = cv::StereoBM::create(num, 15);
    bm->compute(aloe.left, aloe.right, d16);
    const cv::Mat bm_disp = dense_to_float(d16);
    auto sgbm = cv::StereoSGBM::create(0, num, 5, 8 * 25, 32 * 25, 1, 0, 10, 100, 2,
                                       cv::StereoSGBM::MODE_SGBM);
    sgbm->compute(aloe.left, aloe.right, d16);
    const cv::Mat sgbm_disp = dense_to_float(d16);
    for (const Mode& mode : kModes) {
      PipelineOptions o;
      o.matcher.max_disparity = max_disparity;
      set_mode(mode, o);
      StereoPipeline pipeline(identity, o);
      const StereoResult& r = pipeline.process(aloe.left, aloe.right);
      std::printf("%s\n", mode.name);
      print("contour matcher", evaluate_matches(r.matches, r.contour_pixels, aloe.truth));
      print("StereoBM (15x15), same contour pixels",
            evaluate_dense(bm_disp, r.contour_pixels, aloe.truth));
      print("StereoSGBM (5x5), same contour pixels",
            evaluate_dense(sgbm_disp, r.contour_pixels, aloe.truth));
      std::vector<cv::Point> matched;
      for (const Match& m : r.matches)
        matched.emplace_back(m.x, m.y);
      print("StereoBM on the matched pixels only", evaluate_dense(bm_disp, matched, aloe.truth));
      print("StereoSGBM on the matched pixels only",
            evaluate_dense(sgbm_disp, matched, aloe.truth));
    }

    std::printf(
        "\nFront distance on synthetic box scenes (f 400 px, baseline 0.12 m, 640x480, "
        "wall at 6 m, camera 0.4 m high, 0.1 m forward):\n");
    for (const Mode& mode : kModes) {
      std::printf("  %-40s", mode.name);
      double worst = 0;
      for (double distance : {0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0}) {
        SyntheticScene scene;
        PipelineOptions o;
        set_mode(mode, o);
        const double z = distance - o.mount.forward_m;
        // A box 0.5 m wide standing on the floor, 0.5 m tall (camera y points down).
        scene.boxes.push_back({-0.25, 0.25, o.mount.height_m - 0.5, o.mount.height_m, z, {}});
        const SyntheticPair pair = render_scene(scene);
        StereoPipeline pipeline(pair.calibration, o);
        const StereoResult& r = pipeline.process(pair.left, pair.right);
        if (!r.front.obstacle) {
          std::printf(" %.2fm: none", distance);
          worst = 1e9;
          continue;
        }
        const double err = (r.front.distance_m - distance) / distance;
        worst = std::max(worst, std::abs(err));
        std::printf(" %.2fm:%+.1f%%", distance, 100 * err);
      }
      std::printf("  (worst %.1f%%)\n", 100 * worst);
    }
    periodic_table(max_disparity, uniqueness);
    compression_table(aloe, identity);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stereo-accuracy: %s\n", e.what());
    return 1;
  }
}
