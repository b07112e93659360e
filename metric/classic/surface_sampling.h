// Seeded, area-uniform point samples of a triangle mesh's surface, generated face by face so the
// caller can consume them without storing them (METRO-style distance sampling).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh.h"

namespace jt::metric {

// Stratified sampling: face f gets n_f = max(1, round(total·A_f/A)) samples (none if it has no
// area), so the sum is about `total` plus one per face smaller than A/total. An area integral is then
// estimated face by face, Σ_f A_f · (mean over f's samples) / A, which is unbiased whatever the n_f.
// Giving every face at least one sample matters on scans with many tiny faces: with proportional
// counts alone such a face gets 0 or 1 sample at random, and where tiny faces are also far from the
// other surface (bunny against its qem_50 level) that made MRMS move by 1.2% between seeds.
class SurfaceSampler {
 public:
  // Throws std::invalid_argument on a mesh without faces or with zero total area.
  SurfaceSampler(const jt::Mesh& mesh, std::size_t total, std::uint64_t seed);

  std::size_t num_faces() const { return offsets_.size() - 1; }
  // Samples of face f are numbered offset(f) .. offset(f + 1) - 1 within all samples.
  std::size_t offset(std::size_t f) const { return offsets_[f]; }
  std::size_t count(std::size_t f) const { return offsets_[f + 1] - offsets_[f]; }
  std::size_t total() const { return offsets_.back(); }
  double area(std::size_t f) const { return area_[f]; }
  double total_area() const { return total_area_; }
  // The k-th sample of face f: uniform over the triangle, the face's samples evenly spread (a
  // randomly shifted lattice, so any k >= 0 is valid; count(f) is how many this sampler allots). A
  // pure function of (seed, f, k), so threads may generate samples in any order and get the same
  // points; another seed gives an independent lattice.
  jt::Vec3 sample(std::size_t f, std::size_t k) const;

 private:
  const jt::Mesh* mesh_;
  std::uint64_t seed_;
  std::vector<std::size_t> offsets_;  // num_faces + 1 prefix sums of the per-face counts
  std::vector<double> area_;
  double total_area_ = 0.0;
};

// The default sample count for a surface: kSamplesPerDiagonal2 samples per unit of area measured in
// squared bounding-box diagonals (about 325k on lionstatue, 456k on the bunny), at least kMinSamples
// and at most kMaxSamples. Measured on 7 shared pairs with 4 seeds each (README, metric section):
// MRMS moves by at most 0.27% between seeds at this density and 0.35% at half of it; the Hausdorff
// distance does not move at all once the branch and bound of hausdorff.h has certified it (all 7 at
// this density; armadillo/qem_50 not at half of it, whose refinement budget then ran out).
inline constexpr double kSamplesPerDiagonal2 = 5.0e5;
inline constexpr std::size_t kMinSamples = 100000;
inline constexpr std::size_t kMaxSamples = 2000000;
std::size_t default_surface_samples(const jt::Mesh& mesh);

}  // namespace jt::metric
