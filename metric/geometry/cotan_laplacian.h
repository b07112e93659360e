// The cotangent Laplacian Lap = D − W of FMPD, applied matrix-free by gathering over each vertex's
// corners: W(a,b) is the sum, over the faces containing edge ab, of the clamped half-cotangent of
// the corner opposite it, and D holds W's row sums.
#pragma once

#include <vector>

#include "core/mesh.h"
#include "metric/geometry/corner_geometry.h"

namespace jt::metric {

// (Lap·x)(v) / Lap(v,v); 0 for a vertex without faces. Lap(v,v) > 0 elsewhere because every weight
// is at least 0.001.
// `weights` are the corners' half-cotangent weights (fmpd_cosines_to_weights()).
double normalized_laplacian_at(const Mesh& mesh, const VertexCorners& vc, const double* weights,
                               const double* x, std::size_t v);

// The same for every vertex.
std::vector<double> normalized_laplacian(const Mesh& mesh, const VertexCorners& vc,
                                         const FmpdVector<double>& weights, const std::vector<double>& x);

}  // namespace jt::metric
