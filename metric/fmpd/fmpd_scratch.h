// Reusable working memory for FMPD. Faulting in fresh pages dominates FMPD's cost on a 100K-vertex
// mesh (several ms per MB here), so the mesh-sized tables live in a pool and are leased per call:
// the second mesh of a pair, and every later candidate, runs in memory that is already mapped.
// A lease is exclusive, so concurrent and nested calls (TBB may run another candidate on a thread
// that waits inside a parallel loop) each get their own.
#pragma once

#include <memory>
#include <vector>

#include "metric/fmpd/fmpd_roughness.h"
#include "metric/geometry/corner_geometry.h"

namespace jt::metric {

struct FmpdScratch {
  VertexCorners corners;
  FmpdVector<double> cosines;
  FmpdVector<double> abs_curvature;
  RoughnessField test;             // the test's field; score() overwrites R with powered(R)
  FmpdVector<double> powered_ref;  // FmpdMasking::powered() of the reference, when not cached
};

class FmpdScratchLease {
 public:
  FmpdScratchLease();
  ~FmpdScratchLease();
  FmpdScratchLease(const FmpdScratchLease&) = delete;
  FmpdScratchLease& operator=(const FmpdScratchLease&) = delete;
  FmpdScratch& operator*() { return *scratch_; }
  FmpdScratch* operator->() { return scratch_.get(); }

 private:
  std::unique_ptr<FmpdScratch> scratch_;
};

// compute_roughness() with the caller's scratch; `out` reuses its own storage too.
void compute_roughness(const Mesh& mesh, RoughnessField& out, FmpdScratch& scratch);

}  // namespace jt::metric
