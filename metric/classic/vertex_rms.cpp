#include "metric/classic/vertex_rms.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace jt::metric {

VertexRmsResult vertex_rms(const Mesh& reference, const Mesh& test) {
  const std::size_t n = reference.num_vertices();
  if (n == 0 || test.num_vertices() != n)
    throw std::invalid_argument("vertex RMS needs two non-empty meshes with the same vertex count (" +
                                std::to_string(n) + " and " + std::to_string(test.num_vertices()) + ")");
  VertexRmsResult r;
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d2 = (reference.positions[i] - test.positions[i]).squaredNorm();
    sum_sq += d2;
    r.max = std::max(r.max, d2);
  }
  r.max = std::sqrt(r.max);
  r.sum_norm = std::sqrt(sum_sq);
  r.rms = std::sqrt(sum_sq / static_cast<double>(n));
  r.diagonal = reference.bbox().diagonal();
  return r;
}

}  // namespace jt::metric
