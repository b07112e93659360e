// MSDM2's sphere walks: per-thread scratch with a visited-stamp array (shared by the curvature and
// neighbourhood walks), the curvature walk's edge-clipping rule, and the nested walk the curvature
// regions use. The neighbourhood walk (msdm2_neighbourhood.cpp) follows the same traversal with its
// own clipping rule, written out there.
#pragma once

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/mesh.h"
#include "metric/geometry/mesh_graph.h"

namespace jt::metric {

// Reused across the walks one thread does, so a walk allocates nothing once the buffers have grown.
// A walk grows the regions of up to kMaxRadii radii at once; each vertex keeps the set of regions it
// has joined as a bit mask, valid iff its stamp equals the walk's number (no clearing per walk).
class WalkScratch {
 public:
  static constexpr int kMaxRadii = 8;
  using Mask = std::uint8_t;
  struct Entry {
    std::uint32_t vertex;
    Mask scales;  // regions the vertex joined when pushed, still to be grown from it
  };

  void begin(std::size_t num_vertices) {
    if (marks_.size() != num_vertices) marks_.assign(num_vertices, Mark{});
    if (++current_ == 0) {  // wrapped: old stamps could collide with new walk numbers
      std::fill(marks_.begin(), marks_.end(), Mark{});
      current_ = 1;
    }
    stack.clear();
  }
  Mask regions(std::uint32_t v) const { return marks_[v].stamp == current_ ? marks_[v].mask : Mask(0); }
  void join(std::uint32_t v, Mask scales) { marks_[v] = {current_, static_cast<Mask>(regions(v) | scales)}; }
  // Field by field, for the reason given in msdm2_neighbourhood.cpp's push().
  void push(std::uint32_t v, Mask scales) {
    Entry& e = stack.emplace_back();
    e.vertex = v;
    e.scales = scales;
  }
  std::vector<Entry> stack;

 private:
  // Stamp and mask side by side: the walk reads both for every edge it meets, one cache line.
  struct Mark {
    std::uint32_t stamp = 0;
    Mask mask = 0;
  };
  std::vector<Mark> marks_;
  std::uint32_t current_ = 0;
};

// Clips the edge vector `edge` starting at p (inside the sphere of centre o and radius r) to the
// sphere. Returns true when the edge leaves the sphere (edge is shortened to the crossing), false
// when it ends inside. Rules of the curvature walk: an edge with squared length below DBL_EPSILON
// counts as inside; a negative discriminant (rounding) counts as clipped with the edge unchanged.
inline bool clip_to_sphere_curvature(const Vec3& o, double r, const Vec3& p, Vec3& edge) {
  const Vec3 w = p - o;
  const double a = edge.dot(edge);
  if (std::fabs(a) < DBL_EPSILON) return false;
  const double b = 2.0 * edge.dot(w);
  const double c = w.dot(w) - r * r;
  const double delta = b * b - 4.0 * a * c;
  if (delta < 0.0) return true;
  const double t = (-b + std::sqrt(delta)) / (2.0 * a);
  if (t >= 1.0) return false;
  edge *= t;
  return true;
}

}  // namespace jt::metric

namespace jt::metric {

// Grows MSDM2's sphere regions around vertex o for several radii in one pass, producing exactly what
// one walk per radius would: from a region vertex p the edge to a neighbour w is taken when p is o or
// the edge points outward, (w - p)·(p - o) > 0; it is clipped to each radius' sphere for which p is in
// the region; where it is not clipped, w joins that radius' region. Sharing the pass saves the
// adjacency reads and outward tests, which dominate the walks.
//
// position(v) gives a vertex's position; clip(o, r, p, edge&) is one of the clip rules above.
// on_edge(p, spoke, edge, scales, clipped, was_clipped) is called once per taken edge with the bit
// mask of radii it was taken for, and per radius index its clipped vector and whether it was clipped.
// on_join(w, scales) is called when w joins the regions in the mask `scales` (o joins all at start,
// without a call).
template <class Position, class Clip, class OnEdge, class OnJoin>
void nested_sphere_walk(const MeshGraph& graph, std::size_t num_vertices, const Position& position,
                        std::uint32_t o, const double* radii, int num_radii, WalkScratch& scratch,
                        const Clip& clip, const OnEdge& on_edge, const OnJoin& on_join) {
  using Mask = WalkScratch::Mask;
  const Mask all = static_cast<Mask>((1u << num_radii) - 1);
  const Vec3 origin = position(o);
  Vec3 clipped[WalkScratch::kMaxRadii];
  bool was_clipped[WalkScratch::kMaxRadii];
  // An edge of positive length whose far end is inside the sphere by a relative margin of 1e-6 in
  // r² is unclipped under both rules, with the edge unchanged: the crossing parameter the rules
  // compute is then above 1 by far more than its rounding error (the margin in t grows with r/|e|
  // as that error does). Deciding these edges from |w - o|² skips the quadratic, its square root
  // and division for the interior of the region, and gives exactly what the rules give.
  double surely_inside[WalkScratch::kMaxRadii];
  for (int i = 0; i < num_radii; ++i) surely_inside[i] = radii[i] * radii[i] * (1.0 - 1e-6);
  scratch.begin(num_vertices);
  scratch.join(o, all);
  scratch.push(o, all);
  while (!scratch.stack.empty()) {
    const auto [p, scales] = scratch.stack.back();
    scratch.stack.pop_back();
    const Vec3 pp = position(p);
    for (const Spoke* s = graph.begin(p); s != graph.end(p); ++s) {
      const Vec3& far = position(s->to);
      const Vec3 edge = far - pp;
      if (p != o && !(edge.dot(pp - origin) > 0.0)) continue;
      const double far_sq = edge.dot(edge) > 0.0 ? (far - origin).squaredNorm() : HUGE_VAL;
      Mask entered = 0;
      for (int i = 0; i < num_radii; ++i) {
        if (!(scales >> i & 1)) continue;
        clipped[i] = edge;
        was_clipped[i] = far_sq < surely_inside[i] ? false : clip(origin, radii[i], pp, clipped[i]);
        if (!was_clipped[i]) entered |= static_cast<Mask>(1u << i);
      }
      on_edge(p, *s, edge, scales, clipped, was_clipped);
      const Mask fresh = static_cast<Mask>(entered & ~scratch.regions(s->to));
      if (fresh) {
        scratch.join(s->to, fresh);
        on_join(s->to, fresh);
        scratch.push(s->to, fresh);
      }
    }
  }
}

}  // namespace jt::metric
