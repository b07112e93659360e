#include "metric/classic/surface_sampling.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace jt::metric {
namespace {

// SplitMix64's finaliser: a cheap bijective mixer whose outputs pass as independent uniforms, so a
// sample's random numbers can be derived from its identity instead of from a shared generator state.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Uniform in [0, 1) from the top 53 bits.
double unit(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

}  // namespace

SurfaceSampler::SurfaceSampler(const Mesh& mesh, std::size_t total, std::uint64_t seed)
    : mesh_(&mesh), seed_(mix(seed)) {
  const std::size_t n = mesh.num_faces();
  if (n == 0) throw std::invalid_argument("surface sampling: the mesh has no faces");
  area_.resize(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 8192), [&](const auto& range) {
    for (std::size_t f = range.begin(); f != range.end(); ++f) area_[f] = face_area(mesh, f);
  });
  total_area_ = 0.0;
  for (double a : area_) total_area_ += a;  // serial: the same total, hence the same counts, every run
  if (!(total_area_ > 0.0) || !std::isfinite(total_area_))
    throw std::invalid_argument("surface sampling: the mesh has zero or non-finite surface area");
  offsets_.assign(n + 1, 0);
  const double per_area = static_cast<double>(total) / total_area_;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 8192), [&](const auto& range) {
    for (std::size_t f = range.begin(); f != range.end(); ++f)
      if (area_[f] > 0.0)
        offsets_[f + 1] =
            std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(area_[f] * per_area)));
  });
  for (std::size_t f = 0; f < n; ++f) offsets_[f + 1] += offsets_[f];
}

Vec3 SurfaceSampler::sample(std::size_t f, std::size_t k) const {
  // A randomly shifted rank-1 lattice (the R2 sequence, from the plastic number) inside each face
  // instead of independent points: each point is still uniform over the square, so the estimates
  // stay unbiased, but a face's points spread evenly, which lowers the variance of the RMS a lot
  // where few large faces carry most of it (simplified meshes with distant regions).
  constexpr double kG1 = 0.7548776662466927, kG2 = 0.5698402909980532;  // 1/φ₂, 1/φ₂²
  const std::uint64_t h = mix(seed_ ^ mix(f + 0x2545f4914f6cdd1dULL));
  const double step = static_cast<double>(k);
  double r1 = unit(h) + step * kG1, r2 = unit(mix(h)) + step * kG2;
  r1 -= std::floor(r1);
  r2 -= std::floor(r2);
  // Folding the unit square's upper triangle onto the lower one keeps the density uniform.
  if (r1 + r2 > 1.0) {
    r1 = 1.0 - r1;
    r2 = 1.0 - r2;
  }
  const Tri& t = mesh_->faces[f];
  const Vec3& a = mesh_->positions[t[0]];
  return a + r1 * (mesh_->positions[t[1]] - a) + r2 * (mesh_->positions[t[2]] - a);
}

std::size_t default_surface_samples(const Mesh& mesh) {
  const double diagonal = mesh.bbox().diagonal();
  if (!(diagonal > 0.0)) return kMinSamples;
  const double wanted = kSamplesPerDiagonal2 * surface_area(mesh) / (diagonal * diagonal);
  if (!std::isfinite(wanted)) return kMaxSamples;
  return std::clamp(static_cast<std::size_t>(wanted), kMinSamples, kMaxSamples);
}

}  // namespace jt::metric
