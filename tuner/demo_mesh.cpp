#include "tuner/demo_mesh.h"

#include <cmath>

#include "core/primitives.h"

namespace jt::tuner {

namespace {

// Integer hash (a murmur-style finalizer): deterministic across platforms, unlike std::hash or
// <random> distributions, so the demo mesh is byte-identical everywhere.
std::uint32_t hash3(std::int32_t x, std::int32_t y, std::int32_t z, std::uint32_t seed) {
  std::uint32_t h = seed * 0x9E3779B9u;
  h ^= static_cast<std::uint32_t>(x) * 0x85EBCA6Bu;
  h = (h << 13) | (h >> 19);
  h ^= static_cast<std::uint32_t>(y) * 0xC2B2AE35u;
  h = (h << 13) | (h >> 19);
  h ^= static_cast<std::uint32_t>(z) * 0x27D4EB2Fu;
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  return h;
}

double lattice_value(std::int32_t x, std::int32_t y, std::int32_t z, std::uint32_t seed) {
  return hash3(x, y, z, seed) / 4294967295.0 * 2.0 - 1.0;
}

double smoothstep(double t) { return t * t * (3.0 - 2.0 * t); }

// Trilinear value noise in [-1, 1]: continuous, so the bumps are a surface rather than per-vertex
// jitter that would depend on the tessellation.
double value_noise(const Vec3& p, std::uint32_t seed) {
  const Vec3 f = p.array().floor();
  const auto x0 = static_cast<std::int32_t>(f.x()), y0 = static_cast<std::int32_t>(f.y()),
             z0 = static_cast<std::int32_t>(f.z());
  const double tx = smoothstep(p.x() - f.x()), ty = smoothstep(p.y() - f.y()), tz = smoothstep(p.z() - f.z());
  double result = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const int dx = corner & 1, dy = (corner >> 1) & 1, dz = (corner >> 2) & 1;
    const double w = (dx ? tx : 1 - tx) * (dy ? ty : 1 - ty) * (dz ? tz : 1 - tz);
    result += w * lattice_value(x0 + dx, y0 + dy, z0 + dz, seed);
  }
  return result;
}

}  // namespace

Mesh make_demo_mesh(const DemoMeshOptions& options) {
  Mesh mesh = make_icosphere(1.0, options.subdivisions);
  for (Vec3& p : mesh.positions) {
    const Vec3 n = p.normalized();
    // Smooth lobes: a few low-order angular terms, so the smooth region is curved, not a sphere
    // whose curvature is constant everywhere.
    const double lobes = 0.12 * n.x() * n.y() + 0.08 * (n.z() * n.z() - 0.33) +
                         0.05 * std::sin(3.0 * n.x()) * std::cos(2.0 * n.z());
    // Two octaves of noise at a frequency of several cycles per radius, well above what the lobes
    // carry, faded in by a smooth window around the equator.
    const double bumps = value_noise(n * 14.0, options.seed) + 0.5 * value_noise(n * 29.0, options.seed + 1);
    const double band = std::fabs(n.z()) / std::max(options.band_height, 1e-9);
    const double window = band >= 1.0 ? 0.0 : 1.0 - smoothstep(band);
    p = n * (1.0 + lobes + options.roughness * window * bumps);
  }
  return mesh;
}

}  // namespace jt::tuner
