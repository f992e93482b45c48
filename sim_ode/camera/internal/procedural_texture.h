// Procedural surface textures for the renderer: staggered "bricks" of random grey at three scales,
// a function of surface coordinates in metres and a per-surface seed, computed analytically per
// pixel (no texture memory, crisp at any distance, the same on every frame and in both cameras).
// Their vertical edges are what the stereo matcher locks on to.
#pragma once

#include <cstdint>

namespace pmesh::sim::internal {

inline uint32_t hash32(uint32_t x) {
  // A well-mixed 32-bit integer hash (xorshift-multiply finaliser).
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

inline uint32_t hash3(uint32_t seed, int32_t i, int32_t j) {
  return hash32(seed ^ (static_cast<uint32_t>(i) * 0x9E3779B1U) ^
                (static_cast<uint32_t>(j) * 0x85EBCA77U));
}

inline float unit(uint32_t h) {
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

inline int32_t floor_int(float x) {
  const int32_t i = static_cast<int32_t>(x);
  return i - (x < static_cast<float>(i));
}

struct TextureScale {
  float inv_u, inv_v;    // 1 / cell size along u and v, coarse layer
  float inv_u2, inv_v2;  // fine layer
  float coarse_weight;   // share of the coarse layer; the fine one gets the rest
};

// The fine layer (grain) is the same on every surface: cells of about a centimetre, so that a
// matcher's window sees more than one flat cell edge even close up (flat cells with one step
// edge look alike to a normalised correlation wherever the step is).
constexpr float kGrainInvU = 1 / 0.011f, kGrainInvV = 1 / 0.009f, kGrainWeight = 0.15f;

// Brightness 0..1 at surface coordinates (u, v) metres.
inline float brick_texture(uint32_t seed, float u, float v, const TextureScale& s) {
  const int32_t row = floor_int(v * s.inv_v);
  const float shift = unit(hash3(seed, 0x51ed, row));  // stagger each row like a brick wall
  const int32_t col = floor_int(u * s.inv_u + shift);
  const float coarse = unit(hash3(seed, col, row));
  const int32_t row2 = floor_int(v * s.inv_v2);
  const float shift2 = unit(hash3(seed ^ 0xa5a5a5a5U, 0x2c1b, row2));
  const int32_t col2 = floor_int(u * s.inv_u2 + shift2);
  const float middle = unit(hash3(seed ^ 0x3c6ef372U, col2, row2));
  const int32_t row3 = floor_int(v * kGrainInvV);
  const int32_t col3 = floor_int(u * kGrainInvU + 0.5f * static_cast<float>(row3 & 1));
  const float grain = unit(hash3(seed ^ 0x1b873593U, col3, row3));
  return (1 - kGrainWeight) * (s.coarse_weight * coarse + (1 - s.coarse_weight) * middle) +
         kGrainWeight * grain;
}

}  // namespace pmesh::sim::internal
