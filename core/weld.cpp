#include "core/weld.h"

#include <tbb/parallel_sort.h>

#include <numeric>

namespace jt {

std::vector<std::uint32_t> weld_exact(const std::vector<Vec3>& points, std::vector<Vec3>& unique) {
  const std::size_t n = points.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  tbb::parallel_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const Vec3 &p = points[a], &q = points[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  });
  // The first point (in input order) of each run of equal points stands for the run.
  std::vector<std::uint32_t> rep(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && points[order[j]] == points[order[i]]) ++j;
    for (std::size_t k = i; k < j; ++k) rep[order[k]] = order[i];
    i = j;
  }
  std::vector<std::uint32_t> vertex(n, UINT32_MAX), out(n);
  unique.clear();
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t& v = vertex[rep[i]];
    if (v == UINT32_MAX) {
      v = static_cast<std::uint32_t>(unique.size());
      unique.push_back(points[i]);
    }
    out[i] = v;
  }
  return out;
}

}  // namespace jt
