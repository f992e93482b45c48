#include "sim_ode/camera/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace pmesh::sim {
namespace {

using internal::brick_texture;
using internal::hash32;

constexpr int kNoiseBits = 18;
constexpr float kAmbient = 0.45f;
constexpr float kDiffuse = 0.55f;
constexpr float kSkyGrey = 205.0f;
constexpr float kNear = 0.01f;  // metres: the nearest a surface can be to the optical centre

uint32_t name_seed(const std::string& name, std::size_t index) {
  uint32_t h = 2166136261U;  // FNV-1a: a stable seed from the obstacle's name
  for (char c : name)
    h = (h ^ static_cast<uint8_t>(c)) * 16777619U;
  return hash32(h ^ static_cast<uint32_t>(index * 0x9E3779B1U));
}

float shade_of(const float n[3], const float light[3]) {
  return kAmbient + kDiffuse * std::max(0.0f, n[0] * light[0] + n[1] * light[1] + n[2] * light[2]);
}

// A cheap atan2 (error below 0.005 rad), for the cylinders' texture coordinate: it only has to be
// the same function everywhere.
float fast_atan2(float y, float x) {
  const float ax = std::abs(x), ay = std::abs(y);
  const float mx = std::max(ax, ay), mn = std::min(ax, ay);
  if (mx == 0) return 0;
  const float a = mn / mx;
  const float s = a * a;
  float r = ((-0.0464964749f * s + 0.15931422f) * s - 0.327622764f) * s * a + a;
  if (ay > ax) r = 1.57079637f - r;
  if (x < 0) r = 3.14159274f - r;
  return y < 0 ? -r : r;
}

inline uint8_t to_byte(float v) {
  return static_cast<uint8_t>(std::clamp(v + 0.5f, 0.0f, 255.0f));
}

}  // namespace

// Per primitive, for one frame: the camera's origin in the primitive's footprint frame and the
// bounds of its image (normalised coordinates) for culling.
struct SceneRenderer::FrameData {
  float ox, oy;
  float x0, x1, y0, y1;
  bool visible;
};

SceneRenderer::SceneRenderer(const WorldSpec& world, RenderOptions options) : options_(options) {
  const float l[3] = {0.35f, 0.55f, 0.76f};  // a light high above, ahead and to the left
  const float norm = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
  for (int i = 0; i < 3; ++i)
    light_[i] = l[i] / norm;
  floor_shade_ = kAmbient + kDiffuse * light_[2];
  floor_texture_ = {1 / 0.30f, 1 / 0.30f, 1 / 0.05f, 1 / 0.05f, 0.7f};

  std::size_t index = 0;
  for (const BoxSpec& b : world.boxes) {
    Primitive p;
    p.cx = static_cast<float>(b.x);
    p.cy = static_cast<float>(b.y);
    p.cos_yaw = static_cast<float>(std::cos(b.yaw));
    p.sin_yaw = static_cast<float>(std::sin(b.yaw));
    p.hx = static_cast<float>(b.size_x / 2);
    p.hy = static_cast<float>(b.size_y / 2);
    p.height = static_cast<float>(b.height);
    const float c = p.cos_yaw, s = p.sin_yaw;
    const float normals[5][3] = {{c, s, 0}, {-c, -s, 0}, {-s, c, 0}, {s, -c, 0}, {0, 0, 1}};
    for (int f = 0; f < 5; ++f)
      p.face_shade[f] = shade_of(normals[f], light_);
    p.seed = name_seed(b.name, index++);
    p.texture = b.is_wall
                    ? internal::TextureScale{1 / 0.16f, 1 / 0.08f, 1 / 0.035f, 1 / 0.025f, 0.55f}
                    : internal::TextureScale{1 / 0.12f, 1 / 0.07f, 1 / 0.035f, 1 / 0.025f, 0.55f};
    prims_.push_back(p);
  }
  for (const CylinderSpec& cy : world.cylinders) {
    Primitive p;
    p.cylinder = true;
    p.cx = static_cast<float>(cy.x);
    p.cy = static_cast<float>(cy.y);
    p.hx = p.hy = static_cast<float>(cy.radius);
    p.height = static_cast<float>(cy.height);
    const float up[3] = {0, 0, 1};
    p.face_shade[4] = shade_of(up, light_);
    p.seed = name_seed(cy.name, index++);
    p.texture = {1 / 0.10f, 1 / 0.07f, 1 / 0.03f, 1 / 0.025f, 0.55f};
    prims_.push_back(p);
  }
  // Each surface its own albedo and colour, from its seed: neighbours differ at their silhouettes.
  for (Primitive& p : prims_) {
    const uint32_t h = hash32(p.seed ^ 0x85ebca6bU);
    p.albedo = 0.62f + 0.38f * internal::unit(h);
    for (int c = 0; c < 3; ++c)
      p.tint[c] = 0.75f + 0.5f * internal::unit(hash32(h + static_cast<uint32_t>(c) + 1));
  }

  if (options_.noise_stddev > 0) {
    std::mt19937_64 rng(options_.seed);
    std::normal_distribution<float> normal(0.0f, static_cast<float>(options_.noise_stddev));
    noise_.resize(std::size_t{1} << kNoiseBits);
    for (float& n : noise_)
      n = normal(rng);
  }
}

