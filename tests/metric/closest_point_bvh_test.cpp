#include "metric/closest_point_bvh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/primitives.h"
#include "support/test_support.h"

namespace {

using jt::Vec3;
using jt::metric::closest_point_on_triangle;
using jt::metric::ClosestPointBvh;

TEST(ClosestPointOnTriangle, EachRegionOfTheTriangle) {
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  // Inside: straight down onto the plane.
  EXPECT_TRUE(closest_point_on_triangle(Vec3(0.5, 0.5, 3), a, b, c).isApprox(Vec3(0.5, 0.5, 0)));
  // Corners.
  EXPECT_EQ(closest_point_on_triangle(Vec3(-1, -1, 1), a, b, c), a);
  EXPECT_EQ(closest_point_on_triangle(Vec3(3, -0.5, 0), a, b, c), b);
  EXPECT_EQ(closest_point_on_triangle(Vec3(-0.5, 3, 0), a, b, c), c);
  // Edges.
  EXPECT_TRUE(closest_point_on_triangle(Vec3(1, -1, 0), a, b, c).isApprox(Vec3(1, 0, 0)));
  EXPECT_TRUE(closest_point_on_triangle(Vec3(-1, 1, 0), a, b, c).isApprox(Vec3(0, 1, 0)));
  EXPECT_TRUE(closest_point_on_triangle(Vec3(2, 2, 0), a, b, c).isApprox(Vec3(1, 1, 0)));
}

TEST(ClosestPointOnTriangle, ZeroAreaTrianglesAreSegmentsOrPoints) {
  // Collinear corners, the middle one listed last: the triangle is the segment a-b.
  const Vec3 a(0, 0, 0), b(4, 0, 0), c(1, 0, 0);
  EXPECT_TRUE(closest_point_on_triangle(Vec3(3, 1, 0), a, b, c).isApprox(Vec3(3, 0, 0)));
  EXPECT_EQ(closest_point_on_triangle(Vec3(6, 1, 0), a, b, c), b);
  // All three corners at one point.
  const Vec3 p(1, 2, 3);
  EXPECT_EQ(closest_point_on_triangle(Vec3(0, 0, 0), p, p, p), p);
  // Finite in every case.
  const Vec3 q = closest_point_on_triangle(Vec3(0.3, 0.7, -2), a, a, b);
  EXPECT_TRUE(q.allFinite());
}

// The least (squared distance, face) over all faces, by brute force.
jt::metric::SurfaceProjector::Hit brute_force(const jt::Mesh& mesh, const Vec3& p) {
  jt::metric::SurfaceProjector::Hit best;
  best.squared_distance = HUGE_VAL;
  for (std::uint32_t f = 0; f < mesh.num_faces(); ++f) {
    const auto& t = mesh.faces[f];
    const Vec3 q =
        closest_point_on_triangle(p, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best.squared_distance) best = {q, f, d2};
  }
  return best;
}

// A noisy sphere with duplicated faces, a zero-area face and a coincident copy of a vertex, so that
// ties and degenerate faces occur.
jt::Mesh awkward_mesh() {
  jt::Mesh mesh = jt::test::with_uniform_noise(jt::make_icosphere(1.0, 3), 0.02, 7);
  const std::size_t faces = mesh.num_faces();
  for (std::size_t f = 0; f < faces; f += 17) mesh.faces.push_back(mesh.faces[f]);
  const auto v0 = mesh.faces[0][0], v1 = mesh.faces[0][1];
  mesh.faces.push_back({v0, v1, v0});
  mesh.positions.push_back(mesh.positions[v1]);
  mesh.faces.push_back({v0, static_cast<std::uint32_t>(mesh.positions.size() - 1), mesh.faces[1][2]});
  return mesh;
}

TEST(ClosestPointBvh, AgreesWithBruteForceIncludingTies) {
  const jt::Mesh mesh = awkward_mesh();
  const ClosestPointBvh tree(mesh);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  std::vector<Vec3> queries;
  for (int i = 0; i < 2000; ++i) queries.emplace_back(u(rng), u(rng), u(rng));
  // The vertices themselves: their closest point is shared by every face around them, the worst
  // case for ties.
  for (const Vec3& v : mesh.positions) queries.push_back(v);
  for (const Vec3& q : queries) {
    const auto expected = brute_force(mesh, q);
    const auto hit = tree.closest(q);
    ASSERT_EQ(hit.face, expected.face) << q.transpose();
    ASSERT_EQ(hit.squared_distance, expected.squared_distance);
    ASSERT_EQ(hit.point, expected.point);
  }
}

TEST(ClosestPointBvh, TheSeedOnlySpeedsTheSearch) {
  const jt::Mesh mesh = awkward_mesh();
  const ClosestPointBvh tree(mesh);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.3, 1.3);
  std::uniform_int_distribution<std::uint32_t> face(0, static_cast<std::uint32_t>(mesh.num_faces() - 1));
  for (int i = 0; i < 1000; ++i) {
    const Vec3 q(u(rng), u(rng), u(rng));
    const auto unseeded = tree.closest(q);
    const auto seeded = tree.closest(q, face(rng));
    EXPECT_EQ(seeded.face, unseeded.face);
    EXPECT_EQ(seeded.squared_distance, unseeded.squared_distance);
  }
}

TEST(ClosestPointBvh, LargeMeshBuildsInParallelAndStaysExact) {
  // Over 8192 faces the two halves of the top splits are built concurrently.
  const jt::Mesh mesh = jt::test::with_uniform_noise(jt::make_icosphere(1.0, 6), 0.001, 11);
  ASSERT_GT(mesh.num_faces(), 8192u);
  const ClosestPointBvh tree(mesh);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int i = 0; i < 200; ++i) {
    const Vec3 q(u(rng), u(rng), u(rng));
    const auto expected = brute_force(mesh, q);
    const auto hit = tree.closest(q);
    EXPECT_EQ(hit.face, expected.face);
    EXPECT_EQ(hit.squared_distance, expected.squared_distance);
  }
}

TEST(ClosestPointBvh, OneTriangleAndNoTriangle) {
  jt::Mesh one;
  one.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  one.faces = {{0, 1, 2}};
  const ClosestPointBvh tree(one);
  const auto hit = tree.closest(Vec3(0.25, 0.25, 1));
  EXPECT_EQ(hit.face, 0u);
  EXPECT_NEAR(hit.squared_distance, 1.0, 1e-15);
  EXPECT_THROW(ClosestPointBvh(jt::Mesh{}), std::invalid_argument);
}

}  // namespace
