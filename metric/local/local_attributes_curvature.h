// Signed principal curvatures from MSDM2's sphere-neighbourhood normal-cycle tensor, and the
// curvature attributes of Guo et al. 2015 derived from them.
#pragma once

#include <cmath>
#include <vector>

#include "core/mesh.h"
#include "metric/geometry/mesh_graph.h"

namespace jt::metric {

// kmin <= kmax per vertex, positive where the surface bends away from its normals (a sphere with
// outward normals has kmin = kmax = 1/radius). 0 where the tensor is not finite (a degenerate face
// in the region) or the vertex has no edges. Parallel over vertices.
struct PrincipalCurvatureField {
  std::vector<double> kmin, kmax;
};
PrincipalCurvatureField principal_curvature_field(const jt::Mesh& mesh, const MeshGraph& graph,
                                                  double radius);

// Koenderink & van Doorn's shape index with K1 <= K2: atan2 keeps the umbilic case (K1 = K2) at ±1
// and a flat point at 0 instead of dividing by zero.
inline double shape_index(double kmin, double kmax) {
  return 2.0 / M_PI * std::atan2(kmax + kmin, kmax - kmin);
}
inline double curvedness(double kmin, double kmax) { return std::sqrt((kmin * kmin + kmax * kmax) / 2.0); }

}  // namespace jt::metric