// Built twice, for AVX2 and for any x86-64, the loader picks the one the CPU runs (the stages
// below vectorise eight rays at a time with AVX2, four without).
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target_clones("avx2", "default")))
#endif
void SceneRenderer::render(const PinholeCamera& camera, const Pose3& camera_in_world,
                           uint64_t noise_key, PixelFormat format, cv::Mat& out,
                           cv::Mat* ids) const {
  const int width = camera.width(), height = camera.height();
  out.create(height, width, format == PixelFormat::Mono8 ? CV_8UC1 : CV_8UC3);
  if (ids) ids->create(height, width, CV_16SC1);

  const auto& Rw = camera_in_world.R;
  const float r[9] = {
      static_cast<float>(Rw[0]), static_cast<float>(Rw[1]), static_cast<float>(Rw[2]),
      static_cast<float>(Rw[3]), static_cast<float>(Rw[4]), static_cast<float>(Rw[5]),
      static_cast<float>(Rw[6]), static_cast<float>(Rw[7]), static_cast<float>(Rw[8])};
  const float ox = static_cast<float>(camera_in_world.t[0]);
  const float oy = static_cast<float>(camera_in_world.t[1]);
  const float oz = static_cast<float>(camera_in_world.t[2]);

  // Per primitive: where the camera is in its footprint frame, and the bounds of its image
  // (the box around it, clipped to the near plane, projected).
  const Pose3 world_to_camera = camera_in_world.inverse();
  std::vector<FrameData> frame(prims_.size());
  for (std::size_t k = 0; k < prims_.size(); ++k) {
    const Primitive& p = prims_[k];
    FrameData& f = frame[k];
    const float dx = ox - p.cx, dy = oy - p.cy;
    f.ox = p.cos_yaw * dx + p.sin_yaw * dy;
    f.oy = -p.sin_yaw * dx + p.cos_yaw * dy;
    Vec3 corners[8];
    for (int i = 0; i < 8; ++i) {
      const double lx = (i & 1) ^ ((i >> 1) & 1) ? p.hx : -p.hx;  // 0:-- 1:+- 2:++ 3:-+
      const double ly = (i & 2) ? p.hy : -p.hy;
      const double wx = p.cx + p.cos_yaw * lx - p.sin_yaw * ly;
      const double wy = p.cy + p.sin_yaw * lx + p.cos_yaw * ly;
      corners[i] = world_to_camera.apply({wx, wy, i < 4 ? 0.0 : p.height});
    }
    f.x0 = f.y0 = std::numeric_limits<float>::max();
    f.x1 = f.y1 = -std::numeric_limits<float>::max();
    f.visible = false;
    auto add = [&](const Vec3& c) {
      const float x = static_cast<float>(c[0] / c[2]), y = static_cast<float>(c[1] / c[2]);
      f.x0 = std::min(f.x0, x);
      f.x1 = std::max(f.x1, x);
      f.y0 = std::min(f.y0, y);
      f.y1 = std::max(f.y1, y);
      f.visible = true;
    };
    auto edge = [&](int a, int b) {
      const Vec3 &A = corners[a], &B = corners[b];
      const bool ina = A[2] >= kNear, inb = B[2] >= kNear;
      if (ina) add(A);
      if (ina != inb) {
        const double s = (kNear - A[2]) / (B[2] - A[2]);
        add({A[0] + s * (B[0] - A[0]), A[1] + s * (B[1] - A[1]), kNear});
      }
    };
    for (int i = 0; i < 4; ++i) {
      edge(i, (i + 1) % 4);
      edge((i + 1) % 4, i);
      edge(4 + i, 4 + (i + 1) % 4);
      edge(4 + (i + 1) % 4, 4 + i);
      edge(i, i + 4);
      edge(i + 4, i);
    }
  }

  const bool noisy = !noise_.empty();
  const uint32_t noise_mask = (1U << kNoiseBits) - 1;
  const uint32_t noise_start =
      hash32(static_cast<uint32_t>(noise_key) ^
             hash32(static_cast<uint32_t>(noise_key >> 32) ^ static_cast<uint32_t>(options_.seed)));
  const float* rays_x = camera.ray_x().data();
  const float* rays_y = camera.ray_y().data();
  std::vector<uint16_t> candidates;
  candidates.reserve(prims_.size());
  constexpr int kTile = PinholeCamera::kTile;
  const bool bgr = format == PixelFormat::Bgr8;

  // One row of one tile at a time, in stages over fixed-length arrays so that the compiler
  // vectorises them: rays, then each candidate primitive against all the span's rays, then
  // surface coordinates (scalar: it looks up the primitive hit), then texture and output.
  alignas(64) float dx[kTile], dy[kTile], dz[kTile], idz[kTile], best[kTile];
  alignas(64) int32_t hit[kTile], face[kTile];
  alignas(64) float tu[kTile], tv[kTile], inv_u[kTile], inv_v[kTile], inv_u2[kTile], inv_v2[kTile],
      weight[kTile], base[kTile], lo[kTile], hi[kTile], grey[kTile];
  alignas(64) uint32_t seed[kTile];
  alignas(64) float tint[3][kTile];
  const float floor_base = 255.0f * 0.8f * floor_shade_;

  for (int ty = 0; ty < camera.tiles_y(); ++ty) {
    for (int tx = 0; tx < camera.tiles_x(); ++tx) {
      const PinholeCamera::TileBounds& tb =
          camera.tiles()[static_cast<std::size_t>(ty) * camera.tiles_x() + tx];
      candidates.clear();
      for (std::size_t k = 0; k < prims_.size(); ++k) {
        const FrameData& f = frame[k];
        if (f.visible && tb.x0 <= f.x1 && tb.x1 >= f.x0 && tb.y0 <= f.y1 && tb.y1 >= f.y0)
          candidates.push_back(static_cast<uint16_t>(k));
      }
      const int u0 = tx * kTile;
      const int n = std::min(width, u0 + kTile) - u0;
      const int v_end = std::min(height, (ty + 1) * kTile);
      for (int v = ty * kTile; v < v_end; ++v) {
        const std::size_t row_index = static_cast<std::size_t>(v) * width + u0;
        // The ray table's rows are padded to whole tiles.
        const float* rxs = rays_x + static_cast<std::size_t>(v) * camera.ray_stride() + u0;
        const float* rys = rays_y + static_cast<std::size_t>(v) * camera.ray_stride() + u0;
        for (int j = 0; j < kTile; ++j) {
          const float rx = rxs[j], ry = rys[j];
          dx[j] = r[0] * rx + r[1] * ry + r[2];
          dy[j] = r[3] * rx + r[4] * ry + r[5];
          dz[j] = r[6] * rx + r[7] * ry + r[8];
          idz[j] = 1.0f / dz[j];
          const bool floor_hit = dz[j] < 0;
          best[j] = floor_hit ? -oz * idz[j] : std::numeric_limits<float>::infinity();
          hit[j] = floor_hit ? -1 : -2;  // -2 sky, -1 floor, >= 0 a primitive
          face[j] = 0;
        }
        for (const uint16_t k : candidates) {
          const Primitive& p = prims_[k];
          const FrameData& f = frame[k];
          const float c = p.cos_yaw, s = p.sin_yaw;
          const float z_low = -oz, z_high = p.height - oz;
          if (!p.cylinder) {
            const float ax0 = -p.hx - f.ox, ax1 = p.hx - f.ox;
            const float ay0 = -p.hy - f.oy, ay1 = p.hy - f.oy;
            for (int j = 0; j < kTile; ++j) {
              const float lx = c * dx[j] + s * dy[j];
              const float ly = -s * dx[j] + c * dy[j];
              const float ilx = 1.0f / lx, ily = 1.0f / ly;
              const float a = ax0 * ilx, b = ax1 * ilx;
              const float x0 = std::min(a, b), x1 = std::max(a, b);
              const float e = ay0 * ily, g = ay1 * ily;
              const float y0 = std::min(e, g), y1 = std::max(e, g);
              const float h0 = z_low * idz[j], h1 = z_high * idz[j];
              const float z0 = std::min(h0, h1), z1 = std::max(h0, h1);
              const float tn = std::max(x0, std::max(y0, z0));
              const float tf = std::min(x1, std::min(y1, z1));
              const bool take = (tn <= tf) & (tn > 0) & (tn < best[j]);
              const int32_t fx = lx > 0 ? 1 : 0, fy = ly > 0 ? 3 : 2;
              const int32_t which = tn == x0 ? fx : (tn == y0 ? fy : 4);
              best[j] = take ? tn : best[j];
              hit[j] = take ? static_cast<int32_t>(k) : hit[j];
              face[j] = take ? which : face[j];
            }
          } else {
            const float rr = p.hx * p.hx;
            const float cc = f.ox * f.ox + f.oy * f.oy - rr;
            if (cc <= 0) continue;  // the camera inside a cylinder's footprint sees nothing of it
            const float top_z = p.height;
            const float ox_c = f.ox, oy_c = f.oy;
            const int32_t kk = static_cast<int32_t>(k);
            for (int j = 0; j < kTile; ++j) {
              const float lx = dx[j], ly = dy[j];  // cylinders are not turned
              const float a = lx * lx + ly * ly;
              const float b = ox_c * lx + oy_c * ly;
              const float disc = b * b - a * cc;
              const float t = (-b - std::sqrt(std::max(disc, 0.0f))) / a;
              const float z = oz + t * dz[j];
              const bool side = (disc >= 0) & (a > 0) & (t > 0) & (z >= 0) & (z <= top_z);
              const float tt = z_high * idz[j];
              const float px = ox_c + tt * lx, py = oy_c + tt * ly;
              const bool top = !side && disc >= 0 && a > 0 && t > 0 && z > p.height && dz[j] < 0 &&
                               px * px + py * py <= rr;
              const float tc = side ? t : tt;
              const bool take = (side | top) & (tc < best[j]);
              best[j] = take ? tc : best[j];
              hit[j] = take ? kk : hit[j];
              const int32_t which = side ? 5 : 4;
              face[j] = take ? which : face[j];
            }
          }
        }
        // Surface coordinates, shading and texture parameters of what each ray hit.
        for (int j = 0; j < kTile; ++j) {
          const int32_t h = hit[j];
          const float t = best[j];
          if (h == -2) {
            tu[j] = tv[j] = 0;
            seed[j] = 0;
            inv_u[j] = inv_v[j] = inv_u2[j] = inv_v2[j] = weight[j] = 0;
            base[j] = 1;
            lo[j] = kSkyGrey;
            hi[j] = 0;
            tint[0][j] = tint[1][j] = tint[2][j] = 1;
            continue;
          }
          const internal::TextureScale* ts;
          if (h == -1) {
            tu[j] = ox + t * dx[j];
            tv[j] = oy + t * dy[j];
            seed[j] = 0x6a09e667U;
            ts = &floor_texture_;
            base[j] = floor_base;
            lo[j] = 0.55f;
            hi[j] = 0.45f;
            tint[0][j] = tint[1][j] = tint[2][j] = 1;
          } else {
            const Primitive& p = prims_[h];
            const FrameData& f = frame[h];
            const float lx = p.cos_yaw * dx[j] + p.sin_yaw * dy[j];
            const float ly = -p.sin_yaw * dx[j] + p.cos_yaw * dy[j];
            const float px = f.ox + t * lx, py = f.oy + t * ly, pz = oz + t * dz[j];
            float shade;
            switch (face[j]) {
              case 0:
                tu[j] = py, tv[j] = pz, shade = p.face_shade[0];
                break;
              case 1:
                tu[j] = -py, tv[j] = pz, shade = p.face_shade[1];
                break;
              case 2:
                tu[j] = -px, tv[j] = pz, shade = p.face_shade[2];
                break;
              case 3:
                tu[j] = px, tv[j] = pz, shade = p.face_shade[3];
                break;
              case 4:
                tu[j] = px, tv[j] = py, shade = p.face_shade[4];
                break;
              default: {
                const float inv_r = 1.0f / p.hx;
                tu[j] = fast_atan2(py, px) * p.hx;
                tv[j] = pz;
                shade =
                    kAmbient + kDiffuse * std::max(0.0f, (px * light_[0] + py * light_[1]) * inv_r);
              }
            }
            seed[j] = p.seed + static_cast<uint32_t>(face[j]) * 0x1000193U;
            ts = &p.texture;
            base[j] = 255.0f * p.albedo * shade;
            lo[j] = 0.22f;
            hi[j] = 0.78f;
            tint[0][j] = p.tint[0];
            tint[1][j] = p.tint[1];
            tint[2][j] = p.tint[2];
          }
          inv_u[j] = ts->inv_u;
          inv_v[j] = ts->inv_v;
          inv_u2[j] = ts->inv_u2;
          inv_v2[j] = ts->inv_v2;
          weight[j] = ts->coarse_weight;
        }
        for (int j = 0; j < kTile; ++j) {
          const internal::TextureScale ts{inv_u[j], inv_v[j], inv_u2[j], inv_v2[j], weight[j]};
          grey[j] = base[j] * (lo[j] + hi[j] * brick_texture(seed[j], tu[j], tv[j], ts));
        }
        const std::size_t noise_index = noise_start + row_index;
        uint8_t* out_row = out.ptr<uint8_t>(v) + (bgr ? 3 : 1) * u0;
        if (!bgr) {
          for (int j = 0; j < n; ++j) {
            const float noise = noisy ? noise_[(noise_index + j) & noise_mask] : 0.0f;
            out_row[j] = to_byte(grey[j] + noise);
          }
        } else {
          for (int j = 0; j < n; ++j) {
            const float noise = noisy ? noise_[(noise_index + j) & noise_mask] : 0.0f;
            out_row[3 * j] = to_byte(grey[j] * tint[0][j] + noise);
            out_row[3 * j + 1] = to_byte(grey[j] * tint[1][j] + noise);
            out_row[3 * j + 2] = to_byte(grey[j] * tint[2][j] + noise);
          }
        }
        if (ids) {
          int16_t* id_row = ids->ptr<int16_t>(v) + u0;
          for (int j = 0; j < n; ++j)
            id_row[j] = static_cast<int16_t>(hit[j] == -2 ? kSky : hit[j] + 1);
        }
      }
    }
  }
}

}  // namespace pmesh::sim
