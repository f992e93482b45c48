// StereoFramePublisher: the DDS side of the simulated camera: turns a rendered pair into a
// StereoFrame sample (camera key, exposure stamp, encoding, the images borrowed, not copied, or
// compressed to JPEG or PNG as a real camera on a wireless link would send them) and writes it
// with the camera-frame QoS. Thin by design; the rendering is SimCamera's.
#pragma once

#include <optional>
#include <string>

#include "StereoFrame.h"
#include "idl/runtime/participant.h"
#include "idl/runtime/writer.h"
#include "services/stereo_depth/frame_codec.h"
#include "sim_ode/camera/sim_camera.h"

namespace pmesh::sim {

// Fills a StereoFrame from a rendered pair; the sample points into `images`, which must outlive
// the write. Throws std::invalid_argument for images that are not continuous 8-bit pairs.
void fill_stereo_frame(const StereoImages& images, const std::string& camera,
                       pmesh_StereoFrame& out);

class StereoFramePublisher {
 public:
  // `codec`: none sends the rendered rows; a JPEG or PNG codec sends each image compressed.
  StereoFramePublisher(Participant& participant, std::string camera,
                       std::optional<stereo::FrameCodec> codec = std::nullopt)
      : writer_(participant), camera_(std::move(camera)), codec_(std::move(codec)) {}
  void publish(const StereoImages& images);  // safe to call from the camera's worker thread
  const Writer<pmesh_StereoFrame>& writer() const { return writer_; }

 private:
  Writer<pmesh_StereoFrame> writer_;
  std::string camera_;
  std::optional<stereo::FrameCodec> codec_;
};

}  // namespace pmesh::sim
