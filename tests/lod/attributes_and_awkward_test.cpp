// Per-corner attributes through simplification, and input OpenMesh cannot take as it is.
#include <gtest/gtest.h>

#include <cmath>

#include "core/primitives.h"
#include "lod/simplify.h"
#include "mesh_checks.h"

namespace {

using jt::Mesh;
using jt::lod::SimplifyOptions;

// A bumpy grid whose texture is cut in two charts along x = 0.5: left faces map (x, y), right faces
// (x + 10, y), so every corner's uv tells which chart its face is in and where its vertex is.
Mesh two_chart_grid(int n) {
  Mesh m = jt::make_grid_plane(n, 1.0);
  for (auto& p : m.positions) p.z() = 0.05 * std::sin(7 * p.x()) * std::cos(4 * p.y());
  const auto nv = static_cast<std::uint32_t>(m.positions.size());
  for (int chart = 0; chart < 2; ++chart)
    for (const auto& p : m.positions) m.texcoords.emplace_back(float(p.x() + 10 * chart), float(p.y()));
  for (const auto& p : m.positions) m.normals.emplace_back(0.f, float(p.x()), 1.f);
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const jt::Tri& t = m.faces[f];
    const double cx = (m.positions[t[0]].x() + m.positions[t[1]].x() + m.positions[t[2]].x()) / 3;
    const std::uint32_t off = cx < 0.5 ? 0 : nv;
    m.texcoord_faces.push_back({t[0] + off, t[1] + off, t[2] + off});
    m.normal_faces.push_back(t);
  }
  return m;
}

// Every corner carries its own vertex's attributes, and all corners of a face are in one chart.
void expect_consistent_corners(const Mesh& m) {
  ASSERT_TRUE(m.has_texcoords());
  ASSERT_TRUE(m.has_normals());
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    int chart = -1;
    for (int k = 0; k < 3; ++k) {
      const jt::Vec3& p = m.positions[m.faces[f][k]];
      const jt::Vec2f& uv = m.texcoords[m.texcoord_faces[f][k]];
      const int c = uv.x() > 5 ? 1 : 0;
      if (chart < 0) chart = c;
      ASSERT_EQ(c, chart) << "face " << f << " spans both charts";
      EXPECT_NEAR(uv.x(), p.x() + 10 * c, 1e-5);
      EXPECT_NEAR(uv.y(), p.y(), 1e-5);
      EXPECT_NEAR(m.normals[m.normal_faces[f][k]].y(), p.x(), 1e-5);
    }
    // The faces of each chart stay on their side of the seam.
    const double cx =
        (m.positions[m.faces[f][0]].x() + m.positions[m.faces[f][1]].x() + m.positions[m.faces[f][2]].x()) /
        3;
    EXPECT_EQ(chart, cx < 0.5 ? 0 : 1)
        << m.positions[m.faces[f][0]].transpose() << " | " << m.positions[m.faces[f][1]].transpose() << " | "
        << m.positions[m.faces[f][2]].transpose();
  }
}

std::size_t seam_vertices(const Mesh& m) {
  std::size_t n = 0;
  for (const auto& p : m.positions) n += std::abs(p.x() - 0.5) < 1e-12 ? 1 : 0;
  return n;
}

TEST(SimplifyAttributes, LockedSeamStaysAndCornersFollowTheirVertices) {
  const Mesh grid = two_chart_grid(30);
  SimplifyOptions opt;
  opt.ratio = 0.2;
  const auto r = jt::lod::simplify(grid, opt);
  EXPECT_TRUE(r.reached_target) << r.limit_reason;
  expect_consistent_corners(r.mesh);
  EXPECT_EQ(seam_vertices(r.mesh), 31u);
  EXPECT_EQ(jt::test::count_edges(r.mesh).nonmanifold, 0u);
}

TEST(SimplifyAttributes, UnlockedSeamSlidesAlongItself) {
  const Mesh grid = two_chart_grid(30);
  SimplifyOptions opt;
  opt.ratio = 0.1;  // the locked boundary alone holds 120 vertices
  opt.lock_seams = false;
  const auto r = jt::lod::simplify(grid, opt);
  EXPECT_TRUE(r.reached_target) << r.limit_reason;
  expect_consistent_corners(r.mesh);
  // Seam vertices may go, but the seam's two ends (on the locked boundary) stay.
  EXPECT_LT(seam_vertices(r.mesh), 31u);
  EXPECT_GE(seam_vertices(r.mesh), 2u);
}

