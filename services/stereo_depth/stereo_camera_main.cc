// stereo-camera: a real stereo camera (two devices, or one side-by-side device), a video file or
// an image sequence in, StereoFrame out (raw, JPEG or PNG).
#include <CLI/CLI.hpp>

#include "idl/service/service_context.h"
#include "idl/validation/cli_checks.h"
#include "services/stereo_depth/stereo_camera_publisher.h"

int main(int argc, char** argv) {
  using namespace pmesh::stereo;
  using pmesh::validation::checked;
  using pmesh::validation::Range;
  pmesh::CommonOptions common;
  StereoCameraConfig config;
  CLI::App app{"stereo-camera: stereo camera or files -> StereoFrame"};
  pmesh::add_common_options(app, common, "stereo-camera");
  app.add_option("--left", config.capture.left,
                 "left source: device index, device path, GStreamer/FFmpeg string, video file or "
                 "image sequence (left_%03d.png); with --side-by-side the one source")
      ->required();
  app.add_option("--right", config.capture.right, "right source");
  app.add_flag("--side-by-side", config.capture.side_by_side,
               "--left delivers both images in one frame, left half first");
  app.add_option("--width", config.capture.size.width,
                 "image width (with --height): asked of a camera; a source of another size of the "
                 "same aspect ratio is scaled to it, one of another is sent as it is (DEGRADED)")
      ->check(checked(Range::closed(0, 8192, "pixels")));
  app.add_option("--height", config.capture.size.height, "image height (with --width)")
      ->check(checked(Range::closed(0, 8192, "pixels")));
  app.add_option("--rate", config.rate_hz, "frames per second (asked of a camera; files paced)")
      ->check(checked(Range::above(0, 240, "Hz")))
      ->capture_default_str();
  app.add_flag("--loop", config.capture.loop, "files and sequences start again at their end");
  app.add_option("--camera", config.camera, "StereoFrame camera key")->capture_default_str();
  std::string encoding = "raw";
  app.add_option("--encoding", encoding, "raw, jpeg or png")
      ->check(CLI::IsMember({"raw", "jpeg", "png"}))
      ->capture_default_str();
  app.add_option("--quality", config.jpeg_quality, "JPEG quality 1..100")
      ->check(checked(Range::closed(1, 100)))
      ->capture_default_str();
  app.add_flag("--gray", config.gray, "send gray images");
  app.add_option("--frames", config.max_frames, "stop after this many frames (0: never)")
      ->check(checked(Range::closed(0, 1e12)));
  CLI11_PARSE(app, argc, argv);
  config.encoding = parse_frame_encoding(encoding);
  config.capture.rate_hz = config.rate_hz;
  if (config.capture.side_by_side != config.capture.right.empty()) {
    std::fprintf(stderr, "stereo-camera: give --left and --right, or --left with --side-by-side\n");
    return 2;
  }
  if ((config.capture.size.width > 0) != (config.capture.size.height > 0)) {
    std::fprintf(stderr, "stereo-camera: give --width and --height together\n");
    return 2;
  }
  return pmesh::run_service("stereo-camera", common, [&](pmesh::ServiceContext& ctx) {
    StereoCameraPublisher publisher(ctx, config);
    return publisher.run();
  });
}
