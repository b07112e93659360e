// Scale-dependent curvature from the normal-cycle tensor (Cohen-Steiner & Morvan) over the surface
// inside a sphere, as MSDM2 uses it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/mesh.h"
#include "metric/geometry/mesh_graph.h"
#include "metric/geometry/sphere_walk.h"

namespace jt::metric {

// The tensor at vertex o: the region grows from o across edges (from a region vertex p the edge to w
// is taken when p is o or the edge points outward, (w - p)·(p - o) > 0), each taken edge is clipped
// to the sphere of radius r and, unless it is a border edge, adds β·e·eᵀ/|e| with e the clipped edge
// and β = asin((n_in × n_out)·e/|e|), n_in the normal of the face holding w -> p; an unclipped edge
// brings w into the region. The sum is divided by π r². `face_normals` from
// unit_face_normals_or_nan(): a zero-area face or a zero-length edge makes the tensor NaN.
Eigen::Matrix3d normal_cycle_tensor(const jt::Mesh& mesh, const MeshGraph& graph,
                                    const std::vector<jt::Vec3>& face_normals, std::uint32_t o, double r,
                                    WalkScratch& scratch);
// The same for several radii in one walk (nested_sphere_walk): tensors[i] for radii[i],
// num_radii <= WalkScratch::kMaxRadii. β is computed once per edge from its full direction, which the
// clipped edges share.
void normal_cycle_tensors(const jt::Mesh& mesh, const MeshGraph& graph,
                          const std::vector<jt::Vec3>& face_normals, std::uint32_t o, const double* radii,
                          int num_radii, WalkScratch& scratch, Eigen::Matrix3d* tensors);

// Eigenvalues of the tensor sorted by decreasing absolute value; the first two are the principal
// curvatures (the third, ≈ 0, belongs to the normal direction). valid = false when the tensor is
// not finite (where the reference implementation's eigen-solver fails).
struct PrincipalCurvatures {
  double k1 = 0.0, k2 = 0.0, k3 = 0.0;  // |k1| >= |k2| >= |k3|, signed
  bool valid = false;
};
PrincipalCurvatures principal_curvatures(const Eigen::Matrix3d& tensor);

// MSDM2's curvature field at radius r: C(v) = L·(|k1| + |k2|)/2, 0 where the tensor is invalid or
// the vertex has no edges. Parallel over vertices.
std::vector<double> msdm2_curvature_field(const jt::Mesh& mesh, const MeshGraph& graph,
                                          const std::vector<jt::Vec3>& face_normals, double r, double L);
// Several fields in one walk per vertex: fields[i] at radii[i], scaled by scale_lengths[i] (the L of
// the mesh whose direction uses it). At most WalkScratch::kMaxRadii radii.
std::vector<std::vector<double>> msdm2_curvature_fields(const jt::Mesh& mesh, const MeshGraph& graph,
                                                        const std::vector<jt::Vec3>& face_normals,
                                                        const std::vector<double>& radii,
                                                        const std::vector<double>& scale_lengths);

}  // namespace jt::metric
