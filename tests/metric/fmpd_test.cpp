// FMPD on generated meshes: identity, scale invariance, growth with noise, masking, local map and
// concurrent use of one reference.
#include "metric/fmpd/fmpd.h"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <random>

#include "core/primitives.h"
#include "metric/fmpd/fmpd_masking.h"
#include "support/test_support.h"

namespace jt::metric {
namespace {

// Every coordinate moved by up to ±amplitude, reproducibly.
Mesh noisy(const Mesh& m, double amplitude, unsigned seed = 7) {
  return jt::test::with_uniform_noise(m, amplitude, seed);
}

Mesh scaled(Mesh m, double s) {
  for (Vec3& p : m.positions) p *= s;
  return m;
}

TEST(Fmpd, IdenticalMeshesScoreZero) {
  const Mesh sphere = noisy(make_icosphere(1.0, 4), 0.003);
  const FmpdResult r = fmpd(sphere, sphere);
  EXPECT_EQ(r.value, 0.0);
  EXPECT_GT(r.global_roughness_ref, 0.0);
  EXPECT_EQ(r.global_roughness_ref, r.global_roughness_test);
}

TEST(Fmpd, InvariantToUniformScale) {
  const Mesh ref = make_icosphere(1.0, 4);
  const Mesh test = noisy(ref, 0.002);
  const double base = fmpd(ref, test).value;
  ASSERT_GT(base, 0.01);
  ASSERT_LT(base, 1.0);
  for (double s : {1e-3, 0.5, 40.0, 1e4})
    EXPECT_NEAR(fmpd(scaled(ref, s), scaled(test, s)).value, base, 1e-9) << s;
}

TEST(Fmpd, GrowsWithNoiseAmplitude) {
  const Mesh ref = make_icosphere(1.0, 4);
  double previous = 0.0;
  for (double amplitude : {0.0002, 0.0005, 0.001, 0.002, 0.004}) {
    const double value = fmpd(ref, noisy(ref, amplitude)).value;
    EXPECT_GT(value, previous) << "amplitude " << amplitude;
    previous = value;
  }
  EXPECT_LE(previous, 1.0);
}

TEST(Fmpd, ClampedToOne) {
  const Mesh ref = make_icosphere(1.0, 4);
  EXPECT_EQ(fmpd(ref, noisy(ref, 0.05)).value, 1.0);
}

TEST(Fmpd, SymmetricInItsArguments) {
  const Mesh a = make_icosphere(1.0, 3);
  const Mesh b = noisy(a, 0.004);
  EXPECT_NEAR(fmpd(a, b).value, fmpd(b, a).value, 1e-15);
}

TEST(Fmpd, MaskingFollowsThePowerModel) {
  const FmpdMasking m = FmpdMasking::for_pair(0.01, 0.3);
  EXPECT_DOUBLE_EQ(m.upper, 0.2);  // 5·0.01 < 0.2
  EXPECT_DOUBLE_EQ(m.turn, std::pow(0.01, 0.15) - std::pow(0.0005, 0.15));
  EXPECT_DOUBLE_EQ(m.apply(0.0), 0.0);  // clamped up to ε, which maps to 0
  EXPECT_DOUBLE_EQ(m.apply(0.005), std::pow(0.005, 0.15) - std::pow(0.0005, 0.15));  // below turn
  const double above = std::pow(0.1, 0.15) - std::pow(0.0005, 0.15);
  EXPECT_DOUBLE_EQ(m.apply(0.1), (above - m.turn) * 0.5 + m.turn);  // halved above turn
  EXPECT_DOUBLE_EQ(m.apply(5.0), m.apply(0.2));                     // clamped at upper
  const FmpdMasking rough = FmpdMasking::for_pair(0.08, 0.1);
  EXPECT_DOUBLE_EQ(rough.upper, 0.4);
  EXPECT_DOUBLE_EQ(FmpdMasking::for_pair(1e-6, 1.0).turn, 0.0);  // t floored at ε
}

TEST(Fmpd, CachedReferenceMatchesOneShotAndIsSafeToShare) {
  const Mesh ref = make_icosphere(1.0, 4);
  const FmpdReference cached(ref);
  std::vector<Mesh> tests;
  std::vector<double> expected;
  for (int i = 0; i < 8; ++i) {
    tests.push_back(noisy(ref, 0.0003 * (i + 1), 100 + i));
    expected.push_back(fmpd(ref, tests.back()).value);
  }
  std::vector<double> got(tests.size());
  std::vector<std::size_t> map_sizes(tests.size());
  tbb::parallel_for(std::size_t(0), tests.size(), [&](std::size_t i) {
    const FmpdResult r = fmpd(cached, tests[i], i % 2 == 0);  // maps race to build the tree
    got[i] = r.value;
    map_sizes[i] = r.test_map.size();
  });
  for (std::size_t i = 0; i < tests.size(); ++i) {
    EXPECT_EQ(got[i], expected[i]) << i;
    EXPECT_EQ(map_sizes[i], i % 2 == 0 ? tests[i].positions.size() : 0u) << i;
  }
}

TEST(FmpdMap, ZeroOnIdenticalMeshesAndLargestWhereNoiseIs) {
  const Mesh ref = make_icosphere(1.0, 4);
  const FmpdResult same = fmpd(ref, ref, true);
  ASSERT_EQ(same.test_map.size(), ref.positions.size());
  for (double d : same.test_map) EXPECT_NEAR(d, 0.0, 1e-9);

  // Noise on the upper half only: the map must light up there and stay near zero far below.
  Mesh test = ref;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.004, 0.004);
  for (Vec3& p : test.positions)
    if (p.z() > 0.2) p += Vec3(u(rng), u(rng), u(rng));
  const FmpdResult r = fmpd(ref, test, true);
  double upper = 0.0, lower = 0.0;
  std::size_t n_upper = 0, n_lower = 0;
  for (std::size_t v = 0; v < test.positions.size(); ++v) {
    EXPECT_GE(r.test_map[v], 0.0);
    if (test.positions[v].z() > 0.3) upper += r.test_map[v], ++n_upper;
    if (test.positions[v].z() < -0.3) lower += r.test_map[v], ++n_lower;
  }
  ASSERT_GT(n_upper, 0u);
  ASSERT_GT(n_lower, 0u);
  EXPECT_GT(upper / n_upper, 10.0 * (lower / n_lower + 1e-6));
}

TEST(FmpdMap, GivenProjectionsMatchTheOwnTree) {
  const Mesh ref = make_icosphere(1.0, 3);
  const Mesh test = noisy(ref, 0.003);
  auto projector = std::make_shared<const SurfaceProjector>(ref);
  std::vector<SurfaceProjector::Hit> hits;
  for (const Vec3& p : test.positions) hits.push_back(projector->closest(p));
  const FmpdReference shared(ref, projector);
  const FmpdResult a = fmpd(shared, test, hits);
  const FmpdResult b = fmpd(FmpdReference(ref), test, true);
  EXPECT_EQ(a.value, b.value);
  ASSERT_EQ(a.test_map.size(), b.test_map.size());
  for (std::size_t v = 0; v < a.test_map.size(); ++v) EXPECT_NEAR(a.test_map[v], b.test_map[v], 1e-12);

  hits.pop_back();
  EXPECT_THROW(fmpd(shared, test, hits), std::invalid_argument);
  EXPECT_THROW(FmpdReference(make_icosphere(1.0, 2), projector), std::invalid_argument);
}

TEST(FmpdMap, ReferenceWithoutMapSupportScoresButRefusesMaps) {
  const Mesh ref = make_icosphere(1.0, 3);
  const Mesh test = noisy(ref, 0.003);
  const FmpdReference lean(ref, FmpdMapSupport::None);
  EXPECT_FALSE(lean.supports_maps());
  EXPECT_EQ(fmpd(lean, test).value, fmpd(ref, test).value);
  EXPECT_THROW(fmpd(lean, test, true), std::logic_error);
  EXPECT_TRUE(FmpdReference(ref).supports_maps());
}

TEST(Fmpd, EmptyAndFacelessMeshesDoNotCrash) {
  Mesh empty;
  Mesh points;
  points.positions = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_EQ(fmpd(empty, empty).value, 0.0);
  EXPECT_EQ(fmpd(points, points).value, 0.0);
  EXPECT_TRUE(std::isfinite(fmpd(make_icosphere(1.0, 2), points).value));
}

}  // namespace
}  // namespace jt::metric
