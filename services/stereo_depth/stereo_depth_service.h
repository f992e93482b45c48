// StereoDepthService: the DDS shell around StereoPipeline. It takes raw pairs from StereoFrame
// (or from files or two cameras), runs the pipeline and publishes one StereoObstacle per frame.
// Bad frames are logged and skipped; they never stop the service.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "StereoFrame.h"
#include "StereoObstacle.h"
#include "idl/runtime/writer.h"
#include "idl/service/service_context.h"
#include "services/stereo_depth/chessboard_calibrator.h"
#include "services/stereo_depth/frame_source.h"
#include "services/stereo_depth/stereo_pipeline.h"

namespace pmesh::stereo {

struct StereoDepthConfig {
  std::string calibration_path;
  PipelineOptions pipeline;
  std::string camera;            // only StereoFrame samples of this camera (empty: any)
  std::vector<ImagePair> files;  // non-empty: read these pairs instead of StereoFrame
  bool loop_files = false;
  double file_rate_hz = 5;
  // Non-empty: read a stereo camera instead of StereoFrame (capture_source.h: index, device,
  // GStreamer/FFmpeg string, video file, image sequence); right empty with side_by_side.
  std::string camera_left;
  std::string camera_right;
  bool side_by_side = false;
  std::string debug_dir;         // non-empty: write intermediate images there
  int debug_every = 1;           // every n-th frame
  std::size_t max_points = 512;  // points published per frame (the IDL's bound)
};

// Copies a StereoFrame's images into `left` and `right`; throws std::invalid_argument naming
// what is wrong (empty, encoding, step, lengths).
void decode_stereo_frame(const pmesh_StereoFrame& frame, cv::Mat& left, cv::Mat& right);

// Fills `out` from a pipeline result; `points` holds the published points (at most max_points,
// spread evenly over the region's points, nearest first) and must outlive the write.
void fill_obstacle(const StereoResult& result, uint64_t frame_seq, int64_t stamp_ns,
                   double processing_time_s, std::size_t max_points,
                   std::vector<pmesh_Point3>& points, pmesh_StereoObstacle& out);

class StereoDepthService {
 public:
  // Throws CalibrationError for a missing or bad calibration file.
  StereoDepthService(ServiceContext& context, StereoDepthConfig config);
  int run();

 private:
  // Processes one pair and publishes its result; logs and skips bad input.
  void handle(const cv::Mat& left, const cv::Mat& right, uint64_t frame_seq, int64_t stamp_ns,
              std::chrono::steady_clock::time_point received);
  int run_dds();
  int run_source(FrameSource& source, bool paced);

  ServiceContext& context_;
  StereoDepthConfig config_;
  StereoPipeline pipeline_;
  Writer<pmesh_StereoObstacle> writer_;
  std::vector<pmesh_Point3> points_;
  uint64_t frames_ = 0;
  uint64_t skipped_ = 0;
};

}  // namespace pmesh::stereo
