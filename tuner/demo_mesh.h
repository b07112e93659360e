// The README's demo mesh: a procedural shape with smooth and rough regions, so the tuner has
// something to decide (rough regions mask quantization noise, smooth ones reveal it).
#pragma once

#include <cstdint>

#include "core/mesh.h"

namespace jt::tuner {

struct DemoMeshOptions {
  int subdivisions = 5;       // icosphere levels: 20·4^n triangles (5 → 20,480)
  double band_height = 0.35;  // half-height of the rough band around the equator (unit radius)
  double roughness = 0.035;   // amplitude of the band's bumps, as a fraction of the radius
  std::uint32_t seed = 7;     // the bumps are a hash of position and seed: same seed, same mesh
};

// A unit-radius blob: a sphere with a few smooth low-frequency lobes, and a band of fine random
// bumps around its equator that fades out smoothly towards the poles.
Mesh make_demo_mesh(const DemoMeshOptions& options = {});

}  // namespace jt::tuner
