// MSDM2's adjacency comes from the halfedge structure's rings (VertexRings), because that is how
// the reference implementation's walks meet neighbours. On manifold meshes the rings are exactly
// the faces' edges; at a vertex where a closed umbrella and open fans meet, the ring covers one of
// them only.
#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>
#include <vector>

#include "core/manifold_split.h"
#include "core/mesh_io.h"
#include "core/primitives.h"
#include "metric/geometry/mesh_graph.h"
#include "support/test_support.h"

namespace {

using Neighbours = std::vector<std::tuple<std::uint32_t, std::int32_t, std::int32_t>>;

Neighbours neighbours(const jt::metric::MeshGraph& graph, std::uint32_t v) {
  Neighbours out;
  for (const auto* s = graph.begin(v); s != graph.end(v); ++s)
    out.emplace_back(s->to, s->face_in, s->face_out);
  std::sort(out.begin(), out.end());
  return out;
}

void expect_rings_equal_face_edges(const jt::Mesh& mesh) {
  jt::VertexRings rings;
  jt::ManifoldSplitReport report;
  const jt::Mesh split = jt::split_non_manifold_like_cgal_loader(mesh, &report, &rings);
  ASSERT_EQ(report.duplicated_corners, 0u);
  const jt::metric::MeshGraph from_rings(rings), from_faces(split);
  ASSERT_EQ(from_rings.num_vertices(), from_faces.num_vertices());
  for (std::uint32_t v = 0; v < from_faces.num_vertices(); ++v)
    ASSERT_EQ(neighbours(from_rings, v), neighbours(from_faces, v)) << "vertex " << v;
}

TEST(VertexRings, AreTheFacesEdgesOnManifoldMeshes) {
  expect_rings_equal_face_edges(jt::make_torus(1.0, 0.3, 24, 12));  // closed
  expect_rings_equal_face_edges(jt::make_grid_plane(9, 1.0));       // open, with a border
  expect_rings_equal_face_edges(jt::make_cylinder(0.5, 1.0, 16, 4));
}

TEST(VertexRings, CoverOneUmbrellaWhereSeveralMeetAtAVertex) {
  // Around vertex 0: an open fan (0,6,3), a closed umbrella (5,7,2) and another open fan (0,1,4).
  // The loader accepts every face (vertex 0 is a border vertex whenever a face is added), and the
  // halfedge cycle from 0 then runs through the first fan only.
  jt::Mesh mesh;
  for (int i = 0; i < 8; ++i) mesh.positions.push_back({double(i), double(i * i % 7), double(i % 3)});
  mesh.faces = {{0, 6, 3}, {0, 5, 7}, {0, 7, 2}, {0, 1, 4}, {0, 2, 5}};
  jt::VertexRings rings;
  jt::ManifoldSplitReport report;
  const jt::Mesh split = jt::split_non_manifold_like_cgal_loader(mesh, &report, &rings);
  EXPECT_EQ(report.duplicated_corners, 0u);
  EXPECT_EQ(split.faces.size(), 5u);
  const jt::metric::MeshGraph from_rings(rings), from_faces(split);
  EXPECT_EQ(from_faces.degree(0), 7u);
  EXPECT_EQ(neighbours(from_rings, 0), (Neighbours{{3, 0, -1}, {6, -1, 0}}));
  // Every other vertex lies in one umbrella, where the ring is complete.
  for (std::uint32_t v = 1; v < 8; ++v) EXPECT_EQ(neighbours(from_rings, v), neighbours(from_faces, v)) << v;
}

// Each spoke's faces must be the split mesh's faces (same numbering) holding w -> v and v -> w.
jt::ManifoldSplitReport expect_spokes_name_their_faces(const jt::Mesh& mesh) {
  jt::VertexRings rings;
  jt::ManifoldSplitReport report;
  const jt::Mesh split = jt::split_non_manifold_like_cgal_loader(mesh, &report, &rings);
  auto holds = [&](std::int32_t f, std::uint32_t from, std::uint32_t to) {
    const jt::Tri& t = split.faces[static_cast<std::size_t>(f)];
    for (int i = 0; i < 3; ++i)
      if (t[i] == from && t[(i + 1) % 3] == to) return true;
    return false;
  };
  EXPECT_EQ(rings.offsets.size(), split.num_vertices() + 1);
  for (std::uint32_t v = 0; v < split.num_vertices(); ++v)
    for (std::uint32_t i = rings.offsets[v]; i < rings.offsets[v + 1]; ++i) {
      const auto& s = rings.spokes[i];
      EXPECT_TRUE(s.face_in >= 0 || s.face_out >= 0);
      EXPECT_TRUE(s.face_in < 0 || holds(s.face_in, s.to, v)) << v << " " << s.to;
      EXPECT_TRUE(s.face_out < 0 || holds(s.face_out, v, s.to)) << v << " " << s.to;
    }
  return report;
}

TEST(VertexRings, SpokesNameTheSplitMeshFaces) {
  expect_spokes_name_their_faces(jt::make_grid_plane(6, 1.0));
  jt::Mesh pinched;
  for (int i = 0; i < 8; ++i) pinched.positions.push_back({double(i), double(i * i % 7), double(i % 3)});
  // Includes a face that cannot be added as it is (an edge already used in that direction), so the
  // split duplicates corners and numbers faces past it.
  pinched.faces = {{0, 6, 3}, {0, 5, 7}, {0, 7, 2}, {0, 1, 4}, {0, 2, 5}, {0, 6, 1}, {0, 6, 3}};
  EXPECT_GT(expect_spokes_name_their_faces(pinched).duplicated_corners, 0u);
}

TEST(VertexRings, SpokesNameTheFacesOfANonManifoldSharedMesh) {
  JT_REQUIRE_SHARED();
  // lionstatue.obj is non-manifold: the split duplicates corners of some faces.
  const auto report = expect_spokes_name_their_faces(
      jt::load_mesh((jt::test::shared_dir() / "meshes" / "lionstatue.obj").string()).mesh);
  EXPECT_GT(report.duplicated_corners, 0u);
}

}  // namespace
