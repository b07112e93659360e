// MSDM2 (Lavoué 2011), computed the way the reference implementation (MEPP2's MSDM2 filter) does,
// with a reference-side cache for scoring many candidates against one reference. On the 35 pairs of
// ../shared/reference/msdm2_fmpd_reference.csv every direction agrees with the reference to all six
// printed digits.
//
// Deliberate differences from the reference: face normals always come from the geometry (the
// reference uses normals stored in the file, which makes a Draco-decoded file that carries the
// original's normals look almost undistorted); polygons are triangulated by the loader (the
// reference works on the polygons, so quad meshes differ by up to 45%); unreferenced vertices are
// ignored (the reference crashes on them); an exact copy of the reference scores 0 (the reference's
// closest-point ties give meshes with coincident vertices a nonzero score against themselves).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "core/mesh.h"
#include "metric/geometry/mesh_graph.h"
#include "metric/geometry/surface_projector.h"
#include "metric/msdm2/msdm2_sample_cache.h"

namespace jt::metric {

struct Msdm2Options {
  // Curvature radius (0.002 + 0.001·i)·L, neighbourhood radius 5× that, for i < scales (1 to 4).
  int scales = 3;
  // Memory allowed for Msdm2Reference's cache of the ref -> test neighbourhoods (16 bytes per
  // sample; lionstatue, 32k vertices, needs 84 MB). Above it that direction walks per candidate.
  std::size_t sample_cache_bytes = std::size_t(512) << 20;
};

// One mesh made ready for MSDM2: unreferenced vertices dropped (the reference crashes on them),
// split like the reference's loader (split_non_manifold_like_cgal_loader), adjacency, face normals,
// L (largest bounding-box side) and the AABB tree over its faces.
struct Msdm2Mesh {
  // With `build_tree` false the AABB tree is built on first use of projector(), so that a caller
  // can build it (serial CGAL work) while doing what does not need it.
  explicit Msdm2Mesh(const jt::Mesh& input, bool build_tree = true);
  // The AABB tree over the faces; thread-safe, the first caller builds it when the constructor did not.
  const SurfaceProjector& projector() const;
  // Per-vertex values of `mesh` carried back to the input's vertices; 0 for unreferenced ones.
  std::vector<double> to_input_vertices(const std::vector<double>& values) const;

  std::vector<std::int64_t> input_to_mesh;  // per input vertex, its index in `mesh` or -1
  jt::Mesh mesh;  // geometry after the split: the kept input vertices in order, then the copies
  MeshGraph graph;
  std::vector<jt::Vec3> face_normals;
  double largest_side = 0.0;

 private:
  mutable std::once_flag tree_built_;
  mutable std::unique_ptr<const SurfaceProjector> projector_;
};

// The radii one direction uses, from the mapped mesh's L; computed with the reference's own
// arithmetic (a running sum of 0.001 steps) so that equal L gives bit-identical radii.
struct Msdm2Radii {
  std::vector<double> curvature, neighbourhood;
};
Msdm2Radii msdm2_radii(double largest_side, int scales);

// Everything that depends on the reference only, computed once: its Msdm2Mesh, its curvature
// field at the radii of its own L and the A side of its neighbourhoods (Msdm2SampleCache), both for
// the ref -> test direction. The test -> ref direction uses radii
// from the TEST mesh's L, and scales both meshes' fields by it; the cached fields serve it only when
// the test's L is bit-identical to the reference's, otherwise the reference's curvature is computed
// for that call (Draco quantization and noise change L slightly, so that is the usual case). All methods are
// const and thread-safe: the tuner scores candidates against one reference concurrently.
class Msdm2Reference {
 public:
  explicit Msdm2Reference(const jt::Mesh& reference, Msdm2Options options = {});
  const Msdm2Mesh& prepared() const { return *mesh_; }
  const Msdm2Options& options() const { return options_; }
  // The reference's curvature fields at the radii, scaled by L (the mapped mesh's largest side):
  // the cached ones when L is the reference's own and the radii its own, else computed now.
  std::vector<std::shared_ptr<const std::vector<double>>> curvature(const std::vector<double>& radii,
                                                                    double L) const;
  // The ref -> test neighbourhoods' reference side; null when over options().sample_cache_bytes.
  const Msdm2SampleCache* samples() const { return samples_.get(); }

 private:
  Msdm2Options options_;
  std::unique_ptr<Msdm2Mesh> mesh_;
  std::map<double, std::shared_ptr<const std::vector<double>>> cache_;  // filled in the constructor only
  std::unique_ptr<const Msdm2SampleCache> samples_;
};

struct Msdm2Result {
  double symmetric = 0.0, test_to_ref = 0.0, ref_to_test = 0.0;
  std::vector<double> test_map;  // MLD per test vertex (test -> ref direction), if asked for
  std::vector<double> ref_map;   // MLD per reference vertex (ref -> test direction), if asked for
};

// MSDM2 between the prepared reference and `test`: each direction's GMD and their mean, in [0, 1],
// 0 for identical meshes. Throws std::invalid_argument when a mesh has no faces.
Msdm2Result msdm2(const Msdm2Reference& reference, const jt::Mesh& test, bool want_maps = false);
// The same with the test side already prepared (e.g. concurrently with the reference).
Msdm2Result msdm2(const Msdm2Reference& reference, const Msdm2Mesh& test, bool want_maps = false);
Msdm2Result msdm2(const jt::Mesh& reference, const jt::Mesh& test, bool want_maps = false,
                  Msdm2Options options = {});

// One direction A -> B with prepared meshes and their curvature fields at A's radii (one per scale,
// on A and on B). Returns GMD(A -> B); fills `mld` (per vertex of a.mesh, split copies included)
// when non-null. With `a_side` (built on A at these radii and curvature_a) the neighbourhoods are
// not walked again; the result is bit-identical.
double msdm2_direction(const Msdm2Mesh& a, const Msdm2Mesh& b, const Msdm2Radii& radii,
                       const std::vector<std::shared_ptr<const std::vector<double>>>& curvature_a,
                       const std::vector<std::shared_ptr<const std::vector<double>>>& curvature_b,
                       std::vector<double>* mld, const Msdm2SampleCache* a_side = nullptr);

}  // namespace jt::metric
