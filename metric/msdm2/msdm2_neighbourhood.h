// MSDM2's sphere-clipped neighbourhood of a vertex and the local distortion computed from it.
//
// Done in two steps: a walk that only records where each sample comes from (SampleSource), then the
// evaluation of the samples' curvatures and Gaussian weights from those sources. The walk is
// branchy graph traversal; the evaluation is straight arithmetic over arrays, whose exponentials
// vectorise. Msdm2SampleCache stores the first step and the A-side half of the second for a
// reference, and runs the same evaluation code, so a cached direction is bit-identical to a walked one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh.h"
#include "metric/geometry/mesh_graph.h"
#include "metric/geometry/sphere_walk.h"

namespace jt::metric {

// A vertex of the mapped mesh A and its closest point on B, side by side: the evaluation reads both
// for every sample, so keeping them together saves a cache miss.
struct PointPair {
  jt::Vec3 a, b;
};
// C_A at a vertex and C_B interpolated at its projection (one scale).
struct CurvaturePair {
  double a, b;
};

// Where a sample lies on A: at fraction t along the edge p -> w. Its counterpart on B is
// proj(p) + t·(proj(w) - proj(p)) with matched curvature (1-t)·C_B(p) + t·C_B(w), and likewise on A.
// A vertex sample is stored as p = w, t = 0, for which the formulas give the vertex's own values bit
// for bit.
struct SampleSource {
  std::uint32_t p, w;
  double t;
};

// The sample sources of one vertex at each radius, and reusable storage for the walk.
struct NeighbourhoodSources {
  // samples[i] for radius i: first v itself, the vertices and the degenerate crossings (zero-length
  // edges, crossings moved off the sphere), then from first_on_sphere[i] on the crossings that lie on
  // the sphere, whose A-side weight is the same for all.
  std::vector<SampleSource> samples[WalkScratch::kMaxRadii];
  std::uint32_t first_on_sphere[WalkScratch::kMaxRadii] = {};
  std::vector<SampleSource> on_sphere[WalkScratch::kMaxRadii];  // the walk's staging area
};

// Gathers the sample sources of vertex v for each radius h[i] (increasing with i), in one walk over
// A (the walk of nested_sphere_walk): v itself; each vertex reached by an unclipped outward edge,
// once; and for each clipped edge p -> w the crossing at the t where it meets the sphere. A
// zero-length edge counts as clipped and samples w; a crossing at t < 1e-16 is moved to t = 0.01, and
// an edge the clip keeps whole (rounding) gives t = 1.
void collect_neighbourhood_sources(const MeshGraph& graph, const jt::Vec3* positions,
                                   std::size_t num_vertices, std::uint32_t v, const double* h, int num_radii,
                                   WalkScratch& scratch, NeighbourhoodSources& out);

// The constants of one neighbourhood radius h: Gaussian weights exp(-d²/2σ²) with σ = h/2.
struct NeighbourhoodScale {
  explicit NeighbourhoodScale(double h);
  double inv_two_var = 0.0;       // 1/(2σ²)
  double on_sphere_weight = 0.0;  // the weight of a point on the sphere, gaussian_exp(-h²/(2σ²))
};

// Per-sample arrays, reused across vertices so that no evaluation allocates once they have grown.
struct SampleScratch {
  std::vector<double> c1, c2, exponent;
};

// Where one evaluation reads: per A vertex its position and projection, and per A vertex and scale
// its curvature pair, vertex-major (curvature[u * num_scales + scale]).
struct SampleField {
  const PointPair* points = nullptr;
  const CurvaturePair* curvature = nullptr;
  int num_scales = 1;
  int scale = 0;
};

// The A-side moments of one neighbourhood: they depend on A alone.
struct ASideMoments {
  double sw1 = 0.0, mu1 = 0.0, sigma1 = 0.0;
};
// Σw₁, the weighted mean and deviation of C_A over the samples of centre v; the samples from
// first_on_sphere on lie on the sphere and take its weight (their own differs by rounding only).
ASideMoments a_side_moments(const SampleSource* sources, std::size_t count, std::size_t first_on_sphere,
                            std::uint32_t v, const NeighbourhoodScale& scale, const SampleField& field,
                            SampleScratch& scratch);
// LD = (Lum + Con + 0.5·Str)/2.5 of the neighbourhood of v, from its A-side moments and the B side
// evaluated here, including the reference implementation's covariance normalised by Σw₁ (not Σw₂).
// With `c1_in_scratch`, scratch.c1 still holds the C_A values a_side_moments left there for these
// sources, and they are not interpolated again (same values either way).
double local_distortion(const SampleSource* sources, std::size_t count, std::uint32_t v,
                        const ASideMoments& a, const NeighbourhoodScale& scale, const SampleField& field,
                        SampleScratch& scratch, bool c1_in_scratch = false);

}  // namespace jt::metric
