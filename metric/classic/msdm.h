// MSDM, the original Mesh Structural Distortion Measure (Lavoué, Drelie Gelasca, Dupont, Baskurt,
// Ebrahimi 2006) as paper 001 (Lavoué & Corsini 2010, section 2.3) states it: single scale, vertex-to-
// vertex correspondence, SSIM-like curvature statistics over local windows,
//   LMSDM(a, b) = (0.4·L³ + 0.4·C³ + 0.2·S³)^(1/3),
//   L = |μa − μb| / max(μa, μb),  C = |σa − σb| / max(σa, σb),  S = |σa·σb − σab| / (σa·σb),
//   MSDM = (mean over windows of LMSDM³)^(1/3).
//
// What the paper leaves open and jodtune chooses (see the .cpp for the why):
// - curvature: the normal-cycle tensor of each vertex's own cell (half of each incident edge over a
//   third of the 1-ring area), i.e. not scale-dependent, since MSDM2's scale-dependent curvature is
//   one of the things paper 000 lists as new; C(v) = (|k1| + |k2|)/2 times the mesh's largest
//   bounding-box side, which makes the metric invariant to a uniform scale of either mesh;
// - the window of vertex j: the vertices reachable from j through edges while staying inside the
//   sphere of radius `radius_fraction` · (largest bounding-box side of the reference) around j, on
//   the reference; the test mesh's window is the same vertex set (the implicit correspondence);
// - S as written: it lies in [0, 2] (2 for anti-correlated windows), so for very strong distortion
//   MSDM can exceed the "theoretical limit" 1 paper 001 mentions, up to 2.4^(1/3) ≈ 1.34;
// - a term whose denominator is 0: 0 when both sides are 0 (nothing to compare), 1 for S when only
//   one window has variation (no common structure at all).
#pragma once

#include <vector>

#include "core/mesh.h"

namespace jt::metric {

struct MsdmOptions {
  // Window radius as a fraction of the reference's largest bounding-box side ("0.5% of the bounding
  // box length" in paper 001; paper 000 uses the largest side for MSDM2's ε, so the same here).
  double radius_fraction = 0.005;
};

struct MsdmResult {
  double value = 0.0;         // MSDM(reference, test), 0 for identical meshes
  double radius = 0.0;        // the window radius used, in the reference's units
  double mean_window = 0.0;   // average number of vertices per window
  std::vector<double> local;  // LMSDM per vertex (the window centred on it), when asked for
};

// Throws std::invalid_argument unless both meshes have the same vertex count and face list.
MsdmResult msdm(const jt::Mesh& reference, const jt::Mesh& test, const MsdmOptions& options = {},
                bool want_map = false);

// The dimensionless curvature MSDM compares, per vertex: (|k1| + |k2|)/2 from the cell's
// normal-cycle tensor, times `scale_length`; 0 at a vertex whose tensor is not finite (a zero-area
// face) or that has no interior edge.
std::vector<double> msdm_curvature(const jt::Mesh& mesh, double scale_length);

}  // namespace jt::metric
