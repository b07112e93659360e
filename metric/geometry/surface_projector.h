// Closest points on a triangle mesh's surface, and barycentric weights inside one of its faces.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "core/mesh.h"

namespace jt::metric {

// A CGAL AABB tree over the target's triangles, built once; closest() is const and thread-safe, so
// one projector serves concurrent queries (the tuner scores several candidates at once).
//
// The tree is built over the faces in load order, each triangle as (v0, v1, v2) with v0 as its
// reference point, and its k-d tree of seeds is built before the hierarchy, which is what the
// reference MSDM2 implementation's face-graph primitives and call order give. When several faces are
// equally close the one returned depends on both, and the matched curvature depends on the face:
// reversing the face order moves MSDM2 by up to 0.19% on the shared pairs, building the seeds after
// the hierarchy by up to 1e-4.
class SurfaceProjector {
 public:
  struct Hit {
    jt::Vec3 point;
    std::uint32_t face = 0;
    double squared_distance = 0.0;
  };

  // Copies the target's positions and faces. Throws std::invalid_argument on a mesh without faces.
  explicit SurfaceProjector(const jt::Mesh& target);
  ~SurfaceProjector();
  SurfaceProjector(SurfaceProjector&&) noexcept;
  SurfaceProjector& operator=(SurfaceProjector&&) noexcept;
  SurfaceProjector(const SurfaceProjector&) = delete;
  SurfaceProjector& operator=(const SurfaceProjector&) = delete;

  Hit closest(const jt::Vec3& p) const;
  // The geometry the tree was built on (positions and faces only).
  const jt::Mesh& mesh() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Barycentric weights (sum 1) of point p with respect to face f's corners, after projecting p onto
// the face's plane; p outside the triangle gives negative weights. A zero-area face gives 1/3 each.
std::array<double, 3> barycentric_weights(const jt::Mesh& mesh, std::uint32_t f, const jt::Vec3& p);

// The reference MSDM2 implementation's interpolation weights: the Heron areas of the three
// sub-triangles that the query point q (the vertex being matched, NOT its projection on the face)
// forms with the face's edges, normalised to sum 1. A sub-triangle whose Heron product is <= 0 gets
// area 0; only when all three are 0 are the weights equal. Kept because MSDM2 values agree with the
// reference to its printed digits only with this quirk.
std::array<double, 3> heron_weights(const jt::Mesh& mesh, std::uint32_t f, const jt::Vec3& q);

}  // namespace jt::metric
