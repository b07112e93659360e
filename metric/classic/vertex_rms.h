// Root-mean-square distance between corresponding vertices of two meshes with the same connectivity
// (RMS as compared in Lavoué & Corsini 2010, eq. 4).
#pragma once

#include "core/mesh.h"

namespace jt::metric {

struct VertexRmsResult {
  double rms = 0.0;       // sqrt((1/n) Σ |a_i − b_i|²)
  double max = 0.0;       // max_i |a_i − b_i|
  double sum_norm = 0.0;  // sqrt(Σ |a_i − b_i|²): eq. 4 of Lavoué & Corsini 2010 as printed, no 1/n
  double diagonal = 0.0;  // the reference's bounding-box diagonal, for relative values
};

// Vertex i of `reference` is compared with vertex i of `test`. The headline `rms` divides by n so that
// it is a length comparable across meshes of different sizes (and to MRMS); the paper's printed eq. 4
// omits the 1/n and is kept as `sum_norm`. Throws std::invalid_argument when the vertex counts
// differ or the meshes are empty.
VertexRmsResult vertex_rms(const jt::Mesh& reference, const jt::Mesh& test);

}  // namespace jt::metric
