// SceneRenderer: draws a world (floor, walls, boxes, cylinders) as one pinhole camera sees it, on
// the CPU. Every pixel's ray (from the camera's ray table, so lens distortion costs nothing per
// frame) is cast analytically against the floor and the primitives that can cover its tile of
// the image (their image bounds are computed once per frame). Each surface has a procedural
// texture of its own and Lambert shading under one fixed light; optional Gaussian noise comes from
// a table drawn once from the seed, so a frame is a pure function of the pose, the seed and the
// frame's noise key.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

#include "sim_ode/camera/internal/procedural_texture.h"
#include "sim_ode/camera/pinhole_camera.h"
#include "sim_ode/camera/pose3.h"
#include "sim_ode/world_spec.h"

namespace pmesh::sim {

enum class PixelFormat { Mono8, Bgr8 };

struct RenderOptions {
  uint64_t seed = 1;          // textures are fixed; the seed picks the noise
  double noise_stddev = 1.0;  // grey levels; 0: no noise
};

class SceneRenderer {
 public:
  // Values of the optional id image: the sky, the floor, then 1 + the index of a primitive in
  // the world's boxes (walls first), then 1 + boxes.size() + the index of a cylinder.
  static constexpr int16_t kSky = -1;
  static constexpr int16_t kFloor = 0;

  explicit SceneRenderer(const WorldSpec& world, RenderOptions options = {});

  // Renders into `out` (allocated as CV_8UC1 or CV_8UC3 BGR, the camera's size). `camera_in_world`
  // takes the camera frame (x right, y down, z forward) into the world frame. `noise_key` selects
  // the noise (give each image its own). `ids`, when given, gets what each pixel shows (CV_16SC1).
  void render(const PinholeCamera& camera, const Pose3& camera_in_world, uint64_t noise_key,
              PixelFormat format, cv::Mat& out, cv::Mat* ids = nullptr) const;

  std::size_t primitive_count() const { return prims_.size(); }

 private:
  struct Primitive {
    bool cylinder = false;
    float cx = 0, cy = 0;  // footprint centre, world
    float cos_yaw = 1, sin_yaw = 0;
    float hx = 0, hy = 0;  // box half sizes; cylinders: radius in hx
    float height = 0;
    float albedo = 1;
    float tint[3] = {1, 1, 1};  // B, G, R
    float face_shade[5] = {};   // boxes: +x, -x, +y, -y, top
    uint32_t seed = 0;
    internal::TextureScale texture{};
  };
  struct FrameData;  // per-frame, per-primitive data (see the .cc)

  RenderOptions options_;
  std::vector<Primitive> prims_;
  std::vector<float> noise_;  // N(0, stddev) samples, a power of two of them
  float light_[3];
  float floor_shade_;
  internal::TextureScale floor_texture_;
};

}  // namespace pmesh::sim
