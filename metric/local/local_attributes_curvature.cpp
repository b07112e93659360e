#include "metric/local/local_attributes_curvature.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>

#include "metric/geometry/curvature_tensor.h"
#include "metric/geometry/sphere_walk.h"

namespace jt::metric {

PrincipalCurvatureField principal_curvature_field(const Mesh& mesh, const MeshGraph& graph, double radius) {
  const std::size_t n = mesh.num_vertices();
  PrincipalCurvatureField out;
  out.kmin.assign(n, 0.0);
  out.kmax.assign(n, 0.0);
  const std::vector<Vec3> normals = unit_face_normals_or_nan(mesh);
  tbb::enumerable_thread_specific<WalkScratch> scratch;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& range) {
    WalkScratch& s = scratch.local();
    for (std::size_t v = range.begin(); v != range.end(); ++v) {
      if (graph.degree(static_cast<std::uint32_t>(v)) == 0) continue;
      const PrincipalCurvatures c = principal_curvatures(
          normal_cycle_tensor(mesh, graph, normals, static_cast<std::uint32_t>(v), radius, s));
      if (!c.valid) continue;
      // The tensor's eigenvalues carry the opposite sign to the outward-normal convention.
      out.kmin[v] = -std::max(c.k1, c.k2);
      out.kmax[v] = -std::min(c.k1, c.k2);
    }
  });
  return out;
}

}  // namespace jt::metric
