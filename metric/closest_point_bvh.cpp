#include "metric/closest_point_bvh.h"

#include <tbb/parallel_invoke.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace jt::metric {

namespace {
constexpr std::uint32_t kLeafSize = 4;

// Nodes of the subtree over n triangles: the split halves are fixed by n, so each subtree's place
// in the node array is known before it is built, and the two halves can be built concurrently.
std::uint32_t subtree_nodes(std::uint32_t n) {
  return n <= kLeafSize ? 1 : 1 + subtree_nodes(n / 2) + subtree_nodes(n - n / 2);
}

float round_down(double x) {
  float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -HUGE_VALF) : f;
}
float round_up(double x) {
  float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, HUGE_VALF) : f;
}

Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len_sq = ab.squaredNorm();
  if (!(len_sq > 0.0)) return a;
  const double t = std::clamp((p - a).dot(ab) / len_sq, 0.0, 1.0);
  return a + t * ab;
}

// A pruned box must be farther than the best face by more than the rounding of either distance,
// so that no face whose computed distance ties or beats the best is ever skipped: the answer is
// then the least (distance, face) over all faces, whatever the seed and the visiting order.
constexpr double kPruneMargin = 1.0 + 1e-12;
}  // namespace

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a;
  // Zero area (or collinear corners): the triangle is a segment, and the closest of its three
  // edges is the answer; the region formulas below would divide by zero.
  const double area_sq = ab.cross(ac).squaredNorm();
  if (!(area_sq > 1e-28 * ab.squaredNorm() * ac.squaredNorm())) {
    const Vec3 candidates[3] = {closest_point_on_segment(p, a, b), closest_point_on_segment(p, b, c),
                                closest_point_on_segment(p, c, a)};
    int best = 0;
    for (int i = 1; i < 3; ++i)
      if ((candidates[i] - p).squaredNorm() < (candidates[best] - p).squaredNorm()) best = i;
    return candidates[best];
  }
  // Which Voronoi region of the triangle (corner, edge or face) p projects into, from the signs of
  // dot products with the edges.
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double inv = 1.0 / (va + vb + vc);
  return a + (vb * inv) * ab + (vc * inv) * ac;
}

ClosestPointBvh::ClosestPointBvh(const Mesh& target) {
  if (target.faces.empty()) throw std::invalid_argument("ClosestPointBvh: the target mesh has no faces");
  const auto n = static_cast<std::uint32_t>(target.faces.size());
  std::vector<BuildItem> items(n);
  for (std::uint32_t f = 0; f < n; ++f) {
    const Tri& t = target.faces[f];
    const Vec3 c = (target.positions[t[0]] + target.positions[t[1]] + target.positions[t[2]]) / 3.0;
    items[f] = {{c.x(), c.y(), c.z()}, f};
  }
  nodes_.resize(subtree_nodes(n));
  triangles_.resize(n);
  face_of_.resize(n);
  slot_of_.resize(n);
  // The split only permutes `items`; the leaves are filled from it after.
  build(0, items.data(), items.data() + n, items.data());
  for (std::uint32_t slot = 0; slot < n; ++slot) {
    const std::uint32_t f = items[slot].face;
    const Tri& t = target.faces[f];
    triangles_[slot] = {target.positions[t[0]], target.positions[t[1]], target.positions[t[2]]};
    face_of_[slot] = f;
    slot_of_[f] = slot;
  }
  // Boxes bottom-up: a node's children come after it, so a reverse pass sees them first.
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    Node& node = nodes_[i];
    if (node.count) {
      Vec3 lo = Vec3::Constant(HUGE_VAL), hi = -lo;
      for (std::uint32_t s = node.first_or_right; s < node.first_or_right + node.count; ++s)
        for (const Vec3* v : {&triangles_[s].a, &triangles_[s].b, &triangles_[s].c}) {
          lo = lo.cwiseMin(*v);
          hi = hi.cwiseMax(*v);
        }
      for (int k = 0; k < 3; ++k) {
        node.lo[k] = round_down(lo[k]);
        node.hi[k] = round_up(hi[k]);
      }
    } else {
      const Node& l = nodes_[i + 1];
      const Node& r = nodes_[node.first_or_right];
      for (int k = 0; k < 3; ++k) {
        node.lo[k] = std::min(l.lo[k], r.lo[k]);
        node.hi[k] = std::max(l.hi[k], r.hi[k]);
      }
    }
  }
}

