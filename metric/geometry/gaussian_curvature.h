// Discrete Gaussian curvature (angle defect) with the FMPD authors' boundary rule.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh.h"
#include "metric/geometry/corner_geometry.h"

namespace jt::metric {

// True when v is on a directed-edge boundary: an endpoint of some face edge a->b (in the face's
// winding order) that no face traverses as b->a. Edges shared by two faces wound the same way, or
// by unpaired non-manifold fans, therefore count as boundary too.
bool is_directed_boundary(const Mesh& mesh, const VertexCorners& vc, std::size_t v);
std::vector<std::uint8_t> directed_boundary_vertices(const Mesh& mesh, const VertexCorners& vc);

// Σ of the corner angles at v, from the corner cosines (fmpd_corner_cosines()).
double vertex_angle_sum(const VertexCorners& vc, const double* cosines, std::size_t v);

// K(v) = 2π − Σ corner angles at v, with π instead of 2π on boundary vertices; 0 for vertices
// without faces.
double angle_defect(const Mesh& mesh, const VertexCorners& vc, const double* cosines, std::size_t v);

// K for every vertex.
std::vector<double> gaussian_curvature(const Mesh& mesh);

}  // namespace jt::metric
