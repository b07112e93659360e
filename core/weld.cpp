#include "core/weld.h"

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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

namespace {

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

std::vector<std::uint32_t> weld_within(const std::vector<Vec3>& points, double tolerance,
                                       std::vector<Vec3>& unique) {
  if (!(tolerance > 0.0)) return weld_exact(points, unique);
  const std::size_t n = points.size();
  // Points binned into cells one tolerance wide (sorted by cell, not hashed): two points within the
  // tolerance lie in the same or neighbouring cells, so each point checks 27 cells by binary search.
  struct Cell {
    std::int64_t x, y, z;
    bool operator<(const Cell& o) const { return x != o.x ? x < o.x : y != o.y ? y < o.y : z < o.z; }
    bool operator==(const Cell& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  // Saturated to +-2^62 cells (a far point of a hostile file, or a tolerance far below the
  // coordinates, must not overflow the conversion): points that far out share an end cell, and the
  // distance check below still decides. NaN coordinates bin in the lowest cell and weld with nothing.
  auto cell_index = [&](double c) {
    constexpr double kLimit = 4611686018427387904.0;  // 2^62
    const double k = std::floor(c / tolerance);
    return std::int64_t(k > -kLimit ? (k < kLimit ? k : kLimit) : -kLimit);
  };
  auto cell_of = [&](const Vec3& p) { return Cell{cell_index(p.x()), cell_index(p.y()), cell_index(p.z())}; };
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::vector<Cell> cells(n);
  for (std::size_t i = 0; i < n; ++i) cells[i] = cell_of(points[i]);
  tbb::parallel_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return cells[a] < cells[b] || (cells[a] == cells[b] && a < b);
  });
  std::vector<Cell> sorted(n);
  for (std::size_t i = 0; i < n; ++i) sorted[i] = cells[order[i]];
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  const double t2 = tolerance * tolerance;
  for (std::size_t i = 0; i < n; ++i) {
    const Cell c = cells[i];
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const Cell q{c.x + dx, c.y + dy, c.z + dz};
          for (auto it = std::lower_bound(sorted.begin(), sorted.end(), q); it != sorted.end() && *it == q;
               ++it) {
            const std::uint32_t j = order[std::size_t(it - sorted.begin())];
            if (j <= i || !((points[i] - points[j]).squaredNorm() <= t2)) continue;  // NaN: apart
            const std::uint32_t a = find_root(parent, std::uint32_t(i)), b = find_root(parent, j);
            if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the lowest index leads its cluster
          }
        }
  }
  std::vector<std::uint32_t> vertex(n, UINT32_MAX), out(n);
  unique.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t r = find_root(parent, std::uint32_t(i));
    if (vertex[r] == UINT32_MAX) {
      vertex[r] = static_cast<std::uint32_t>(unique.size());
      unique.push_back(points[r]);
    }
    out[i] = vertex[r];
  }
  return out;
}

std::vector<std::uint32_t> weld_seams(const std::vector<Vec3>& points, const std::vector<Tri>& faces,
                                      double tolerance, std::vector<Vec3>& unique) {
  std::vector<Vec3> exact;
  const std::vector<std::uint32_t> first = weld_exact(points, exact);
  // Boundary edges of the exactly welded triangles: undirected edges that one triangle uses
  // (degenerate triangles, which cleaning drops, do not count).
  std::vector<std::uint64_t> edges;
  edges.reserve(faces.size() * 3);
  for (const Tri& f : faces) {
    const std::uint32_t v[3] = {first[f[0]], first[f[1]], first[f[2]]};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = std::min(v[k], v[(k + 1) % 3]), b = std::max(v[k], v[(k + 1) % 3]);
      edges.push_back(a << 32 | b);
    }
  }
  tbb::parallel_sort(edges.begin(), edges.end());
  std::vector<char> on_boundary(exact.size(), 0);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) on_boundary[edges[i] >> 32] = on_boundary[edges[i] & 0xffffffffu] = 1;
    i = j;
  }
  std::vector<std::uint32_t> boundary;  // exact vertices on the boundary
  std::vector<Vec3> boundary_points;
  for (std::uint32_t v = 0; v < exact.size(); ++v)
    if (on_boundary[v]) boundary.push_back(v), boundary_points.push_back(exact[v]);
  std::vector<Vec3> boundary_unique;
  const std::vector<std::uint32_t> seam = weld_within(boundary_points, tolerance, boundary_unique);
  // Renumber: every exact vertex by first occurrence, boundary ones through their seam cluster.
  std::vector<std::uint32_t> cluster(exact.size());
  std::iota(cluster.begin(), cluster.end(), 0u);
  std::vector<std::uint32_t> leader(boundary_unique.size(), UINT32_MAX);
  for (std::size_t k = 0; k < boundary.size(); ++k) {
    std::uint32_t& l = leader[seam[k]];
    if (l == UINT32_MAX) l = boundary[k];
    cluster[boundary[k]] = l;
  }
  std::vector<std::uint32_t> vertex(exact.size(), UINT32_MAX), out(points.size());
  unique.clear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::uint32_t c = cluster[first[i]];
    if (vertex[c] == UINT32_MAX) {
      vertex[c] = static_cast<std::uint32_t>(unique.size());
      unique.push_back(exact[c]);
    }
    out[i] = vertex[c];
  }
  // A seam vertex stands at the mean of its sides, not at whichever side comes first: a candidate
  // that reorders vertices (Draco does) would otherwise move it by up to the seam's width.
  std::vector<std::uint32_t> members(unique.size(), 0);
  std::vector<Vec3> sum(unique.size(), Vec3::Zero());
  for (std::uint32_t v = 0; v < exact.size(); ++v) {
    if (!on_boundary[v]) continue;
    const std::uint32_t u = vertex[cluster[v]];
    if (u == UINT32_MAX) continue;
    sum[u] += exact[v];
    ++members[u];
  }
  for (std::size_t u = 0; u < unique.size(); ++u)
    if (members[u] > 1) unique[u] = sum[u] / members[u];
  return out;
}

}  // namespace jt
