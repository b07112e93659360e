#include "metric/classic/geometric_laplacian.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "metric/classic/vertex_rms.h"
#include "metric/geometry/mesh_graph.h"

namespace jt::metric {

std::vector<Vec3> geometric_laplacian(const Mesh& mesh) {
  const MeshGraph graph(mesh);
  const double min_length = 1e-12 * mesh.bbox().diagonal();
  std::vector<Vec3> gl(mesh.num_vertices(), Vec3::Zero());
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, static_cast<std::uint32_t>(gl.size()), 2048),
                    [&](const auto& range) {
                      for (std::uint32_t v = range.begin(); v != range.end(); ++v) {
                        const Vec3& p = mesh.positions[v];
                        Vec3 weighted = Vec3::Zero();
                        double total = 0.0;
                        for (const Spoke* s = graph.begin(v); s != graph.end(v); ++s) {
                          const Vec3& q = mesh.positions[s->to];
                          const double w = 1.0 / std::max((q - p).norm(), min_length);
                          weighted += w * q;
                          total += w;
                        }
                        if (total > 0.0) gl[v] = p - weighted / total;
                      }
                    });
  return gl;
}

GeometricLaplacianResult geometric_laplacian_distance(const Mesh& reference, const Mesh& test, double alpha) {
  if (reference.num_vertices() != test.num_vertices() || reference.faces != test.faces)
    throw std::invalid_argument("geometric Laplacian distance needs two meshes with the same connectivity");
  const VertexRmsResult position = vertex_rms(reference, test);
  const std::vector<Vec3> ga = geometric_laplacian(reference), gb = geometric_laplacian(test);
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < ga.size(); ++i) sum_sq += (ga[i] - gb[i]).squaredNorm();
  GeometricLaplacianResult r;
  r.alpha = alpha;
  r.rms = position.rms;
  r.laplacian_rms = std::sqrt(sum_sq / static_cast<double>(ga.size()));
  r.value = alpha * r.rms + (1.0 - alpha) * r.laplacian_rms;
  r.diagonal = position.diagonal;
  return r;
}

}  // namespace jt::metric
