#include "metric/geometry/gaussian_curvature.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>

namespace jt::metric {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

namespace {

// v is open when some next has no matching prev or some prev no matching next (see below).
template <typename Next, typename Prev>
bool sets_differ(std::uint32_t n_corners, const Next& next, const Prev& prev) {
  for (std::uint32_t i = 0; i < n_corners; ++i) {
    bool next_reversed = false, prev_reversed = false;
    for (std::uint32_t j = 0; j < n_corners; ++j) {
      next_reversed |= prev(j) == next(i);
      prev_reversed |= next(j) == prev(i);
    }
    if (!next_reversed || !prev_reversed) return true;
  }
  return false;
}

}  // namespace

bool is_directed_boundary(const Mesh& mesh, const VertexCorners& vc, std::size_t v) {
  // Everything needed is in v's own corner fan: an edge v->n exists reversed iff some face has a
  // corner at v whose previous vertex is n, and an edge p->v exists reversed iff some corner at v
  // has next vertex p. So v is a boundary vertex exactly when the sets {next} and {prev} of its
  // corners differ: no global edge table, and every vertex is checked independently.
  const std::uint32_t b = vc.begin(v), n_corners = vc.end(v) - b;
  constexpr std::uint32_t kCached = 32;  // fans up to this size are compared from the stack
  if (n_corners <= kCached) {
    std::uint32_t next[kCached], prev[kCached];
    for (std::uint32_t i = 0; i < n_corners; ++i) {
      next[i] = next_vertex(mesh, vc.corners[b + i]);
      prev[i] = prev_vertex(mesh, vc.corners[b + i]);
    }
    return sets_differ(
        n_corners, [&](std::uint32_t i) { return next[i]; }, [&](std::uint32_t i) { return prev[i]; });
  }
  return sets_differ(
      n_corners, [&](std::uint32_t i) { return next_vertex(mesh, vc.corners[b + i]); },
      [&](std::uint32_t i) { return prev_vertex(mesh, vc.corners[b + i]); });
}

std::vector<std::uint8_t> directed_boundary_vertices(const Mesh& mesh, const VertexCorners& vc) {
  std::vector<std::uint8_t> boundary(mesh.positions.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, boundary.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v)
                        boundary[v] = is_directed_boundary(mesh, vc, v) ? 1 : 0;
                    });
  return boundary;
}

double vertex_angle_sum(const VertexCorners& vc, const double* cosines, std::size_t v) {
  double sum = 0.0;
  for (std::uint32_t i = vc.begin(v); i < vc.end(v); ++i) sum += std::acos(cosines[vc.corners[i]]);
  return sum;
}

double angle_defect(const Mesh& mesh, const VertexCorners& vc, const double* cosines, std::size_t v) {
  if (vc.begin(v) == vc.end(v)) return 0.0;
  return (is_directed_boundary(mesh, vc, v) ? kPi : 2.0 * kPi) - vertex_angle_sum(vc, cosines, v);
}

std::vector<double> gaussian_curvature(const Mesh& mesh) {
  const VertexCorners vc = build_vertex_corners(mesh);  // checks the indices first
  FmpdVector<double> cosines;
  fmpd_corner_cosines(mesh, cosines);
  std::vector<double> k(mesh.positions.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, k.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v)
                        k[v] = angle_defect(mesh, vc, cosines.data(), v);
                    });
  return k;
}

}  // namespace jt::metric
