// FMPD, the fast mesh perceptual distance (Wang, Torkhani, Montanvert 2012), computed as the
// authors' MATLAB implementation does: global roughness from the Laplacian of |Gaussian curvature|
// with a power-model masking, FMPD = min(1, 8·|G_ref − G_test|). Optionally a local map per test
// vertex: |R'_test − R'_ref| with the reference's R' interpolated at the vertex's closest point.
//
// Both meshes are expected cleaned as load_mesh() leaves them (no unreferenced vertices, no faces
// with repeated corners); faces with repeated corners are ignored and vertices without faces carry
// no area, so they do not change the score either way.
#pragma once

#include <memory>
#include <vector>

#include "core/mesh.h"
#include "metric/fmpd/fmpd_roughness.h"
#include "metric/geometry/surface_projector.h"

namespace jt::metric {

// What an FmpdReference keeps of the reference mesh beyond its roughness.
enum class FmpdMapSupport {
  Keep,  // a copy of the geometry, so maps can be asked for later (the AABB tree is built then)
  None,  // nothing: scores only, and no copy to make (maps then throw std::logic_error)
};

// The reference side, computed once and reused for every candidate. All const methods are
// thread-safe, including the AABB tree that the first map request builds.
class FmpdReference {
 public:
  explicit FmpdReference(const jt::Mesh& reference, FmpdMapSupport maps = FmpdMapSupport::Keep);
  // Reuses a projector built over the same reference (e.g. MSDM2's): one run builds one tree, and
  // maps interpolate in the projector's copy of the geometry. Throws std::invalid_argument when
  // the projector's mesh has other vertex or face counts.
  FmpdReference(const jt::Mesh& reference, std::shared_ptr<const SurfaceProjector> projector);
  ~FmpdReference();
  FmpdReference(FmpdReference&&) noexcept;
  FmpdReference& operator=(FmpdReference&&) noexcept;

  const RoughnessField& roughness() const { return field_; }
  // FmpdMasking::powered() of R with the usual upper clamp (0.20), which most pairs use: those then
  // need no power function on the reference side.
  const FmpdVector<double>& powered_at_min_upper() const { return powered_; }
  bool supports_maps() const;
  // The reference's positions and faces (a copy; the mesh passed in need not outlive this).
  // Throws std::logic_error without map support.
  const jt::Mesh& geometry() const;
  // The AABB tree over the reference, built on first call. Throws std::logic_error without map
  // support.
  const SurfaceProjector& projector() const;

 private:
  struct Lazy;
  RoughnessField field_;
  FmpdVector<double> powered_;
  std::unique_ptr<Lazy> lazy_;
};

struct FmpdResult {
  double value = 0.0;                                              // FMPD in [0, 1]
  double global_roughness_ref = 0.0, global_roughness_test = 0.0;  // G of each mesh after masking
  std::vector<double> test_map;  // local FMPD per test vertex when asked, else empty
};

FmpdResult fmpd(const FmpdReference& ref, const jt::Mesh& test, bool want_map = false);
// One-shot: keeps no copy of `ref` unless the map is asked for.
FmpdResult fmpd(const jt::Mesh& ref, const jt::Mesh& test, bool want_map = false);

// The map from closest points already found (one hit on the reference per test vertex, in vertex
// order), for callers that project the test vertices once for several metrics.
// Throws std::invalid_argument when hits.size() differs from the test's vertex count.
FmpdResult fmpd(const FmpdReference& ref, const jt::Mesh& test,
                const std::vector<SurfaceProjector::Hit>& hits);

}  // namespace jt::metric
