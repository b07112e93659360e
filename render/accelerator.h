// The Embree 3 scene over a render::Scene's triangles. It owns copies of the vertex and index data it
// was built from, so it stays valid however the Scene that holds it is moved or copied.
#pragma once

#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

#include "render/scene.h"

namespace jt::render {

struct Accelerator {
  RTCScene scene = nullptr;
  std::vector<float> vertices;         // x y z per vertex, plus the padding Embree reads past the end
  std::vector<std::uint32_t> indices;  // 3 per triangle, Scene::triangles order
  std::size_t single_sided = 0;        // geometry 0: triangles [0, single_sided); geometry 1 the rest

  Accelerator() = default;
  Accelerator(const Accelerator&) = delete;
  Accelerator& operator=(const Accelerator&) = delete;
  ~Accelerator();

  // The Scene::triangles index of an Embree hit.
  std::uint32_t triangle(unsigned geom_id, unsigned prim_id) const {
    return geom_id == 0 ? prim_id : std::uint32_t(single_sided) + prim_id;
  }
};

// Builds s.accel. Throws std::runtime_error when Embree fails (out of memory).
void build_accelerator(Scene& s);

// Closest hits of `n` rays; single-sided triangles seen from behind are passed through, as glTF's
// back-face culling asks. Rays are independent: each result depends on its ray alone.
void intersect(const Accelerator& accel, RTCRayHit* rays, unsigned n);

}  // namespace jt::render
