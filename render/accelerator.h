// The Embree 3 scene over a render::Scene's triangles. It owns copies of the vertex and index data it
// was built from (and of what the alpha test reads), so it stays valid however the Scene that holds
// it is moved or copied.
#pragma once

#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "render/scene.h"

namespace jt::render {

// The BLEND surfaces one ray passes through, nearest first: the hits the alpha filter rejected so
// that traversal goes on to what is behind them. At most kMax are kept (the nearest); a triangle is
// listed once however often Embree offers it.
struct BlendLayers {
  static constexpr int kMax = 8;
  int count = 0;
  double t[kMax];  // ray parameter (in units of the ray direction's length), exact in double
  std::uint32_t triangle[kMax];
  float alpha[kMax];
  void clear() { count = 0; }
};

struct Accelerator {
  RTCScene scene = nullptr;
  std::vector<float> vertices;         // x y z per vertex, plus the padding Embree reads past the end
  std::vector<std::uint32_t> indices;  // 3 per triangle, Scene::triangles order
  // Geometry 0: triangles [0, single_sided); 1: [single_sided, first_alpha); 2: the rest.
  std::size_t single_sided = 0, first_alpha = 0;
  // What the alpha filter reads for triangle first_alpha + k: its material, and per corner its
  // base-colour UV and COLOR_0 alpha.
  std::shared_ptr<const MaterialSet> materials;
  std::vector<std::uint32_t> alpha_material;
  std::vector<std::array<Eigen::Vector2f, 3>> alpha_uv;
  std::vector<std::array<float, 3>> alpha_color;
  bool has_blend = false;  // some triangle is BLEND: rays need BlendLayers

  Accelerator() = default;
  Accelerator(const Accelerator&) = delete;
  Accelerator& operator=(const Accelerator&) = delete;
  ~Accelerator();

  // The Scene::triangles index of an Embree hit.
  std::uint32_t triangle(unsigned geom_id, unsigned prim_id) const {
    return geom_id == 0 ? prim_id : std::uint32_t(geom_id == 1 ? single_sided : first_alpha) + prim_id;
  }
};

// The hit of the ray org + t dir on triangle (p0, p1, p2), re-derived in double (Moller-Trumbore) so
// it does not depend on which of Embree's SIMD kernels found it: barycentrics (u at p1, v at p2)
// clamped into the triangle, and t. A degenerate triangle keeps the fallback barycentrics and t = 0.
struct ExactHit {
  double u = 0, v = 0, t = 0;
};
// Inline: it runs once per sample.
inline ExactHit exact_hit(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                          const Eigen::Vector3d& org, const Eigen::Vector3d& dir, double fallback_u,
                          double fallback_v) {
  ExactHit h;
  h.u = fallback_u;
  h.v = fallback_v;
  const Eigen::Vector3d e1 = p1 - p0, e2 = p2 - p0, pv = dir.cross(e2);
  const double det = e1.dot(pv);
  if (std::abs(det) > 1e-300) {
    const Eigen::Vector3d tv = org - p0, qv = tv.cross(e1);
    h.u = tv.dot(pv) / det;
    h.v = dir.dot(qv) / det;
    h.t = e2.dot(qv) / det;
  }
  h.u = std::clamp(h.u, 0.0, 1.0);
  h.v = std::clamp(h.v, 0.0, 1.0);
  if (h.u + h.v > 1.0) {
    const double k = 1.0 / (h.u + h.v);
    h.u *= k;
    h.v *= k;
  }
  return h;
}

// Builds the structure over s's triangles. Throws std::runtime_error when Embree fails (out of memory).
std::shared_ptr<const Accelerator> build_accelerator(const Scene& s);

struct AcceleratorSlot {
  std::once_flag built;
  std::shared_ptr<const Accelerator> accel;
};

// The scene's structure, built on the first call (thread-safe: concurrent first calls build it
// once). Throws std::invalid_argument for a scene build_scene did not make.
const Accelerator& ray_accelerator(const Scene& s);

// Closest hits of `n` rays; single-sided triangles seen from behind are passed through, as glTF's
// back-face culling asks, and so are MASK hits whose alpha is below the cutoff (glTF 2.0 §3.9.4).
// BLEND hits never end a ray: when `layers` is given (one per ray, indexed by the ray's `id`, each
// cleared by the caller) they are listed there, otherwise skipped. Rays are independent: each result
// depends on its ray alone.
void intersect(const Accelerator& accel, RTCRayHit* rays, unsigned n, BlendLayers* layers = nullptr);

// The alpha of a MASK or BLEND material at barycentrics (w1, w2) of alpha triangle k:
// baseColorFactor.a x base-colour texture alpha x COLOR_0 alpha.
float surface_alpha(const Accelerator& accel, std::size_t k, float w1, float w2);

}  // namespace jt::render
