#include "metric/geometry/cotan_laplacian.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace jt::metric {

double normalized_laplacian_at(const Mesh& mesh, const VertexCorners& vc, const double* weights,
                               const double* x, std::size_t v) {
  double diagonal = 0.0, off = 0.0;
  for (std::uint32_t k = vc.begin(v); k < vc.end(v); ++k) {
    const std::uint32_t c = vc.corners[k];
    const std::uint32_t base = c - c % 3, i = c % 3;
    const std::uint32_t c_next = base + (i + 1) % 3, c_prev = base + (i + 2) % 3;
    // Edge v->next is opposite the previous corner, edge v->prev opposite the next corner.
    const double w_next = weights[c_prev];
    const double w_prev = weights[c_next];
    diagonal += w_next + w_prev;
    off += w_next * x[mesh.faces[base / 3][(i + 1) % 3]] + w_prev * x[mesh.faces[base / 3][(i + 2) % 3]];
  }
  return diagonal > 0.0 ? (diagonal * x[v] - off) / diagonal : 0.0;
}

std::vector<double> normalized_laplacian(const Mesh& mesh, const VertexCorners& vc,
                                         const FmpdVector<double>& weights, const std::vector<double>& x) {
  std::vector<double> out(mesh.positions.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v)
                        out[v] = normalized_laplacian_at(mesh, vc, weights.data(), x.data(), v);
                    });
  return out;
}

}  // namespace jt::metric
