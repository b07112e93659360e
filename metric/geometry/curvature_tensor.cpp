#include "metric/geometry/curvature_tensor.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <stdexcept>

#include "metric/geometry/symmetric_eigenvalues.h"

namespace jt::metric {

namespace {
// asin with its argument clamped to [-1, 1]; NaN stays NaN (it must poison the tensor).
double clamped_asin(double s) {
  if (s >= 1.0) return M_PI / 2;
  if (s <= -1.0) return -M_PI / 2;
  return std::asin(s);
}
}  // namespace

void normal_cycle_tensors(const Mesh& mesh, const MeshGraph& graph, const std::vector<Vec3>& face_normals,
                          std::uint32_t o, const double* radii, int num_radii, WalkScratch& scratch,
                          Eigen::Matrix3d* tensors) {
  for (int i = 0; i < num_radii; ++i) tensors[i].setZero();
  const auto& pos = mesh.positions;
  auto position = [&pos](std::uint32_t v) -> const Vec3& { return pos[v]; };
  auto on_edge = [&](std::uint32_t, const Spoke& s, const Vec3& edge, WalkScratch::Mask scales,
                     const Vec3* clipped, const bool*) {
    if (s.is_border()) return;
    // β·ê·êᵀ once per edge; each radius scales it by its clipped length. A zero-length edge or a
    // face without a normal gives NaN here, which the eigen step turns into C = 0.
    const double full_sq = edge.dot(edge);
    const Vec3 cross = face_normals[s.face_in].cross(face_normals[s.face_out]);
    const double beta = clamped_asin(cross.dot(edge) / std::sqrt(full_sq));
    const Eigen::Matrix3d outer = (beta / full_sq) * (edge * edge.transpose());
    for (int i = 0; i < num_radii; ++i)
      if (scales >> i & 1) tensors[i].noalias() += std::sqrt(clipped[i].dot(clipped[i])) * outer;
  };
  nested_sphere_walk(graph, mesh.num_vertices(), position, o, radii, num_radii, scratch,
                     clip_to_sphere_curvature, on_edge, [](std::uint32_t, WalkScratch::Mask) {});
  for (int i = 0; i < num_radii; ++i) tensors[i] /= M_PI * radii[i] * radii[i];
}

Eigen::Matrix3d normal_cycle_tensor(const Mesh& mesh, const MeshGraph& graph,
                                    const std::vector<Vec3>& face_normals, std::uint32_t o, double r,
                                    WalkScratch& scratch) {
  Eigen::Matrix3d tensor;
  normal_cycle_tensors(mesh, graph, face_normals, o, &r, 1, scratch, &tensor);
  return tensor;
}

PrincipalCurvatures principal_curvatures(const Eigen::Matrix3d& tensor) {
  PrincipalCurvatures out;
  if (!tensor.allFinite()) return out;
  Eigen::Vector3d values;
  if (tensor(0, 1) == 0 && tensor(0, 2) == 0 && tensor(1, 2) == 0 && tensor(1, 0) == 0 && tensor(2, 0) == 0 &&
      tensor(2, 1) == 0) {
    values = tensor.diagonal();
  } else {
    values = symmetric_eigenvalues_3x3(tensor);
  }
  // Insertion by decreasing |value|; equal magnitudes keep their order, as in the reference.
  std::array<int, 3> order{0, 1, 2};
  for (int i = 1; i < 3; ++i)
    for (int j = i; j > 0 && std::abs(values(order[j - 1])) < std::abs(values(order[j])); --j)
      std::swap(order[j - 1], order[j]);
  out.k1 = values(order[0]);
  out.k2 = values(order[1]);
  out.k3 = values(order[2]);
  out.valid = true;
  return out;
}

std::vector<std::vector<double>> msdm2_curvature_fields(const Mesh& mesh, const MeshGraph& graph,
                                                        const std::vector<Vec3>& face_normals,
                                                        const std::vector<double>& radii,
                                                        const std::vector<double>& scale_lengths) {
  const int k = static_cast<int>(radii.size());
  if (k > WalkScratch::kMaxRadii || scale_lengths.size() != radii.size())
    throw std::invalid_argument("msdm2_curvature_fields: radii and lengths must pair up, at most 8");
  std::vector<std::vector<double>> fields(radii.size(), std::vector<double>(mesh.num_vertices(), 0.0));
  tbb::enumerable_thread_specific<WalkScratch> scratches;
  tbb::parallel_for(
      tbb::blocked_range<std::uint32_t>(0, static_cast<std::uint32_t>(mesh.num_vertices()), 256),
      [&](const tbb::blocked_range<std::uint32_t>& range) {
        WalkScratch& scratch = scratches.local();
        Eigen::Matrix3d tensors[WalkScratch::kMaxRadii];
        for (std::uint32_t v = range.begin(); v != range.end(); ++v) {
          if (graph.degree(v) == 0) continue;
          normal_cycle_tensors(mesh, graph, face_normals, v, radii.data(), k, scratch, tensors);
          for (int i = 0; i < k; ++i) {
            const auto c = principal_curvatures(tensors[i]);
            // The reference scales before taking magnitudes: (|k1|·L + |k2·L|)/2.
            if (c.valid)
              fields[i][v] = (std::abs(c.k1) * scale_lengths[i] + std::abs(c.k2 * scale_lengths[i])) / 2.0;
          }
        }
      });
  return fields;
}

std::vector<double> msdm2_curvature_field(const Mesh& mesh, const MeshGraph& graph,
                                          const std::vector<Vec3>& face_normals, double r, double L) {
  return std::move(msdm2_curvature_fields(mesh, graph, face_normals, {r}, {L}).front());
}

}  // namespace jt::metric
