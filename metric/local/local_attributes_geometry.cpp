#include "metric/local/local_attributes_geometry.h"

#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "metric/geometry/corner_geometry.h"
#include "metric/geometry/cotan_laplacian.h"
#include "metric/geometry/gaussian_curvature.h"

namespace jt::metric {

std::vector<double> vertex_normals(const Mesh& mesh) {
  const std::size_t n = mesh.num_vertices();
  // Gathered per vertex through the corner table, so the parallel loop writes only its own vertex.
  const VertexCorners vc = build_vertex_corners(mesh);
  std::vector<double> out(3 * n, 0.0);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) {
    Vec3 sum = Vec3::Zero();
    for (std::uint32_t i = vc.begin(v); i != vc.end(v); ++i) {
      const Tri& t = mesh.faces[vc.corners[i] / 3];
      // The cross product's length is twice the area: the weighting comes for free.
      sum += (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    }
    const double len = sum.norm();
    if (len > 0.0 && std::isfinite(len))
      for (int d = 0; d < 3; ++d) out[3 * v + d] = sum[d] / len;
  });
  return out;
}

std::vector<double> mean_dihedral_angles(const Mesh& mesh, const MeshGraph& graph) {
  const std::size_t n = mesh.num_vertices();
  const std::vector<Vec3> normals = unit_face_normals_or_nan(mesh);
  std::vector<double> out(n, 0.0);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) {
    double sum = 0.0;
    int count = 0;
    for (const Spoke* s = graph.begin(static_cast<std::uint32_t>(v));
         s != graph.end(static_cast<std::uint32_t>(v)); ++s) {
      if (s->is_border()) continue;
      const double c = normals[s->face_in].dot(normals[s->face_out]);
      if (!std::isfinite(c)) continue;
      sum += std::acos(std::clamp(c, -1.0, 1.0));
      ++count;
    }
    if (count) out[v] = sum / count;
  });
  return out;
}

std::vector<double> graph_laplacian(const Mesh& mesh, const MeshGraph& graph) {
  const std::size_t n = mesh.num_vertices();
  std::vector<double> out(3 * n, 0.0);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) {
    const std::uint32_t degree = graph.degree(static_cast<std::uint32_t>(v));
    if (degree == 0) return;
    Vec3 mean = Vec3::Zero();
    for (const Spoke* s = graph.begin(static_cast<std::uint32_t>(v));
         s != graph.end(static_cast<std::uint32_t>(v)); ++s)
      mean += mesh.positions[s->to];
    const Vec3 lap = mesh.positions[v] - mean / degree;
    for (int d = 0; d < 3; ++d) out[3 * v + d] = lap[d];
  });
  return out;
}

std::vector<double> laplacian_of_gaussian_curvature(const Mesh& mesh) {
  const VertexCorners vc = build_vertex_corners(mesh);
  const std::vector<double> k = gaussian_curvature(mesh);
  FmpdVector<double> weights;
  fmpd_corner_cosines(mesh, weights);
  fmpd_cosines_to_weights(weights);
  return normalized_laplacian(mesh, vc, weights, k);
}

}  // namespace jt::metric
