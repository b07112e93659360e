// The reference side of MSDM2's ref -> test neighbourhoods, computed once per prepared reference.
//
// In the ref -> test direction the neighbourhood walk runs on the reference, at the reference's
// radii, over the reference's curvature: the samples, their A-side curvature and weights, and hence
// μ₁, σ₁ and Σw₁, do not depend on the test mesh. Only each sample's counterpart on the test mesh
// changes per candidate, and that is fixed by its SampleSource (p, w, t) and the projections of the
// reference's vertices. Caching the sources and the A-side moments lets a candidate skip the walk,
// the clipping and the w₁ exponentials; the B side runs the same local_distortion as a walked
// direction, so the values are bit-identical.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/mesh.h"
#include "metric/geometry/mesh_graph.h"
#include "metric/msdm2/msdm2_neighbourhood.h"

namespace jt::metric {

class Msdm2SampleCache {
 public:
  // Walks every vertex of the mesh (graph, positions) at the neighbourhood radii h[0..scales) with
  // curvature fields[i] on it. Returns nullptr when the cache would take more than `max_bytes`
  // (estimated from a subset of the vertices first): at a fixed shape the count grows with the
  // square of the vertex count (more vertices, each with more samples inside the same radii), so on
  // very dense meshes the walk is redone per candidate instead.
  static std::unique_ptr<const Msdm2SampleCache> build(const MeshGraph& graph,
                                                       const std::vector<jt::Vec3>& positions,
                                                       const std::vector<const std::vector<double>*>& fields,
                                                       const double* h, int scales, std::size_t max_bytes);

  int num_scales() const { return scales_; }
  std::size_t num_samples() const { return num_samples_; }
  std::size_t bytes() const;

  // LD of vertex v at scale i, given per A vertex its projection (points[u].b), its curvature (the
  // field the cache was built with, curvature[u * num_scales() + i].a) and its matched curvature (.b).
  double local_distortion(std::uint32_t v, int i, const PointPair* points, const CurvaturePair* curvature,
                          SampleScratch& scratch) const;

 private:
  // Only the source: c₁ is recomputed from it per candidate (from curvature[].a, which sits next to
  // the .b read anyway), which halves the cache's size against storing c₁ - μ₁ and costs a few flops.
  using Sample = SampleSource;
  // Per (vertex, scale): the A-side moments and where its samples are in the vertex's chunk.
  struct Slot {
    ASideMoments a;
    std::uint32_t begin, count;
  };
  Msdm2SampleCache() = default;

  int scales_ = 0;
  std::vector<NeighbourhoodScale> radii_;
  // Samples in chunks of kChunk consecutive vertices, each filled by one task: no second copy of
  // the whole array (and its page faults) to concatenate them.
  static constexpr std::size_t kChunk = 256;
  std::vector<std::vector<Sample>> chunks_;
  std::vector<Slot> slots_;  // per (v, i), v-major
  std::size_t num_samples_ = 0;
};

}  // namespace jt::metric
