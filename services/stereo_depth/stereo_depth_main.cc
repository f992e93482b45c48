// stereo-depth: the stereo obstacle detector service. StereoFrame (or image files, or two
// cameras) in, StereoObstacle out.
#include <CLI/CLI.hpp>

#include <cmath>
#include <vector>

#include "idl/service/service_context.h"
#include "idl/validation/cli_checks.h"
#include "services/stereo_depth/frame_source.h"
#include "services/stereo_depth/stereo_depth_service.h"
#include "services/stereo_depth/stereo_presets.h"

namespace {

using pmesh::validation::checked;
using pmesh::validation::Range;

// Options that pass their own ranges but not together; empty when consistent.
std::string inconsistency(const pmesh::stereo::PipelineOptions& p) {
  if (p.matcher.window % 2 == 0) return "--window must be odd";
  if (p.contours.element_size % 2 == 0) return "--morph-size must be odd";
  if (p.matcher.min_disparity >= p.matcher.max_disparity)
    return "--min-disparity must be below --max-disparity";
  if (p.contours.canny_low > p.contours.canny_high)
    return "--canny-low must not exceed --canny-high";
  if (!(p.front.roi_left < p.front.roi_right) || !(p.front.roi_top < p.front.roi_bottom))
    return "--roi: left must be below right and top below bottom";
  if (!(p.front.min_forward_m < p.front.max_forward_m))
    return "--max-range must be beyond the nearest range considered (" +
           std::to_string(p.front.min_forward_m) + " m)";
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace pmesh::stereo;
  pmesh::CommonOptions common;
  StereoDepthConfig config;
  PipelineOptions& p = config.pipeline;
  CLI::App app{"stereo-depth: contour stereo obstacle detector (StereoFrame -> StereoObstacle)"};
  pmesh::add_common_options(app, common, "stereo-depth");

  app.add_option("--calibration", config.calibration_path,
                 "stereo calibration (OpenCV YAML from stereo-calibrate)")
      ->required();
  std::string left, right, list;
  app.add_option("--left", left,
                 "left image file (with --right): process this pair instead of StereoFrame");
  app.add_option("--right", right, "right image file");
  app.add_option("--list", list,
                 "pairs to process: OpenCV image list (XML/YAML) or text 'left right' lines");
  app.add_flag("--loop", config.loop_files, "repeat the files forever");
  app.add_option("--rate", config.file_rate_hz, "frames per second from files")
      ->check(checked(Range::above(0, 1000, "Hz")))
      ->capture_default_str();
  app.add_option("--camera-left", config.camera_left,
                 "left camera (VideoCapture: index, device, GStreamer/FFmpeg string, video file, "
                 "image sequence like left_%03d.png), or the side-by-side one");
  app.add_option("--camera-right", config.camera_right, "right camera");
  app.add_flag("--side-by-side", config.side_by_side,
               "--camera-left delivers both images in one frame, left half first");
  app.add_option("--camera", config.camera, "only StereoFrame samples of this camera rig");
  app.add_option("--debug-dir", config.debug_dir,
                 "write rectified, morphology, contour and match images here");
  app.add_option("--debug-every", config.debug_every, "debug images for every n-th frame")
      ->check(checked(Range::closed(1, 1e6)))
      ->capture_default_str();
  app.add_option("--max-points", config.max_points, "3D points published per frame (<= 512)")
      ->check(checked(Range::closed(0, 512)))
      ->capture_default_str();

  std::string mode = "best";
  app.add_option(
         "--mode", mode,
         "matcher preset: published (raw cosine, exactly the paper), ncc (zero-mean windows), best "
         "(NCC + sub-pixel + left-right check + coarse-to-fine + no horizontal edges + uniqueness)")
      ->check(CLI::IsMember({"published", "ncc", "best"}))
      ->capture_default_str();
  bool no_warm_up = false;
  app.add_flag("--no-warm-up", no_warm_up,
               "skip the made-up frame run at start (then the first real frame pays the set-up)");
  float uniqueness = -1;
  app.add_option("--uniqueness", uniqueness,
                 "uniqueness margin, percent (0 off; default: the preset's, 100 in best)")
      ->check(checked(Range::closed(-1, 1000)));
  app.add_option("--window", p.matcher.window, "matching window N (odd)")
      ->check(checked(Range::closed(3, 63)))
      ->capture_default_str();
  app.add_option("--min-disparity", p.matcher.min_disparity)
      ->check(checked(Range::closed(0, 1023)))
      ->capture_default_str();
  p.nearest_m = 0.4;
  app.add_option(
         "--nearest", p.nearest_m,
         "nearest distance that matters (the camera's blind zone), m: the largest disparity "
         "searched is f B / this; nearer obstacles are reported too near to measure "
         "(0: use --max-disparity)")
      ->check(checked(Range::closed(0, 100, "m")))
      ->capture_default_str();
  app.add_option("--max-disparity", p.matcher.max_disparity, "with --nearest 0")
      ->check(checked(Range::closed(1, 1023)))
      ->capture_default_str();
  app.add_option("--threshold", p.matcher.threshold, "minimum best cosine")
      ->check(checked(Range::closed(-1, 1)))
      ->capture_default_str();
  app.add_option("--morph-shape", p.contours.element_shape, "0 rect, 1 cross, 2 ellipse")
      ->check(checked(Range::closed(0, 2)))
      ->capture_default_str();
  app.add_option("--morph-size", p.contours.element_size, "morphology element size (odd)")
      ->check(checked(Range::closed(1, 31)))
      ->capture_default_str();
  app.add_option("--opening", p.contours.opening_iterations, "opening iterations")
      ->check(checked(Range::closed(0, 20)))
      ->capture_default_str();
  app.add_option("--closing-repeats", p.contours.closing_repeats, "closings after the opening")
      ->check(checked(Range::closed(0, 20)))
      ->capture_default_str();
  app.add_option("--canny-low", p.contours.canny_low)
      ->check(checked(Range::closed(0, 10000)))
      ->capture_default_str();
  app.add_option("--canny-high", p.contours.canny_high)
      ->check(checked(Range::closed(0, 10000)))
      ->capture_default_str();
  double pitch_deg = 0;
  app.add_option("--camera-height", p.mount.height_m, "camera height above the floor, m")
      ->check(checked(Range::closed(0, 5, "m")))
      ->capture_default_str();
  app.add_option("--camera-forward", p.mount.forward_m, "camera ahead of the robot origin, m")
      ->check(checked(Range::closed(-2, 2, "m")))
      ->capture_default_str();
  app.add_option("--camera-lateral", p.mount.lateral_m,
                 "left camera left of the robot's centre line, m (the simulated rig: 0.06)")
      ->check(checked(Range::closed(-2, 2, "m")))
      ->capture_default_str();
  app.add_option("--camera-pitch", pitch_deg, "camera pitch, degrees, positive down")
      ->check(checked(Range::closed(-90, 90, "degrees")))
      ->capture_default_str();
  app.add_option("--max-range", p.front.max_forward_m, "ignore obstacles farther than this, m")
      ->check(checked(Range::above(0, 20, "m")))
      ->capture_default_str();
  std::vector<double> roi;
  app.add_option("--roi", roi,
                 "image region searched for the front obstacle: left top right bottom, fractions")
      ->expected(4)
      ->check(checked(Range::closed(0, 1)));
  app.add_option("--half-width", p.front.half_width_m, "front region half width, m")
      ->check(checked(Range::above(0, 10, "m")))
      ->capture_default_str();
  app.add_option("--min-cluster", p.front.min_cluster,
                 "points that must agree on the nearest disparity")
      ->check(checked(Range::closed(1, 10000)))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  p.mount.pitch_rad = pitch_deg * M_PI / 180.0;
  if (roi.size() == 4) {
    p.front.roi_left = roi[0];
    p.front.roi_top = roi[1];
    p.front.roi_right = roi[2];
    p.front.roi_bottom = roi[3];
  }
  apply_preset(mode, p);
  p.warm_up = !no_warm_up;
  if (uniqueness >= 0) p.matcher.uniqueness = uniqueness;
  if (const std::string why = inconsistency(p); !why.empty()) {
    std::fprintf(stderr, "stereo-depth: %s\n", why.c_str());
    return 2;
  }
  if (left.empty() != right.empty()) {
    std::fprintf(stderr, "stereo-depth: --left and --right go together\n");
    return 2;
  }
  if (!config.camera_left.empty() && config.side_by_side != config.camera_right.empty()) {
    std::fprintf(stderr,
                 "stereo-depth: --camera-left and --camera-right go together, or --camera-left "
                 "with --side-by-side\n");
    return 2;
  }
  return pmesh::run_service("stereo-depth", common, [&](pmesh::ServiceContext& ctx) {
    if (!left.empty()) config.files.push_back({left, right});
    if (!list.empty()) {
      const auto pairs = read_pair_list(list);
      config.files.insert(config.files.end(), pairs.begin(), pairs.end());
    }
    StereoDepthService service(ctx, config);
    return service.run();
  });
}
