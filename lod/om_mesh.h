// jt::Mesh <-> OpenMesh half-edge mesh for the decimater (internal to lod/).
#pragma once

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cstdint>
#include <vector>

#include "core/mesh.h"

namespace jt::lod {

struct OmTraits : public OpenMesh::DefaultTraits {
  // Double positions: the input is double and the quadrics are evaluated in double.
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::PrevHalfedge);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
};
using OmBaseMesh = OpenMesh::TriMesh_ArrayKernelT<OmTraits>;

// The decimater asks is_collapse_ok() of every candidate collapse. Debian's libOpenMeshCore is built
// with assertions, and its out-of-line is_collapse_ok() pays for a checked property lookup (string
// compares) and a heap-allocated list on every call: a third of the whole chain's time. This mesh
// type answers the same question inline — the decimater template calls it through the derived type —
// with a per-vertex stamp array for the one-ring test.
struct OmMesh : public OmBaseMesh {
  // Whether collapsing v0 -> v1 along `v0v1` keeps the mesh a manifold with the same topology: the
  // link condition (the only vertices adjacent to both ends are the apexes of the edge's faces),
  // plus the boundary cases (no ear triangle whose other two edges are both boundary, no interior
  // edge joining two boundary vertices).
  bool is_collapse_ok(HalfedgeHandle v0v1);

 private:
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
};

constexpr std::uint32_t kNoIndex = 0xffffffffu;

// The input as a half-edge mesh. Faces OpenMesh cannot attach (an edge already used twice or in the
// same direction, a pinched vertex, repeated corners) get private copies of their three vertices;
// those copies, the originals and the originals' one-rings are locked, so nothing around them changes
// and welding the copies back (source_vertex) restores the input's connectivity exactly.
struct OmBuild {
  OmMesh mesh;
  // For every OpenMesh vertex: the input vertex it stands for (copies point at their original).
  std::vector<std::uint32_t> source_vertex;
  // Per halfedge h with a face: the input corner (3 * face + k) whose attributes the corner of
  // face(h) at to_vertex(h) carries. Kept up to date through collapses by the corner module.
  OpenMesh::HPropHandleT<std::uint32_t> corner;
  std::size_t nonmanifold_faces = 0;
  std::size_t split_locked_vertices = 0;  // vertices locked because of those faces
};

// Throws std::invalid_argument for a face index out of range.
void build_om_mesh(const jt::Mesh& input, OmBuild& out);

// The live part of the mesh as a jt::Mesh: copies welded to their originals, unused vertices and
// attribute values dropped, attributes taken from each corner's input corner. `live_faces` sizes the
// output arrays.
jt::Mesh extract_mesh(const OmBuild& build, const jt::Mesh& input, std::size_t live_faces);

// Whether the corners `a` and `b` of the input carry the same normal and texture coordinate.
bool same_corner_attributes(const jt::Mesh& input, std::uint32_t a, std::uint32_t b);

}  // namespace jt::lod
