// Topology facts on meshes whose answers are known by construction.
#include "core/topology.h"

#include "core/primitives.h"
#include "support/test_support.h"

namespace {

TEST(Topology, ClosedSphere) {
  const jt::Mesh m = jt::make_icosphere(1.0, 2);
  const jt::TopologyFacts t = jt::topology_facts(m);
  EXPECT_EQ(t.boundary_edges, 0u);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.non_manifold_vertices, 0u);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.edges, m.num_faces() * 3 / 2);
  // Euler characteristic of a sphere.
  EXPECT_EQ(
      static_cast<long>(m.num_vertices()) - static_cast<long>(t.edges) + static_cast<long>(m.num_faces()), 2);
}

TEST(Topology, GridBoundaryAndFlags) {
  const int n = 5;
  const jt::Mesh m = jt::make_grid_plane(n, 1.0);
  const jt::TopologyFacts t = jt::topology_facts(m);
  EXPECT_EQ(t.boundary_edges, 4u * n);
  EXPECT_EQ(t.components, 1u);
  const auto flags = jt::boundary_vertex_flags(m);
  std::size_t on_boundary = 0;
  for (auto f : flags) on_boundary += f;
  EXPECT_EQ(on_boundary, 4u * n);
}

TEST(Topology, TorusHasGenusOne) {
  const jt::Mesh m = jt::make_torus(2.0, 0.5, 24, 12);
  const jt::TopologyFacts t = jt::topology_facts(m);
  EXPECT_EQ(t.boundary_edges, 0u);
  EXPECT_EQ(
      static_cast<long>(m.num_vertices()) - static_cast<long>(t.edges) + static_cast<long>(m.num_faces()), 0);
}

TEST(Topology, BowTieVertexIsNonManifold) {
  jt::Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  m.faces = {{0, 1, 2}, {0, 3, 4}};
  const jt::TopologyFacts t = jt::topology_facts(m);
  EXPECT_EQ(t.non_manifold_vertices, 1u);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.boundary_edges, 6u);
  EXPECT_EQ(t.components, 1u);
}

TEST(Topology, FinEdgeIsNonManifold) {
  jt::Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  m.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const jt::TopologyFacts t = jt::topology_facts(m);
  EXPECT_EQ(t.non_manifold_edges, 1u);
  EXPECT_EQ(t.non_manifold_vertices, 2u);
}

TEST(Topology, ComponentsAndIsolatedVertices) {
  jt::Mesh a = jt::make_icosphere(1.0, 1), b = jt::make_icosphere(1.0, 1);
  const auto offset = static_cast<std::uint32_t>(a.positions.size());
  for (const auto& p : b.positions) a.positions.push_back(p + jt::Vec3(5, 0, 0));
  for (const auto& f : b.faces) a.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  a.positions.push_back(jt::Vec3(9, 9, 9));  // used by no face
  const jt::TopologyFacts t = jt::topology_facts(a);
  EXPECT_EQ(t.components, 2u);
  EXPECT_EQ(t.isolated_vertices, 1u);
  std::vector<std::uint32_t> labels;
  EXPECT_EQ(jt::connected_components(a, labels), 3u);
  EXPECT_EQ(labels[0], 0u);
  EXPECT_EQ(labels[offset], 1u);
  EXPECT_EQ(labels.back(), 2u);
}

}  // namespace
