// Closest points on a triangle mesh, from a bounding-volume hierarchy written for this one query.
//
// SurfaceProjector (CGAL's AABB tree) is what the reference MSDM2 implementation uses, and only it
// reproduces which of several equally close faces the reference picks. This tree answers the same
// question about 4x faster and builds in a fraction of the time, with a rule of its own for ties: the
// smallest squared distance, then the lowest face index. MSDM2 uses it unless asked to reproduce the
// reference's ties (Msdm2Options::reference_ties); the choice moves MSDM2 by at most 0.2% on the
// shared pairs, because at an edge or vertex the matched curvature depends on which face it is read
// from (see heron_weights).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "core/mesh.h"
#include "metric/surface_projector.h"

namespace jt::metric {

class ClosestPointBvh {
 public:
  static constexpr std::uint32_t kNoSeed = std::numeric_limits<std::uint32_t>::max();

  // Builds over the target's faces (their order is the faces' index for ties). Throws
  // std::invalid_argument on a mesh without faces.
  explicit ClosestPointBvh(const jt::Mesh& target);

  // The closest point of the surface to p, its face and squared distance. `seed` (a face, for
  // instance the previous query's) only makes the search faster: the answer does not depend on it.
  // Thread-safe.
  SurfaceProjector::Hit closest(const jt::Vec3& p, std::uint32_t seed = kNoSeed) const;

 private:
  // A box in float, rounded outward so that it contains the double-precision corners; two nodes per
  // cache line. An inner node's left child follows it; `right` is the other's index. A leaf holds
  // `count` triangles from `first` on.
  struct Node {
    float lo[3], hi[3];
    std::uint32_t first_or_right;
    std::uint32_t count;  // 0 for an inner node
  };
  struct Triangle {
    jt::Vec3 a, b, c;
  };

  // A face and its centroid, partitioned in place by the build (no indirection in the comparisons).
  struct BuildItem {
    double centroid[3];
    std::uint32_t face;
  };
  void build(std::uint32_t node, BuildItem* begin, BuildItem* end, const BuildItem* first);
  void test_leaf(const Node& leaf, const jt::Vec3& p, SurfaceProjector::Hit& best) const;
  void test_face(std::uint32_t slot, const jt::Vec3& p, SurfaceProjector::Hit& best) const;

  std::vector<Node> nodes_;
  std::vector<Triangle> triangles_;     // in leaf order
  std::vector<std::uint32_t> face_of_;  // per slot of triangles_, the face index
  std::vector<std::uint32_t> slot_of_;  // per face, its slot
};

// The point of triangle (a, b, c) closest to p. Degenerate triangles (zero area) are handled as
// their longest edge.
jt::Vec3 closest_point_on_triangle(const jt::Vec3& p, const jt::Vec3& a, const jt::Vec3& b,
                                   const jt::Vec3& c);

}  // namespace jt::metric
