#include "metric/msdm2/msdm2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <thread>

#include "core/manifold_split.h"
#include "core/primitives.h"
#include "support/test_support.h"

namespace {

using jt::metric::msdm2;

using jt::test::with_uniform_noise;

jt::Mesh torus() { return jt::make_torus(1.0, 0.35, 96, 48); }

TEST(Msdm2, IdenticalMeshesScoreZero) {
  const jt::Mesh m = torus();
  const auto r = msdm2(m, m, true);
  EXPECT_NEAR(r.symmetric, 0.0, 1e-9);
  EXPECT_NEAR(r.test_to_ref, 0.0, 1e-9);
  EXPECT_NEAR(r.ref_to_test, 0.0, 1e-9);
  for (double v : r.test_map) EXPECT_NEAR(v, 0.0, 1e-9);
}

TEST(Msdm2, SymmetricScoreIsSymmetricAndDirectionsSwap) {
  const jt::Mesh a = torus();
  const jt::Mesh b = with_uniform_noise(a, 0.004, 1);
  const auto ab = msdm2(a, b), ba = msdm2(b, a);
  EXPECT_GT(ab.symmetric, 0.01);
  EXPECT_NEAR(ab.symmetric, ba.symmetric, 1e-12);
  EXPECT_NEAR(ab.test_to_ref, ba.ref_to_test, 1e-12);
  EXPECT_NEAR(ab.ref_to_test, ba.test_to_ref, 1e-12);
  EXPECT_LE(ab.symmetric, 1.0);
}

TEST(Msdm2, GrowsWithNoiseAmplitude) {
  const jt::Mesh a = torus();
  const jt::metric::Msdm2Reference ref(a);
  double previous = 0.0;
  for (double amplitude : {0.0005, 0.002, 0.008, 0.03}) {
    const double value = msdm2(ref, with_uniform_noise(a, amplitude, 7)).symmetric;
    EXPECT_GT(value, previous) << "amplitude " << amplitude;
    previous = value;
  }
  EXPECT_LT(previous, 1.0);
}

TEST(Msdm2, InvariantToUniformScaling) {
  const jt::Mesh a = torus();
  const jt::Mesh b = with_uniform_noise(a, 0.004, 3);
  jt::Mesh a2 = a, b2 = b;
  for (auto& p : a2.positions) p *= 3.7;
  for (auto& p : b2.positions) p *= 3.7;
  const auto r1 = msdm2(a, b), r2 = msdm2(a2, b2);
  // Not bit-exact: rounding flips a few clipping decisions at the sphere boundaries.
  EXPECT_NEAR(r1.test_to_ref, r2.test_to_ref, 1e-4 * r1.test_to_ref);
  EXPECT_NEAR(r1.ref_to_test, r2.ref_to_test, 1e-4 * r1.ref_to_test);
}

TEST(Msdm2, InvariantToVertexRenumbering) {
  const jt::Mesh a = torus();
  const jt::Mesh b = with_uniform_noise(a, 0.004, 5);
  // Permute the test's vertices, keeping its faces in the same order.
  std::vector<std::uint32_t> perm(b.num_vertices());
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(11));
  jt::Mesh c;
  c.positions.resize(b.num_vertices());
  for (std::size_t v = 0; v < perm.size(); ++v) c.positions[perm[v]] = b.positions[v];
  for (const auto& t : b.faces) c.faces.push_back({perm[t[0]], perm[t[1]], perm[t[2]]});
  const auto r1 = msdm2(a, b, true), r2 = msdm2(a, c, true);
  EXPECT_NEAR(r1.test_to_ref, r2.test_to_ref, 1e-9);
  EXPECT_NEAR(r1.ref_to_test, r2.ref_to_test, 1e-9);
  for (std::size_t v = 0; v < perm.size(); ++v) EXPECT_NEAR(r1.test_map[v], r2.test_map[perm[v]], 1e-9);
}

TEST(Msdm2, MapsAverageToTheDirectionScores) {
  const jt::Mesh a = torus();
  const jt::Mesh b = with_uniform_noise(a, 0.003, 9);
  const auto r = msdm2(a, b, true);
  ASSERT_EQ(r.test_map.size(), b.num_vertices());
  ASSERT_EQ(r.ref_map.size(), a.num_vertices());
  double cubes = 0;
  for (double v : r.test_map) cubes += v * v * v;
  EXPECT_NEAR(std::cbrt(cubes / r.test_map.size()), r.test_to_ref, 1e-12);
  EXPECT_NEAR(r.symmetric, (r.test_to_ref + r.ref_to_test) / 2, 1e-15);
}

