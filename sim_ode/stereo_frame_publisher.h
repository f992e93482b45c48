// StereoFramePublisher: the DDS side of the simulated camera: turns a rendered pair into a
// StereoFrame sample (camera key, exposure stamp, encoding, the images borrowed, not copied) and
// writes it with the camera-frame QoS. Thin by design; the rendering is SimCamera's.
#pragma once

#include <string>

#include "StereoFrame.h"
#include "idl/runtime/participant.h"
#include "idl/runtime/writer.h"
#include "sim_ode/camera/sim_camera.h"

namespace pmesh::sim {

// Fills a StereoFrame from a rendered pair; the sample points into `images`, which must outlive
// the write. Throws std::invalid_argument for images that are not continuous 8-bit pairs.
void fill_stereo_frame(const StereoImages& images, const std::string& camera,
                       pmesh_StereoFrame& out);

class StereoFramePublisher {
 public:
  StereoFramePublisher(Participant& participant, std::string camera)
      : writer_(participant), camera_(std::move(camera)) {}
  void publish(const StereoImages& images);  // safe to call from the camera's worker thread
  const Writer<pmesh_StereoFrame>& writer() const { return writer_; }

 private:
  Writer<pmesh_StereoFrame> writer_;
  std::string camera_;
};

}  // namespace pmesh::sim