void ClosestPointBvh::build(std::uint32_t node, BuildItem* begin, BuildItem* end, const BuildItem* first) {
  const auto n = static_cast<std::uint32_t>(end - begin);
  if (n <= kLeafSize) {
    nodes_[node].first_or_right = static_cast<std::uint32_t>(begin - first);
    nodes_[node].count = n;
    return;
  }
  // Median split across the centroids' widest axis.
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const BuildItem* it = begin; it != end; ++it)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], it->centroid[k]);
      hi[k] = std::max(hi[k], it->centroid[k]);
    }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
  BuildItem* mid = begin + n / 2;
  std::nth_element(begin, mid, end, [axis](const BuildItem& x, const BuildItem& y) {
    return x.centroid[axis] < y.centroid[axis];
  });
  const std::uint32_t right = node + 1 + subtree_nodes(n / 2);
  nodes_[node].first_or_right = right;
  nodes_[node].count = 0;
  auto left_half = [&] { build(node + 1, begin, mid, first); };
  auto right_half = [&] { build(right, mid, end, first); };
  if (n > 8192)
    tbb::parallel_invoke(left_half, right_half);
  else {
    left_half();
    right_half();
  }
}

void ClosestPointBvh::test_face(std::uint32_t slot, const Vec3& p, SurfaceProjector::Hit& best) const {
  const Triangle& t = triangles_[slot];
  const Vec3 q = closest_point_on_triangle(p, t.a, t.b, t.c);
  const double d2 = (q - p).squaredNorm();
  const std::uint32_t face = face_of_[slot];
  if (d2 < best.squared_distance || (d2 == best.squared_distance && face < best.face)) {
    best.point = q;
    best.face = face;
    best.squared_distance = d2;
  }
}

void ClosestPointBvh::test_leaf(const Node& leaf, const Vec3& p, SurfaceProjector::Hit& best) const {
  for (std::uint32_t s = leaf.first_or_right; s < leaf.first_or_right + leaf.count; ++s)
    test_face(s, p, best);
}

SurfaceProjector::Hit ClosestPointBvh::closest(const Vec3& p, std::uint32_t seed) const {
  SurfaceProjector::Hit best;
  best.face = std::numeric_limits<std::uint32_t>::max();
  best.squared_distance = HUGE_VAL;
  if (seed < slot_of_.size()) test_face(slot_of_[seed], p, best);
  // Written so that the compiler emits max and conditional moves: the pruning decisions are
  // unpredictable, and a mispredicted branch per node cost more than the box tests themselves.
  auto box_distance = [&](const Node& node) {
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double below = static_cast<double>(node.lo[k]) - p[k];
      const double above = p[k] - static_cast<double>(node.hi[k]);
      double d = below > above ? below : above;
      d = d > 0.0 ? d : 0.0;
      sum += d * d;
    }
    return sum;
  };
  struct Pending {
    std::uint32_t node;
    double distance;
  };
  Pending stack[64];
  int top = 0;
  std::uint32_t current = 0;
  for (;;) {
    const Node& node = nodes_[current];
    if (node.count) {
      test_leaf(node, p, best);
    } else {
      const std::uint32_t left = current + 1, right = node.first_or_right;
      const double dl = box_distance(nodes_[left]), dr = box_distance(nodes_[right]);
      const double bound = best.squared_distance * kPruneMargin;
      const bool left_first = dl <= dr;
      const std::uint32_t near = left_first ? left : right, far = left_first ? right : left;
      const double d_near = left_first ? dl : dr, d_far = left_first ? dr : dl;
      // The far child is pushed unconditionally and kept only when it can hold a closer face.
      stack[top] = {far, d_far};
      top += d_far <= bound;
      if (d_near <= bound) {
        current = near;
        continue;
      }
    }
    // The next pending box that can still hold something as close as the best.
    const double bound = best.squared_distance * kPruneMargin;
    while (top > 0 && stack[top - 1].distance > bound) --top;
    if (top == 0) break;
    current = stack[--top].node;
  }
  // Only non-finite coordinates leave no face chosen; answer with face 0 rather than an index past
  // the end.
  if (best.face == std::numeric_limits<std::uint32_t>::max()) {
    best.face = 0;
    const Triangle& t = triangles_[slot_of_[0]];
    best.point = closest_point_on_triangle(p, t.a, t.b, t.c);
    best.squared_distance = (best.point - p).squaredNorm();
  }
  return best;
}

}  // namespace jt::metric