TEST(Msdm2, IgnoresUnreferencedVerticesAndWorksAcrossConnectivity) {
  const jt::Mesh a = jt::make_icosphere(1.0, 4);
  const jt::Mesh coarse = jt::make_icosphere(1.0, 3);
  jt::Mesh with_extra = coarse;
  with_extra.positions.push_back(jt::Vec3(5, 5, 5));
  const auto r1 = msdm2(a, coarse), r2 = msdm2(a, with_extra, true);
  EXPECT_GT(r1.symmetric, 0.0);
  EXPECT_DOUBLE_EQ(r1.symmetric, r2.symmetric);
  EXPECT_EQ(r2.test_map.back(), 0.0);
}

TEST(Msdm2, OpenMeshesAndSeveralComponents) {
  jt::Mesh two = jt::make_grid_plane(30, 1.0);
  const jt::Mesh sphere = jt::make_icosphere(0.3, 3);
  const auto base = static_cast<std::uint32_t>(two.num_vertices());
  for (const auto& p : sphere.positions) two.positions.push_back(p + jt::Vec3(0.5, 0.5, 0.6));
  for (const auto& t : sphere.faces) two.faces.push_back({t[0] + base, t[1] + base, t[2] + base});
  const auto r = msdm2(two, with_uniform_noise(two, 0.002, 2));
  EXPECT_TRUE(std::isfinite(r.symmetric));
  EXPECT_GT(r.symmetric, 0.0);
  EXPECT_LT(r.symmetric, 1.0);
}

TEST(Msdm2, PreparedReferenceIsThreadSafeAndMatchesOneShot) {
  const jt::Mesh a = torus();
  const jt::metric::Msdm2Reference ref(a);
  std::vector<jt::Mesh> tests;
  for (unsigned i = 0; i < 4; ++i) tests.push_back(with_uniform_noise(a, 0.001 * (i + 1), 20 + i));
  std::vector<double> concurrent(tests.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < tests.size(); ++i)
    threads.emplace_back([&, i] { concurrent[i] = msdm2(ref, tests[i]).symmetric; });
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < tests.size(); ++i)
    EXPECT_DOUBLE_EQ(concurrent[i], msdm2(a, tests[i]).symmetric);
}

TEST(Msdm2, ScalesOptionIsHonouredAndChecked) {
  const jt::Mesh a = torus();
  const jt::Mesh b = with_uniform_noise(a, 0.004, 12);
  jt::metric::Msdm2Options one;
  one.scales = 1;
  const double single = msdm2(a, b, false, one).symmetric;
  EXPECT_GT(single, 0.0);
  EXPECT_NE(single, msdm2(a, b).symmetric);
  jt::metric::Msdm2Options five;
  five.scales = 5;
  EXPECT_THROW(msdm2(a, b, false, five), std::invalid_argument);
}

TEST(Msdm2, RejectsMeshWithoutFaces) {
  jt::Mesh empty;
  empty.positions.push_back(jt::Vec3::Zero());
  EXPECT_THROW(msdm2(torus(), empty), std::invalid_argument);
}

TEST(ManifoldSplit, ManifoldMeshIsUnchanged) {
  const jt::Mesh m = torus();
  jt::ManifoldSplitReport report;
  const jt::Mesh out = jt::split_non_manifold_like_cgal_loader(m, &report);
  EXPECT_EQ(report.duplicated_corners, 0u);
  EXPECT_EQ(report.dropped_faces, 0u);
  EXPECT_EQ(out.positions, m.positions);
  EXPECT_EQ(out.faces, m.faces);
}

TEST(ManifoldSplit, ThirdFaceOnAnEdgeGetsFreshCorners) {
  jt::Mesh m;
  m.positions = {jt::Vec3(0, 0, 0), jt::Vec3(1, 0, 0), jt::Vec3(0, 1, 0), jt::Vec3(0, -1, 0),
                 jt::Vec3(0, 0, 1)};
  // Edge 0-1 carries three faces; the third repeats the orientation 0 -> 1 of the first.
  m.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  jt::ManifoldSplitReport report;
  const jt::Mesh out = jt::split_non_manifold_like_cgal_loader(m, &report);
  EXPECT_EQ(report.dropped_faces, 0u);
  EXPECT_GT(report.duplicated_corners, 0u);
  ASSERT_EQ(out.faces.size(), 3u);
  EXPECT_EQ(out.positions.size(), m.positions.size() + report.duplicated_corners);
  EXPECT_EQ(out.faces[0], m.faces[0]);
  EXPECT_EQ(out.faces[1], m.faces[1]);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(out.positions[out.faces[2][i]], m.positions[m.faces[2][i]]);
  // MSDM2 on such a mesh is finite.
  const auto r = msdm2(out, with_uniform_noise(m, 0.01, 4));
  EXPECT_TRUE(std::isfinite(r.symmetric));
}

}  // namespace
