// FMPD's local roughness of one mesh: the Laplacian of |Gaussian curvature|, normalised by the
// Laplacian's diagonal, with the lumped vertex areas it is averaged with.
#pragma once

#include <vector>

#include "core/mesh.h"
#include "metric/geometry/corner_geometry.h"

namespace jt::metric {

struct RoughnessField {
  FmpdVector<double> roughness;  // R(v) = |(Lap·|K|)(v) / Lap(v,v)|
  FmpdVector<double> mass;       // a third of the area of every face around v
  double area = 0.0;             // S, the total area
  double mean_roughness = 0.0;   // R̄ = Σ R·mass / S (0 for a mesh of zero area)
};

// Throws std::invalid_argument when a face indexes past the vertex array.
RoughnessField compute_roughness(const Mesh& mesh);

}  // namespace jt::metric
