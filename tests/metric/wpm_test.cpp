#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <stdexcept>

#include "core/primitives.h"
#include "metric/catalog.h"
#include "metric/classic/wpm_roughness.h"
#include "support/test_support.h"

namespace {

using jt::metric::WpmResult;
using jt::test::with_uniform_noise;

jt::Mesh torus() { return jt::make_torus(1.0, 0.35, 96, 48); }

using Wpm = WpmResult (*)(const jt::Mesh&, const jt::Mesh&, const jt::metric::WpmOptions&);

struct Variant {
  const char* name;
  Wpm compute;
};

void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }

class WpmBoth : public ::testing::TestWithParam<Variant> {};

TEST(WpmFormula, MatchesEquationTenOnKnownValues) {
  // log((2 − 1)/1 + 1) − log 1 = log 2.
  const WpmResult up = jt::metric::wpm_from_roughness(1.0, 2.0, 1.0);
  EXPECT_NEAR(up.value, std::log(2.0), 1e-15);
  EXPECT_NEAR(up.signed_value, std::log(2.0), 1e-15);
  EXPECT_NEAR(up.relative_change, 1.0, 1e-15);
  // A smoother test: x = −0.5, eq. 10 on |x| with k = 0.5 gives log 1 − log 0.5 = log 2, sign kept.
  const WpmResult down = jt::metric::wpm_from_roughness(2.0, 1.0, 0.5);
  EXPECT_NEAR(down.value, std::log(2.0), 1e-15);
  EXPECT_NEAR(down.signed_value, -std::log(2.0), 1e-15);
  EXPECT_NEAR(down.relative_change, -0.5, 1e-15);
  EXPECT_EQ(jt::metric::wpm_from_roughness(0.0, 0.0, 1e-3).value, 0.0);
  EXPECT_THROW(jt::metric::wpm_from_roughness(0.0, 1.0, 1e-3), std::domain_error);
  EXPECT_THROW(jt::metric::wpm_from_roughness(1.0, 1.0, 0.0), std::invalid_argument);
}

TEST(WpmRoughness, EqualDihedralAnglesHaveNoDihedralRoughness) {
  // Every edge of an icosahedron has the same dihedral angle, so every face value is equal.
  EXPECT_NEAR(jt::metric::dihedral_roughness(jt::make_icosphere(1.0, 0), 2), 0.0, 1e-24);
  EXPECT_GT(jt::metric::dihedral_roughness(torus(), 2), 0.0);
}

TEST(WpmRoughness, FlatPlaneHasNoRoughnessAndIsRefused) {
  const jt::Mesh plane = jt::make_grid_plane(20, 1.0);
  EXPECT_NEAR(jt::metric::dihedral_roughness(plane, 2), 0.0, 1e-24);
  EXPECT_NEAR(jt::metric::smoothing_roughness(plane, 10), 0.0, 1e-24);
  const jt::Mesh noisy = with_uniform_noise(plane, 0.002, 4);
  for (const char* name : {"3dwpm1", "3dwpm2"}) {
    const jt::metric::MetricInfo* info = jt::metric::find_metric(name);
    ASSERT_NE(info, nullptr) << name;
    EXPECT_THROW(info->compute(plane, noisy, {}), jt::metric::NotApplicable) << name;
    EXPECT_EQ(info->compute(plane, plane, {}).value, 0.0) << name;
  }
}

TEST(WpmRoughness, MoreRingsAddRoughness) {
  const jt::Mesh m = with_uniform_noise(torus(), 0.003, 9);
  EXPECT_GT(jt::metric::dihedral_roughness(m, 2), jt::metric::dihedral_roughness(m, 1));
  EXPECT_THROW(jt::metric::dihedral_roughness(m, 0), std::invalid_argument);
  EXPECT_THROW(jt::metric::smoothing_roughness(m, -1), std::invalid_argument);
}

TEST_P(WpmBoth, IdenticalMeshesScoreZero) {
  const jt::Mesh m = torus();
  const WpmResult r = GetParam().compute(m, m, {});
  EXPECT_EQ(r.value, 0.0);
  EXPECT_EQ(r.relative_change, 0.0);
  EXPECT_GT(r.roughness_ref, 0.0);
}

TEST_P(WpmBoth, TranslatedCopyScoresZero) {
  const jt::Mesh a = torus();
  jt::Mesh b = a;
  for (auto& p : b.positions) p += jt::Vec3(-2.0, 0.5, 7.0);
  EXPECT_NEAR(GetParam().compute(a, b, {}).value, 0.0, 1e-9);
}

// Dihedral angles do not change under a uniform scale, and 3DWPM2's differences are divided by the
// largest bounding-box side, so a scaled copy has the reference's roughness.
TEST_P(WpmBoth, UniformlyScaledCopyScoresZero) {
  const jt::Mesh a = torus();
  jt::Mesh b = a;
  for (auto& p : b.positions) p *= 0.25;
  const WpmResult r = GetParam().compute(a, b, {});
  EXPECT_NEAR(r.value, 0.0, 1e-9);
  EXPECT_NEAR(r.roughness_test, r.roughness_ref, 1e-12 * r.roughness_ref);
}

TEST_P(WpmBoth, SingleDisplacedVertexIncreasesRoughness) {
  const jt::Mesh a = torus();
  jt::Mesh b = a;
  const std::uint32_t moved = 1000;
  const jt::Vec3 p = a.positions[moved];
  const jt::Vec3 centre = jt::Vec3(p.x(), p.y(), 0.0).normalized();
  b.positions[moved] += 0.02 * (p - centre).normalized();
  const WpmResult r = GetParam().compute(a, b, {});
  EXPECT_GT(r.roughness_test, r.roughness_ref);
  EXPECT_GT(r.value, 0.0);
  EXPECT_EQ(r.signed_value, r.value);
}

TEST_P(WpmBoth, GrowsWithNoiseAmplitude) {
  const jt::Mesh a = torus();
  double previous = 0.0;
  for (double amplitude : {0.0005, 0.002, 0.008, 0.03}) {
    const double value = GetParam().compute(a, with_uniform_noise(a, amplitude, 7), {}).value;
    EXPECT_GT(value, previous) << "amplitude " << amplitude;
    previous = value;
  }
}

TEST_P(WpmBoth, SmootherTestMeshHasNegativeSign) {
  const jt::Mesh clean = torus();
  const jt::Mesh noisy = with_uniform_noise(clean, 0.004, 11);
  const WpmResult r = GetParam().compute(noisy, clean, {});
  EXPECT_LT(r.relative_change, 0.0);
  EXPECT_GT(r.value, 0.0);
  EXPECT_EQ(r.signed_value, -r.value);
}

TEST_P(WpmBoth, ScoresPairsOfDifferentConnectivity) {
  const jt::Mesh a = torus();
  const jt::Mesh coarser = jt::make_torus(1.0, 0.35, 48, 24);
  const WpmResult r = GetParam().compute(a, coarser, {});
  EXPECT_TRUE(std::isfinite(r.value));
  const jt::metric::MetricInfo* info = jt::metric::find_metric(GetParam().name);
  ASSERT_NE(info, nullptr);
  EXPECT_STREQ(info->requirement, "");
  EXPECT_NEAR(info->compute(a, coarser, {}).value, r.value, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Metrics, WpmBoth,
                         ::testing::Values(Variant{"3dwpm1", jt::metric::wpm1},
                                           Variant{"3dwpm2", jt::metric::wpm2}),
                         [](const ::testing::TestParamInfo<Variant>& info) {
                           return std::string(info.param.name[5] == '1' ? "Wpm1" : "Wpm2");
                         });

}  // namespace
