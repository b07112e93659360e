// Flat vertex -> neighbour adjacency with the faces on both sides of each edge, for the sphere walks
// of MSDM2's curvature and neighbourhoods.
#pragma once

#include <cstdint>
#include <vector>

#include "core/manifold_split.h"
#include "core/mesh.h"

namespace jt::metric {

// One edge seen from vertex p: its other end, and the faces holding the halfedges to -> p and
// p -> to (-1 where that side is open). Keeping both sides oriented lets the curvature tensor give
// every edge the same sign convention whichever end it is met from.
struct Spoke {
  std::uint32_t to;
  std::int32_t face_in;   // face containing the halfedge to -> p
  std::int32_t face_out;  // face containing the halfedge p -> to
  bool is_border() const { return face_in < 0 || face_out < 0; }
};

// CSR adjacency: spokes(v) are v's neighbours, each once. Built from the faces by sorting halfedges,
// no per-vertex allocation. Meant for meshes where each directed halfedge belongs to at most one face
// (split_non_manifold_like_cgal_loader guarantees it); if one belongs to several, the first face in
// load order is kept.
class MeshGraph {
 public:
  MeshGraph() : offsets_(1, 0) {}  // no vertices
  explicit MeshGraph(const jt::Mesh& mesh);
  // The halfedge structure's rings, in their circulation order (see VertexRings): what MSDM2's walks
  // use, so that they meet the neighbours the reference implementation meets.
  explicit MeshGraph(const jt::VertexRings& rings);

  std::size_t num_vertices() const { return offsets_.size() - 1; }
  const Spoke* begin(std::uint32_t v) const { return spokes_.data() + offsets_[v]; }
  const Spoke* end(std::uint32_t v) const { return spokes_.data() + offsets_[v + 1]; }
  std::uint32_t degree(std::uint32_t v) const { return offsets_[v + 1] - offsets_[v]; }

 private:
  std::vector<std::uint32_t> offsets_;
  std::vector<Spoke> spokes_;
};

// Unit face normals as the reference implementation computes them (cross(v2 - v1, v0 - v1),
// normalised), NaN for a zero-area face: a face without a normal must poison the curvature tensors
// that use it, as it does in the reference, rather than count as flat.
std::vector<jt::Vec3> unit_face_normals_or_nan(const jt::Mesh& mesh);

}  // namespace jt::metric
