#include "lod/simplify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/primitives.h"
#include "mesh_checks.h"

namespace {

using jt::Mesh;
using jt::lod::SimplifyOptions;

std::set<std::array<double, 3>> position_set(const Mesh& m) {
  std::set<std::array<double, 3>> s;
  for (const auto& p : m.positions) s.insert({p.x(), p.y(), p.z()});
  return s;
}

void expect_within_one_percent(std::size_t faces, std::size_t target) {
  EXPECT_LE(std::abs(double(faces) - double(target)), 0.01 * double(target) + 1.0)
      << faces << " faces for a target of " << target;
}

TEST(Simplify, ClosedSphereReachesQuarterAndStaysClosedManifold) {
  const Mesh sphere = jt::make_icosphere(1.0, 4);  // 5120 faces
  SimplifyOptions opt;
  opt.ratio = 0.25;
  const auto r = jt::lod::simplify(sphere, opt);
  EXPECT_TRUE(r.reached_target) << r.limit_reason;
  EXPECT_EQ(r.faces, r.mesh.num_faces());
  expect_within_one_percent(r.faces, 1280);
  const auto e = jt::test::count_edges(r.mesh);
  EXPECT_EQ(e.nonmanifold, 0u);
  EXPECT_EQ(e.boundary, 0u);
  EXPECT_EQ(e.repeated_directed, 0u);
  EXPECT_EQ(r.nonmanifold_faces, 0u);
  EXPECT_GT(r.max_quadric_error, 0.0);
  // Half-edge collapses keep surviving vertices in place: every output position is an input one.
  const auto input = position_set(sphere);
  for (const auto& p : r.mesh.positions) EXPECT_TRUE(input.count({p.x(), p.y(), p.z()}));
  // Euler characteristic of a sphere survives.
  const auto edges = 3 * r.mesh.num_faces() / 2;
  EXPECT_EQ(long(r.mesh.num_vertices()) - long(edges) + long(r.mesh.num_faces()), 2);
}

TEST(Simplify, TargetFacesOverridesRatio) {
  const Mesh torus = jt::make_torus(2.0, 0.5, 64, 32);  // 4096 faces
  SimplifyOptions opt;
  opt.target_faces = 1000;
  const auto r = jt::lod::simplify(torus, opt);
  EXPECT_TRUE(r.reached_target);
  expect_within_one_percent(r.faces, 1000);
  const auto e = jt::test::count_edges(r.mesh);
  EXPECT_EQ(e.nonmanifold, 0u);
  EXPECT_EQ(e.boundary, 0u);
  // Genus 1: V - E + F = 0.
  EXPECT_EQ(long(r.mesh.num_vertices()) - long(3 * r.faces / 2) + long(r.faces), 0);
}

TEST(Simplify, LockedBoundaryKeepsEveryBoundaryEdge) {
  Mesh plane = jt::make_grid_plane(40, 1.0);  // 3200 faces, 160 boundary edges
  // A gentle bump so the quadrics differ from vertex to vertex.
  for (auto& p : plane.positions) p.z() = 0.05 * std::sin(6 * p.x()) * std::cos(5 * p.y());
  SimplifyOptions opt;
  opt.ratio = 0.25;
  const auto r = jt::lod::simplify(plane, opt);
  EXPECT_TRUE(r.reached_target) << r.limit_reason;
  expect_within_one_percent(r.faces, 800);
  EXPECT_EQ(jt::test::boundary_segments(r.mesh), jt::test::boundary_segments(plane));
  EXPECT_EQ(jt::test::count_edges(r.mesh).nonmanifold, 0u);
}

TEST(Simplify, UnlockedBoundaryMayMoveAlongItButStaysOneLoop) {
  Mesh plane = jt::make_grid_plane(40, 1.0);
  SimplifyOptions opt;
  opt.ratio = 0.05;
  opt.lock_boundary = false;
  const auto r = jt::lod::simplify(plane, opt);
  EXPECT_TRUE(r.reached_target) << r.limit_reason;
  const auto e = jt::test::count_edges(r.mesh);
  EXPECT_EQ(e.nonmanifold, 0u);
  // A disc keeps V - E + F = 1 and fewer boundary edges than the locked 160.
  const long edges = (3 * long(r.faces) + long(e.boundary)) / 2;
  EXPECT_EQ(long(r.mesh.num_vertices()) - edges + long(r.faces), 1);
  EXPECT_LT(e.boundary, 160u);
}

TEST(Simplify, ReportsWhyATargetCannotBeReached) {
  // Every vertex of a 2x2 grid but the centre is on the locked boundary.
  const Mesh plane = jt::make_grid_plane(2, 1.0);
  SimplifyOptions opt;
  opt.target_faces = 1;
  const auto r = jt::lod::simplify(plane, opt);
  EXPECT_FALSE(r.reached_target);
  EXPECT_FALSE(r.limit_reason.empty());
  EXPECT_EQ(r.faces, r.mesh.num_faces());
  EXPECT_GE(r.faces, 6u);  // the centre vertex can go at most: 8 -> 6 faces
}

TEST(Simplify, RejectsBadRatiosAndIndices) {
  const Mesh sphere = jt::make_icosphere(1.0, 1);
  SimplifyOptions opt;
  opt.ratio = 0.0;
  EXPECT_THROW(jt::lod::simplify(sphere, opt), std::invalid_argument);
  opt.ratio = 1.5;
  EXPECT_THROW(jt::lod::simplify(sphere, opt), std::invalid_argument);
  Mesh broken = sphere;
  broken.faces[3][1] = 9999;
  opt.ratio = 0.5;
  EXPECT_THROW(jt::lod::simplify(broken, opt), std::invalid_argument);
}

TEST(Simplify, ChainIsNestedAndHitsEachRatio) {
  const Mesh sphere = jt::make_icosphere(1.0, 5);  // 20480 faces
  const auto chain = jt::lod::simplify_chain(sphere);
  ASSERT_EQ(chain.size(), 6u);
  EXPECT_EQ(chain[0].faces, sphere.num_faces());
  EXPECT_EQ(chain[0].max_quadric_error, 0.0);
  for (std::size_t i = 0; i < chain.size(); ++i) {
    EXPECT_TRUE(chain[i].reached_target);
    EXPECT_EQ(chain[i].faces, chain[i].mesh.num_faces());
    expect_within_one_percent(chain[i].faces, chain[i].target_faces);
    EXPECT_EQ(jt::test::count_edges(chain[i].mesh).nonmanifold, 0u);
    if (i == 0) continue;
    EXPECT_LT(chain[i].faces, chain[i - 1].faces);
    EXPECT_GE(chain[i].max_quadric_error, chain[i - 1].max_quadric_error);
    EXPECT_DOUBLE_EQ(chain[i].ratio, chain[i - 1].ratio / 2);
    // One pass: a level's vertices are a subset of the level before.
    const auto previous = position_set(chain[i - 1].mesh);
    for (const auto& p : chain[i].mesh.positions) ASSERT_TRUE(previous.count({p.x(), p.y(), p.z()}));
  }
}

TEST(Simplify, ChainStopsWhenALevelCannotGetSmaller) {
  const Mesh plane = jt::make_grid_plane(4, 1.0);  // 32 faces, 9 interior vertices
  const auto chain = jt::lod::simplify_chain(plane, {1, 0.5, 0.25, 0.125, 0.0625});
  ASSERT_GE(chain.size(), 2u);
  ASSERT_LT(chain.size(), 5u);
  EXPECT_FALSE(chain.back().reached_target);
  EXPECT_FALSE(chain.back().limit_reason.empty());
  for (std::size_t i = 1; i < chain.size(); ++i) EXPECT_LT(chain[i].faces, chain[i - 1].faces);
}

}  // namespace
