#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "core/primitives.h"
#include "metric/geometry/surface_projector.h"

namespace {

using jt::Vec3;
using jt::metric::SurfaceProjector;

TEST(SurfaceProjector, ProjectsOntoPlaneAndReportsContainingFace) {
  const jt::Mesh plane = jt::make_grid_plane(8, 2.0);
  const SurfaceProjector projector(plane);
  const Vec3 query(0.37, 1.21, 0.5);
  const auto hit = projector.closest(query);
  EXPECT_NEAR(hit.point.x(), 0.37, 1e-12);
  EXPECT_NEAR(hit.point.y(), 1.21, 1e-12);
  EXPECT_NEAR(hit.point.z(), 0.0, 1e-12);
  EXPECT_NEAR(hit.squared_distance, 0.25, 1e-12);
  ASSERT_LT(hit.face, plane.num_faces());
  const auto w = jt::metric::barycentric_weights(plane, hit.face, hit.point);
  for (double wi : w) EXPECT_GE(wi, -1e-12);
  EXPECT_NEAR(w[0] + w[1] + w[2], 1.0, 1e-12);
}

TEST(SurfaceProjector, OutsideQueryLandsOnBorder) {
  const jt::Mesh plane = jt::make_grid_plane(4, 1.0);
  const SurfaceProjector projector(plane);
  const auto hit = projector.closest(Vec3(2.0, 0.5, 0.0));
  EXPECT_NEAR(hit.point.x(), 1.0, 1e-12);
  EXPECT_NEAR(hit.point.y(), 0.5, 1e-12);
  EXPECT_NEAR(hit.squared_distance, 1.0, 1e-12);
}

TEST(SurfaceProjector, SphereProjectionIsOnSurfaceAndConcurrentQueriesAgree) {
  const jt::Mesh sphere = jt::make_icosphere(1.0, 3);
  const SurfaceProjector projector(sphere);
  std::vector<Vec3> queries;
  for (int i = 0; i < 200; ++i) {
    const double a = 0.1 * i, b = 0.07 * i;
    queries.emplace_back(1.3 * std::cos(a) * std::sin(b + 0.2), 1.3 * std::sin(a) * std::sin(b + 0.2),
                         1.3 * std::cos(b + 0.2));
  }
  std::vector<SurfaceProjector::Hit> serial;
  for (const auto& q : queries) serial.push_back(projector.closest(q));
  std::vector<SurfaceProjector::Hit> parallel(queries.size());
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t i = t; i < queries.size(); i += 4) parallel[i] = projector.closest(queries[i]);
    });
  for (auto& th : threads) th.join();
  for (std::size_t i = 0; i < queries.size(); ++i) {
    // The icosphere's inscribed triangles lie slightly inside the unit sphere.
    EXPECT_NEAR(serial[i].point.norm(), 1.0, 0.02);
    EXPECT_NEAR(std::sqrt(serial[i].squared_distance), 0.3, 0.02);
    EXPECT_EQ(serial[i].face, parallel[i].face);
    EXPECT_EQ(serial[i].point, parallel[i].point);
  }
}

TEST(SurfaceProjector, RejectsMeshWithoutFaces) {
  jt::Mesh empty;
  empty.positions.push_back(Vec3::Zero());
  EXPECT_THROW(SurfaceProjector{empty}, std::invalid_argument);
}

jt::Mesh one_triangle() {
  jt::Mesh m;
  m.positions = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 0)};
  m.faces = {{0, 1, 2}};
  return m;
}

TEST(BarycentricWeights, CornersAndInteriorPoint) {
  const jt::Mesh m = one_triangle();
  const auto c = jt::metric::barycentric_weights(m, 0, Vec3(2, 0, 0));
  EXPECT_NEAR(c[0], 0.0, 1e-15);
  EXPECT_NEAR(c[1], 1.0, 1e-15);
  EXPECT_NEAR(c[2], 0.0, 1e-15);
  const auto w = jt::metric::barycentric_weights(m, 0, Vec3(0.5, 0.25, 3.0));
  EXPECT_NEAR(w[0], 0.5, 1e-12);
  EXPECT_NEAR(w[1], 0.25, 1e-12);
  EXPECT_NEAR(w[2], 0.25, 1e-12);
}

TEST(HeronWeights, MatchBarycentricInPlaneAndDifferOffPlane) {
  const jt::Mesh m = one_triangle();
  const Vec3 in_plane(0.5, 0.25, 0.0);
  const auto h = jt::metric::heron_weights(m, 0, in_plane);
  const auto b = jt::metric::barycentric_weights(m, 0, in_plane);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(h[i], b[i], 1e-12);
  // Off the plane the sub-triangles are measured from the query itself, not its projection: the
  // reference implementation's quirk, which pulls the weights towards equal.
  const auto off = jt::metric::heron_weights(m, 0, Vec3(0.5, 0.25, 2.0));
  EXPECT_NEAR(off[0] + off[1] + off[2], 1.0, 1e-12);
  EXPECT_GT(std::abs(off[0] - b[0]), 0.05);
  EXPECT_LT(std::abs(off[0] - 1.0 / 3.0), std::abs(b[0] - 1.0 / 3.0));
}

TEST(HeronWeights, DegenerateFaceGivesEqualWeights) {
  jt::Mesh m;
  m.positions = {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 0)};
  m.faces = {{0, 1, 2}};
  const auto w = jt::metric::heron_weights(m, 0, Vec3(0, 0, 0));
  for (double wi : w) EXPECT_DOUBLE_EQ(wi, 1.0 / 3.0);
}

}  // namespace
