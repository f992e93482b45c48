// stereo-calibrate: chessboard image pairs in, one OpenCV YAML stereo calibration out.
#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>

#include "idl/validation/cli_checks.h"
#include "services/stereo_depth/chessboard_calibrator.h"

int main(int argc, char** argv) {
  using namespace pmesh::stereo;
  using pmesh::validation::checked;
  using pmesh::validation::Range;
  CLI::App app{
      "stereo-calibrate: stereo calibration (Zhang) and rectification (Bouguet) from chessboard "
      "pairs"};
  std::string list, left_glob, right_glob, output = "stereo_calibration.yml";
  CalibrationInput input;
  app.add_option("--list", list,
                 "OpenCV image list alternating left and right (like stereo_calib.xml)");
  app.add_option("--left-glob", left_glob, "left images, e.g. 'data/left*.jpg' (sorted)");
  app.add_option("--right-glob", right_glob, "right images, e.g. 'data/right*.jpg' (sorted)");
  app.add_option("--board-width", input.board.width, "inner corners per row")
      ->check(checked(Range::closed(2, 100)))
      ->capture_default_str();
  app.add_option("--board-height", input.board.height, "inner corners per column")
      ->check(checked(Range::closed(2, 100)))
      ->capture_default_str();
  app.add_option("--square-size", input.square_size_m, "chessboard square size, metres")
      ->check(checked(Range::above(0, 1, "m")))
      ->capture_default_str();
  app.add_option("--alpha", input.alpha,
                 "rectification free scaling, 0 (valid pixels only) to 1 (all)")
      ->check(checked(Range::closed(0, 1)))
      ->capture_default_str();
  app.add_option("-o,--output", output, "calibration file to write (OpenCV YAML)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    if (!list.empty()) {
      input.pairs = read_image_list(list);
    } else if (!left_glob.empty() && !right_glob.empty()) {
      std::vector<cv::String> l, r;
      cv::glob(left_glob, l, false);
      cv::glob(right_glob, r, false);
      std::sort(l.begin(), l.end());
      std::sort(r.begin(), r.end());
      if (l.size() != r.size()) {
        std::fprintf(stderr, "stereo-calibrate: %zu left images but %zu right images\n", l.size(),
                     r.size());
        return 1;
      }
      for (std::size_t i = 0; i < l.size(); ++i)
        input.pairs.push_back({l[i], r[i]});
    } else {
      std::fprintf(stderr, "stereo-calibrate: give --list, or both --left-glob and --right-glob\n");
      return 1;
    }
    const CalibrationReport report = calibrate_stereo(input);
    report.calibration.save(output);
    std::printf("pairs: %zu given, %d used\n", report.pairs.size(), report.used_pairs());
    for (const PairReport& p : report.pairs) {
      if (p.used) {
        std::printf("  %s | %s: RMS %.3f px\n", p.pair.left.c_str(), p.pair.right.c_str(),
                    p.rms_px);
      } else {
        std::printf("  %s | %s: rejected: %s\n", p.pair.left.c_str(), p.pair.right.c_str(),
                    p.reason.c_str());
      }
    }
    std::printf("single-camera RMS: left %.3f px, right %.3f px\n", report.left_rms_px,
                report.right_rms_px);
    std::printf("stereo RMS reprojection error: %.3f px\n", report.rms_px);
    std::printf("average epipolar error after rectification: %.3f px\n", report.epipolar_error_px);
    std::printf("baseline %.4f m, rectified focal length %.1f px\n",
                report.calibration.baseline_m(), report.calibration.focal_px());
    std::printf("wrote %s\n", output.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stereo-calibrate: %s\n", e.what());
    return 1;
  }
}
