// Surface-to-surface distances sampled METRO-style (Cignoni et al. 1998): symmetric Hausdorff
// distance and MRMS, the larger of the two one-sided RMS distances.
//
// Each surface is sampled densely (SurfaceSampler: stratified by face in proportion to area, evenly
// spread inside each triangle, seeded so a run is reproducible) and every sample, plus every vertex
// as METRO does, is matched to its closest point on the other surface through the CGAL AABB tree
// (SurfaceProjector). The vertices only enter the maxima: they are not area-weighted, so averaging
// them with the samples would bias the RMS towards densely tessellated regions. The one-sided mean
// and RMS are area-weighted estimates of (1/|A|)∫_A d(p, B) dp and sqrt((1/|A|)∫_A d(p, B)² dp);
// faces whose corners say they carry a large share of ∫d² get 8× the samples.
//
// Random samples alone do not pin the maximum down: on a simplified mesh the farthest point often
// lies inside a large face, and on the shared lionstatue/qem_20 pair the sampled one-sided maximum
// moved by 20% between seeds at 650k samples. So the maximum is then refined by branch and bound.
// Distance to a surface is 1-Lipschitz, so on a triangle whose corners are at distances d_i and
// whose longest edge is L no point is farther than max d_i + L/√3 (every point of a triangle lies
// within L/√3 of a corner); and since the corners' closest points q_i lie on the other surface, no
// point is farther than min_i max_j |p_j − q_i| either, which is nearly tight on small triangles.
// Triangles whose bound exceeds the best distance found by more than the relative tolerance are
// split 1-to-4 at edge midpoints, largest bound first, until none does or a query budget (half as
// many queries as area samples, up to 64 per face or 3× the samples, at least 20000) is spent. The result
// comes with the bound it reached: when certified, the true maximum is at most (1 + max_tolerance) times the
// reported one, whatever the seed. A nearly constant distance (a translated copy, uniform noise) leaves many
// triangles' bounds just above the maximum; the budget then stops the search and the upper bound
// says how far off the maximum can be.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh.h"
#include "metric/geometry/surface_projector.h"

namespace jt::metric {

inline constexpr double kHausdorffTolerance = 5e-3;

struct OneSidedDistance {
  double max = 0.0;         // the largest distance measured (samples, vertices, refinement)
  double mean = 0.0;        // area-weighted, over the samples
  double rms = 0.0;         // area-weighted, over the samples
  std::size_t samples = 0;  // area samples used (vertices not counted)
  // No point of the surface is farther than this; infinity when the refinement is off.
  double max_upper_bound = 0.0;
  std::size_t refine_queries = 0;  // closest-point queries the branch and bound added
};

struct SurfaceDistanceOptions {
  std::size_t samples = 0;  // per surface; 0 = default_surface_samples() of each surface
  std::uint64_t seed = 1;
  double max_tolerance = kHausdorffTolerance;  // relative; 0 disables the refinement
  bool want_test_map = false;
};

struct SurfaceDistanceResult {
  OneSidedDistance ref_to_test;  // samples of the reference, distances to the test surface
  OneSidedDistance test_to_ref;
  double hausdorff = 0.0;  // max of the two one-sided maxima
  double mrms = 0.0;       // max of the two one-sided RMS
  double diagonal = 0.0;   // the reference's bounding-box diagonal, for relative values
  // Per test vertex, its distance to the reference surface (when asked); 0 for a vertex no face uses.
  std::vector<double> test_map;
};

// Distances from the surface of `from` to the surface held by `to`. When `vertex_distances` is not
// null it receives one distance per vertex of `from` (0 for vertices no face uses, which are not
// on the surface and do not count).
OneSidedDistance one_sided_distance(const jt::Mesh& from, const SurfaceProjector& to, std::size_t samples,
                                    std::uint64_t seed, double max_tolerance = kHausdorffTolerance,
                                    std::vector<double>* vertex_distances = nullptr);

// Both directions. Throws std::invalid_argument when either mesh has no faces or no area.
SurfaceDistanceResult surface_distance(const jt::Mesh& reference, const jt::Mesh& test,
                                       const SurfaceDistanceOptions& options = {});

}  // namespace jt::metric
