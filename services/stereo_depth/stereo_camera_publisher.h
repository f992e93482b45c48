// StereoCameraPublisher: the DDS shell of stereo-camera. Reads pairs from a CaptureSource,
// encodes them (raw, JPEG or PNG) and publishes one StereoFrame per pair, stamped at capture.
// A camera that fails is reported in ServiceStatus (DEGRADED) and reopened by the source; so are
// images that cannot be the asked size.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "StereoFrame.h"
#include "idl/runtime/writer.h"
#include "idl/service/service_context.h"
#include "services/stereo_depth/capture_source.h"
#include "services/stereo_depth/frame_codec.h"

namespace pmesh::stereo {

struct StereoCameraConfig {
  CaptureConfig capture;
  std::string camera = "front";  // StereoFrame's camera key
  FrameEncoding encoding = FrameEncoding::kRaw;
  int jpeg_quality = 85;
  bool gray = false;        // convert to gray before encoding
  double rate_hz = 10;      // files and sequences are paced at this rate; cameras run at theirs
  uint64_t max_frames = 0;  // > 0: stop after this many frames
};

class StereoCameraPublisher {
 public:
  // `devices`: the capture devices (default cv::VideoCapture; a seam for tests).
  StereoCameraPublisher(ServiceContext& context, StereoCameraConfig config,
                        CaptureDeviceFactory devices = {});
  int run();

 private:
  void publish(const cv::Mat& left, const cv::Mat& right, int64_t stamp_ns);

  ServiceContext& context_;
  StereoCameraConfig config_;
  CaptureDeviceFactory devices_;
  FrameCodec codec_;
  Writer<pmesh_StereoFrame> writer_;
  std::vector<uint8_t> left_bytes_, right_bytes_;
  uint64_t seq_ = 0;
  uint64_t errors_ = 0;
};

}  // namespace pmesh::stereo