TEST(SimplifyAttributes, ChainLevelsKeepAttributes) {
  const Mesh grid = two_chart_grid(24);
  const auto chain = jt::lod::simplify_chain(grid, {1, 0.5, 0.25});
  ASSERT_EQ(chain.size(), 3u);
  for (const auto& level : chain) expect_consistent_corners(level.mesh);
}

TEST(SimplifyAwkward, FlippedFaceIsWeldedBackNotPunchedOut) {
  Mesh sphere = jt::make_icosphere(1.0, 3);  // 1280 faces
  std::swap(sphere.faces[100][1], sphere.faces[100][2]);
  const auto in = jt::test::count_edges(sphere);
  ASSERT_GT(in.repeated_directed, 0u);
  SimplifyOptions opt;
  opt.ratio = 0.5;
  const auto r = jt::lod::simplify(sphere, opt);
  EXPECT_GE(r.nonmanifold_faces, 1u);
  EXPECT_TRUE(r.reached_target) << r.limit_reason;
  const auto out = jt::test::count_edges(r.mesh);
  EXPECT_EQ(out.boundary, 0u) << "a hole was punched where the flipped face was";
  EXPECT_EQ(out.nonmanifold, 0u);
  EXPECT_EQ(out.repeated_directed, in.repeated_directed);
}

TEST(SimplifyAwkward, FinOnAnEdgeIsKeptAndNothingNewIsNonManifold) {
  Mesh plane = jt::make_grid_plane(20, 1.0);
  for (auto& p : plane.positions) p.z() = 0.03 * std::sin(9 * p.x() + 3 * p.y());
  // A third face on the interior edge of quad (10, 10): a fin standing up from the surface.
  const jt::Tri shared = plane.faces[2 * (10 * 20 + 10)];
  plane.positions.emplace_back(plane.positions[shared[0]] + jt::Vec3(0, 0, 0.2));
  plane.faces.push_back({shared[0], shared[2], std::uint32_t(plane.positions.size() - 1)});
  ASSERT_EQ(jt::test::count_edges(plane).nonmanifold, 1u);
  SimplifyOptions opt;
  opt.ratio = 0.3;
  const auto r = jt::lod::simplify(plane, opt);
  EXPECT_EQ(r.nonmanifold_faces, 1u);
  EXPECT_TRUE(r.reached_target) << r.limit_reason;
  const auto out = jt::test::count_edges(r.mesh);
  EXPECT_EQ(out.nonmanifold, 1u);  // the input's own, welded back; none added
  bool fin_tip = false;
  for (const auto& p : r.mesh.positions) fin_tip |= p.z() > 0.15;
  EXPECT_TRUE(fin_tip);
}

TEST(SimplifyAwkward, RepeatedCornersAndUnusedVerticesDoNotBreakIt) {
  Mesh sphere = jt::make_icosphere(1.0, 3);
  sphere.faces.push_back({5, 5, 7});                 // degenerate: kept as it is, locked
  sphere.positions.emplace_back(jt::Vec3(9, 9, 9));  // unreferenced: dropped
  SimplifyOptions opt;
  opt.ratio = 0.5;
  const auto r = jt::lod::simplify(sphere, opt);
  EXPECT_EQ(r.nonmanifold_faces, 1u);
  EXPECT_TRUE(r.reached_target) << r.limit_reason;
  for (const auto& p : r.mesh.positions) EXPECT_LT(p.norm(), 1.5);
}

TEST(SimplifyAttributes, VertexColoursStayWithTheirVertices) {
  jt::Mesh sphere = jt::make_icosphere(1.0, 3);
  for (const auto& p : sphere.positions)
    sphere.colors.emplace_back(float(0.5 + 0.5 * p.x()), float(0.5 + 0.5 * p.y()), float(0.5 + 0.5 * p.z()));
  jt::lod::SimplifyOptions opt;
  opt.ratio = 0.3;
  const auto r = jt::lod::simplify(sphere, opt);
  ASSERT_TRUE(r.mesh.has_colors());
  for (std::size_t v = 0; v < r.mesh.num_vertices(); ++v)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.mesh.colors[v][k], 0.5 + 0.5 * r.mesh.positions[v][k], 1e-6);
}

}  // namespace
