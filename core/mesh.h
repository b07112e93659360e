// The indexed triangle mesh every module works on.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace jt {

using Vec3 = Eigen::Vector3d;
using Vec3f = Eigen::Vector3f;
using Vec2f = Eigen::Vector2f;
using Tri = std::array<std::uint32_t, 3>;

struct BBox {
  Vec3 min = Vec3::Constant(0.0);
  Vec3 max = Vec3::Constant(0.0);
  Vec3 extent() const { return max - min; }
  double largest_side() const { return extent().maxCoeff(); }
  double diagonal() const { return extent().norm(); }
  Vec3 center() const { return 0.5 * (min + max); }
};

// Triangles over double positions. Normals and texture coordinates keep their own index triples
// (one per face, as OBJ and Draco store them), so a seam does not split the welded geometry that the
// metrics compare; writers that need per-vertex attributes (glTF) split at seams themselves.
struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Tri> faces;

  // Optional attributes. When present, the *_faces array has exactly faces.size() entries, each
  // indexing into the attribute's value array.
  std::vector<Vec3f> normals;
  std::vector<Tri> normal_faces;
  std::vector<Vec2f> texcoords;
  std::vector<Tri> texcoord_faces;

  // Optional per-vertex colour, RGB in [0, 1]; empty or positions.size() entries.
  std::vector<Vec3f> colors;

  std::size_t num_vertices() const { return positions.size(); }
  std::size_t num_faces() const { return faces.size(); }
  bool has_normals() const { return !normals.empty() && normal_faces.size() == faces.size(); }
  bool has_texcoords() const { return !texcoords.empty() && texcoord_faces.size() == faces.size(); }
  bool has_colors() const { return !colors.empty() && colors.size() == positions.size(); }

  BBox bbox() const;
  // Drops every optional attribute: the welded geometry the metrics compare.
  Mesh geometry_only() const;
};

// Unit normal of face f; zero for a zero-area face.
Vec3 face_normal(const Mesh& mesh, std::size_t f);
double face_area(const Mesh& mesh, std::size_t f);
double surface_area(const Mesh& mesh);

}  // namespace jt
