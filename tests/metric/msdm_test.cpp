#include "metric/classic/msdm.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/primitives.h"
#include "metric/catalog.h"
#include "support/test_support.h"

namespace {

using jt::metric::msdm;
using jt::metric::MsdmOptions;
using jt::test::with_uniform_noise;

jt::Mesh torus() { return jt::make_torus(1.0, 0.35, 96, 48); }

double longest_edge(const jt::Mesh& m) {
  double longest = 0.0;
  for (const jt::Tri& t : m.faces)
    for (int i = 0; i < 3; ++i)
      longest = std::max(longest, (m.positions[t[i]] - m.positions[t[(i + 1) % 3]]).norm());
  return longest;
}

TEST(MsdmCurvature, SphereHasCurvatureOneOverRadius) {
  const double radius = 2.0;
  const jt::Mesh sphere = jt::make_icosphere(radius, 4);
  const std::vector<double> c = jt::metric::msdm_curvature(sphere, 1.0);
  std::vector<int> valence(sphere.num_vertices(), 0);
  for (const jt::Tri& t : sphere.faces)
    for (std::uint32_t v : t) ++valence[v];
  // The one-cell estimator is exact up to discretisation where the mesh is regular; at the twelve
  // valence-5 vertices of the icosahedron it overshoots by 14%, and does not converge there.
  for (std::size_t v = 0; v < c.size(); ++v)
    EXPECT_NEAR(c[v], 1.0 / radius, (valence[v] == 6 ? 0.01 : 0.15) / radius) << v;
}

// Mean of the absolute principal curvatures of a torus (tube radius r, centre-line radius R) runs
// from 1/(2r) on the top circle (one principal curvature is 0 there) to (1/r + 1/(R − r))/2 inside.
TEST(MsdmCurvature, TorusSpansItsAnalyticRange) {
  const double big = 1.0, small = 0.35;
  const std::vector<double> c = jt::metric::msdm_curvature(torus(), 1.0);
  const auto [lo, hi] = std::minmax_element(c.begin(), c.end());
  EXPECT_NEAR(*lo, 0.5 / small, 0.03 * 0.5 / small);
  const double inner = 0.5 * (1.0 / small + 1.0 / (big - small));
  EXPECT_NEAR(*hi, inner, 0.03 * inner);
}

TEST(MsdmCurvature, PlaneIsFlatAndScaleLengthMultiplies) {
  const jt::Mesh plane = jt::make_grid_plane(8, 1.0);
  for (double value : jt::metric::msdm_curvature(plane, 1.0)) EXPECT_NEAR(value, 0.0, 1e-12);
  const jt::Mesh sphere = jt::make_icosphere(1.0, 3);
  const auto one = jt::metric::msdm_curvature(sphere, 1.0), three = jt::metric::msdm_curvature(sphere, 3.0);
  for (std::size_t v = 0; v < one.size(); ++v) EXPECT_NEAR(three[v], 3.0 * one[v], 1e-12);
}

TEST(Msdm, IdenticalMeshesScoreZero) {
  const jt::Mesh m = torus();
  const auto r = msdm(m, m, {}, true);
  EXPECT_NEAR(r.value, 0.0, 1e-12);
  ASSERT_EQ(r.local.size(), m.num_vertices());
  for (double v : r.local) EXPECT_NEAR(v, 0.0, 1e-12);
  // The paper's radius (0.5% of the largest side, 0.0135 here) is below this mesh's edge length.
  EXPECT_NEAR(r.radius, 0.005 * m.bbox().largest_side(), 1e-15);
  EXPECT_DOUBLE_EQ(r.mean_window, 1.0);
}

TEST(Msdm, TranslatedCopyScoresZero) {
  const jt::Mesh a = torus();
  jt::Mesh b = a;
  for (auto& p : b.positions) p += jt::Vec3(0.3, -1.2, 4.0);
  EXPECT_NEAR(msdm(a, b).value, 0.0, 1e-9);
}

// The curvature is made dimensionless with each mesh's own largest side and the window radius is a
// fraction of it, so a uniformly scaled copy is no distortion and scaling both meshes changes nothing.
TEST(Msdm, InvariantToUniformScaling) {
  const jt::Mesh a = torus();
  jt::Mesh scaled = a;
  for (auto& p : scaled.positions) p *= 3.7;
  EXPECT_NEAR(msdm(a, scaled).value, 0.0, 1e-9);

  const jt::Mesh b = with_uniform_noise(a, 0.004, 3);
  jt::Mesh b_scaled = b;
  for (auto& p : b_scaled.positions) p *= 3.7;
  const MsdmOptions wide{0.03};
  EXPECT_NEAR(msdm(a, b, wide).value, msdm(scaled, b_scaled, wide).value, 1e-9);
  EXPECT_GT(msdm(a, b, wide).value, 0.01);
}

TEST(Msdm, SingleDisplacedVertexIsSeenOnlyNearIt) {
  const jt::Mesh a = torus();
  jt::Mesh b = a;
  const std::uint32_t moved = 1000;
  // Outward from the tube's centre line: a bump of a third of an edge.
  const jt::Vec3 p = a.positions[moved];
  const jt::Vec3 centre = jt::Vec3(p.x(), p.y(), 0.0).normalized();
  b.positions[moved] += 0.02 * (p - centre).normalized();
  for (double fraction : {0.005, 0.05}) {
    const auto r = msdm(a, b, MsdmOptions{fraction}, true);
    EXPECT_GT(r.value, 0.0) << fraction;
    EXPECT_GT(r.local[moved], 1e-3) << fraction;
    // Curvature changes at the moved vertex and its 1-ring only; a window sees them only if it
    // reaches them.
    const double reach = r.radius + longest_edge(a) + 1e-12;
    for (std::size_t v = 0; v < a.num_vertices(); ++v) {
      if ((a.positions[v] - p).norm() > reach) {
        EXPECT_LT(r.local[v], 1e-12) << v;  // rounding of σa·σb against σab only
      }
    }
  }
}

TEST(Msdm, GrowsWithNoiseAmplitude) {
  const jt::Mesh a = torus();
  for (double fraction : {0.005, 0.03}) {
    double previous = 0.0;
    for (double amplitude : {0.0005, 0.002, 0.008, 0.03}) {
      const auto r = msdm(a, with_uniform_noise(a, amplitude, 7), MsdmOptions{fraction});
      EXPECT_GT(r.value, previous) << "amplitude " << amplitude << " radius " << fraction;
      previous = r.value;
    }
    // S reaches 2 for anti-correlated windows, so the bound is (0.4 + 0.4 + 0.2·8)^(1/3), not 1.
    EXPECT_LE(previous, std::cbrt(2.4));
  }
}

TEST(Msdm, WiderWindowsHoldMoreVertices) {
  const jt::Mesh a = torus();
  const auto r = msdm(a, with_uniform_noise(a, 0.004, 2), MsdmOptions{0.05});
  EXPECT_GT(r.mean_window, 5.0);
}

TEST(Msdm, RefusesPairsWithoutVertexCorrespondence) {
  const jt::Mesh a = torus();
  const jt::Mesh coarser = jt::make_torus(1.0, 0.35, 48, 24);  // a simplified stand-in
  EXPECT_THROW(msdm(a, coarser), std::invalid_argument);
  jt::Mesh reordered = a;
  std::swap(reordered.faces[0][0], reordered.faces[0][1]);
  EXPECT_THROW(msdm(a, reordered), std::invalid_argument);

  const jt::metric::MetricInfo* info = jt::metric::find_metric("msdm");
  ASSERT_NE(info, nullptr);
  EXPECT_STREQ(info->requirement, "same connectivity");
  EXPECT_THROW(info->compute(a, coarser, {}), jt::metric::NotApplicable);
  const auto score = info->compute(a, with_uniform_noise(a, 0.004, 5), {});
  EXPECT_GT(score.value, 0.0);
}

TEST(Msdm, RejectsBadRadius) {
  const jt::Mesh a = torus();
  EXPECT_THROW(msdm(a, a, MsdmOptions{0.0}), std::invalid_argument);
  EXPECT_THROW(msdm(a, a, MsdmOptions{std::nan("")}), std::invalid_argument);
}

}  // namespace
