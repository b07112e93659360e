// The non-curvature attributes of Guo et al. 2015: normals, dihedral angles, the graph Laplacian
// (Karni & Gotsman) and the cotangent Laplacian of Gaussian curvature (as FMPD discretises it).
#pragma once

#include <vector>

#include "core/mesh.h"
#include "metric/geometry/mesh_graph.h"

namespace jt::metric {

// Unit area-weighted vertex normals, 3 per vertex; (0, 0, 0) for a vertex without faces of area.
std::vector<double> vertex_normals(const jt::Mesh& mesh);
// Per vertex, the mean over its edges with a face on both sides of the angle between those faces'
// normals (radians, 0 = flat); 0 for a vertex with no such edge. Degenerate faces are left out.
std::vector<double> mean_dihedral_angles(const jt::Mesh& mesh, const MeshGraph& graph);
// p(v) − the mean of v's neighbours, 3 per vertex (uniform weights, as Karni & Gotsman).
std::vector<double> graph_laplacian(const jt::Mesh& mesh, const MeshGraph& graph);
// (Lap·K)(v) / Lap(v,v) with K the angle defect and Lap FMPD's clamped cotangent Laplacian (signed;
// FMPD's roughness is its magnitude taken of |K|). Throws std::invalid_argument on bad face indices.
std::vector<double> laplacian_of_gaussian_curvature(const jt::Mesh& mesh);

}  // namespace jt::metric
