// Hausdorff, MRMS (sampled surface distances) and vertex RMS on analytic cases, plus the sampling's
// determinism and stability.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/mesh_io.h"
#include "core/primitives.h"
#include "metric/catalog.h"
#include "metric/classic/hausdorff.h"
#include "metric/classic/surface_sampling.h"
#include "metric/classic/vertex_rms.h"
#include "support/test_support.h"

namespace {

using jt::metric::surface_distance;
using jt::metric::SurfaceDistanceOptions;
using jt::metric::vertex_rms;

SurfaceDistanceOptions with_samples(std::size_t samples, std::uint64_t seed = 1) {
  SurfaceDistanceOptions o;
  o.samples = samples;
  o.seed = seed;
  return o;
}

jt::Mesh translated(jt::Mesh m, const jt::Vec3& t) {
  for (auto& p : m.positions) p += t;
  return m;
}

jt::Mesh scaled(jt::Mesh m, double s) {
  for (auto& p : m.positions) p *= s;
  return m;
}

// Vertex (10, 10) of a 20×20 grid: an interior vertex.
constexpr int kGridN = 20;
constexpr std::uint32_t kCentre = 10 * (kGridN + 1) + 10;

TEST(SurfaceSampling, CountsFollowAreaAndSamplesLieOnTheirFace) {
  const jt::Mesh m = jt::make_icosphere(1.0, 2);
  const jt::metric::SurfaceSampler sampler(m, 100000, 7);
  EXPECT_NEAR(static_cast<double>(sampler.total()), 100000.0, 200.0);
  const double area = jt::surface_area(m);
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const double expected = 100000.0 * jt::face_area(m, f) / area;
    EXPECT_LE(std::abs(static_cast<double>(sampler.count(f)) - expected), 1.0) << "face " << f;
    for (std::size_t k = 0; k < sampler.count(f); ++k) {
      const auto w = jt::metric::barycentric_weights(m, static_cast<std::uint32_t>(f), sampler.sample(f, k));
      for (double x : w) EXPECT_GE(x, -1e-9);
    }
  }
}

TEST(SurfaceSampling, UniformInsideATriangle) {
  // One right triangle: the mean of uniform samples is the centroid, and the fraction below the
  // second moment of x is that of the uniform density; a biased barycentric draw (e.g. normalised
  // random weights) fails it.
  jt::Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}};
  const jt::metric::SurfaceSampler sampler(m, 200000, 3);
  double mx = 0, my = 0, mxx = 0;
  for (std::size_t k = 0; k < sampler.count(0); ++k) {
    const jt::Vec3 p = sampler.sample(0, k);
    mx += p.x();
    my += p.y();
    mxx += p.x() * p.x();
  }
  const double n = static_cast<double>(sampler.count(0));
  EXPECT_NEAR(mx / n, 1.0 / 3.0, 3e-3);
  EXPECT_NEAR(my / n, 1.0 / 3.0, 3e-3);
  EXPECT_NEAR(mxx / n, 1.0 / 6.0, 3e-3);  // ∫x² over the triangle / area
}

TEST(SurfaceSampling, DefaultCountFollowsAreaWithinBounds) {
  const jt::Mesh sphere = jt::make_icosphere(1.0, 3);
  const jt::Mesh small = scaled(sphere, 1e-3);
  // Relative to the bounding-box diagonal, so the count does not depend on units.
  EXPECT_EQ(jt::metric::default_surface_samples(sphere), jt::metric::default_surface_samples(small));
  const double d = sphere.bbox().diagonal();
  const double wanted = jt::metric::kSamplesPerDiagonal2 * jt::surface_area(sphere) / (d * d);
  EXPECT_NEAR(static_cast<double>(jt::metric::default_surface_samples(sphere)),
              std::clamp(wanted, double(jt::metric::kMinSamples), double(jt::metric::kMaxSamples)), 1.0);
  // A thin strip has little area for its diagonal: the floor applies.
  const jt::Mesh strip = jt::make_cylinder(1e-3, 10.0, 8, 4);
  EXPECT_EQ(jt::metric::default_surface_samples(strip), jt::metric::kMinSamples);
}

TEST(SurfaceDistance, IdenticalMeshesAreAtZero) {
  const jt::Mesh m = jt::make_icosphere(1.0, 3);
  const auto r = surface_distance(m, m, with_samples(50000));
  EXPECT_LT(r.hausdorff, 1e-12);
  EXPECT_LT(r.mrms, 1e-12);
  EXPECT_NEAR(static_cast<double>(r.ref_to_test.samples), 50000.0, 100.0);
  EXPECT_NEAR(static_cast<double>(r.test_to_ref.samples), 50000.0, 100.0);
}

TEST(SurfaceDistance, TranslationAlongTheNormalIsTheTranslationLength) {
  const jt::Mesh a = jt::make_grid_plane(kGridN, 1.0);
  const jt::Mesh b = translated(a, {0, 0, 0.03});
  const auto r = surface_distance(a, b, with_samples(50000));
  EXPECT_NEAR(r.hausdorff, 0.03, 1e-12);
  EXPECT_NEAR(r.mrms, 0.03, 1e-12);
  EXPECT_NEAR(r.ref_to_test.mean, 0.03, 1e-12);
  // The constant distance is the case the branch and bound cannot certify cheaply: the budget
  // stops it, and its bound must still hold the true value.
  EXPECT_GE(r.ref_to_test.max_upper_bound, 0.03);
  EXPECT_NEAR(vertex_rms(a, b).rms, 0.03, 1e-15);
  EXPECT_NEAR(r.diagonal, std::sqrt(2.0), 1e-12);
}

TEST(SurfaceDistance, UniformScalingOfASphereMovesItByTheRadiusChange) {
  const jt::Mesh a = jt::make_icosphere(1.0, 4);
  const jt::Mesh b = scaled(a, 1.05);
  const auto r = surface_distance(a, b, with_samples(50000));
  // Concentric spheres are 0.05 apart everywhere; the polyhedra deviate from the spheres by about
  // r·θ²/8 ≈ 6e-4 (θ ≈ 0.07 the edge angle), inside 2%.
  EXPECT_NEAR(r.hausdorff, 0.05, 0.001);
  EXPECT_NEAR(r.mrms, 0.05, 0.001);
  EXPECT_NEAR(vertex_rms(a, b).rms, 0.05, 1e-12);  // every vertex is on the sphere
}

TEST(SurfaceDistance, SingleDisplacedVertex) {
  const jt::Mesh a = jt::make_grid_plane(kGridN, 1.0);
  jt::Mesh b = a;
  const double d = 0.002;  // small against the 0.05 grid step: heights ≈ distances
  b.positions[kCentre].z() += d;
  SurfaceDistanceOptions o = with_samples(1000000);
  o.want_test_map = true;
  const auto r = surface_distance(a, b, o);
  // The displaced vertex itself is measured, and nothing is farther from the plane.
  EXPECT_NEAR(r.test_to_ref.max, d, 1e-12);
  EXPECT_NEAR(r.hausdorff, d, 1e-12);
  ASSERT_EQ(r.test_map.size(), b.num_vertices());
  EXPECT_NEAR(r.test_map[kCentre], d, 1e-12);
  for (std::size_t v = 0; v < b.num_vertices(); ++v)
    if (v != kCentre) {
      EXPECT_NEAR(r.test_map[v], 0.0, 1e-12);
    }

  // The test surface is a tent of height d over the vertex's ring: ∫h² over a triangle with h = d
  // at one corner and 0 at the others is area·d²/6, so the RMS over the whole plane is
  // d·sqrt(ring area / (6·total area)).
  double ring = 0.0;
  for (std::size_t f = 0; f < a.num_faces(); ++f)
    for (std::uint32_t v : a.faces[f])
      if (v == kCentre) ring += jt::face_area(a, f);
  const double expected = d * std::sqrt(ring / (6.0 * jt::surface_area(a)));
  EXPECT_NEAR(r.test_to_ref.rms, expected, 0.03 * expected);
  EXPECT_NEAR(r.ref_to_test.rms, expected, 0.03 * expected);
  EXPECT_NEAR(r.mrms, expected, 0.03 * expected);

  const auto v = vertex_rms(a, b);
  EXPECT_NEAR(v.rms, d / std::sqrt(static_cast<double>(a.num_vertices())), 1e-15);
  EXPECT_NEAR(v.max, d, 1e-15);
  EXPECT_NEAR(v.sum_norm, d, 1e-15);
}

TEST(SurfaceDistance, MaximumInsideAFaceIsFoundWhateverTheSamples) {
  // A coarse test surface (a flat square of 2 triangles) against a bump whose peak is not at a test
  // vertex: the farthest point of the reference from the test is the bump's apex, a reference
  // vertex; the farthest point of the test from the reference lies inside a test face. With a few
  // samples only, the branch and bound must still find it, so two seeds agree.
  const jt::Mesh flat = [] {
    jt::Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.faces = {{0, 1, 2}, {0, 2, 3}};
    return m;
  }();
  jt::Mesh bump = jt::make_grid_plane(kGridN, 1.0);
  for (auto& p : bump.positions)
    p.z() = -0.1 * std::exp(-40.0 * ((p - jt::Vec3(0.37, 0.61, 0)).squaredNorm()));
  const auto r1 = surface_distance(flat, bump, with_samples(200, 1));
  const auto r2 = surface_distance(flat, bump, with_samples(200, 2));
  EXPECT_GT(r1.ref_to_test.max, 0.09);
  EXPECT_NEAR(r1.ref_to_test.max, r2.ref_to_test.max, 2e-3 * r1.ref_to_test.max);
  EXPECT_LE(r1.ref_to_test.max_upper_bound,
            (1.0 + 1.01 * jt::metric::kHausdorffTolerance) * r1.ref_to_test.max);
  // Without the refinement, 200 samples and 4 vertices miss the peak by far.
  SurfaceDistanceOptions off = with_samples(200, 1);
  off.max_tolerance = 0.0;
  EXPECT_LT(surface_distance(flat, bump, off).ref_to_test.max, 0.98 * r1.ref_to_test.max);
}

TEST(SurfaceDistance, SameSeedSameResultAndDirectionsSwap) {
  const jt::Mesh a = jt::make_torus(1.0, 0.35, 64, 32);
  const jt::Mesh b = jt::test::with_uniform_noise(a, 0.01, 5);
  const auto r1 = surface_distance(a, b, with_samples(100000, 9));
  const auto r2 = surface_distance(a, b, with_samples(100000, 9));
  EXPECT_EQ(r1.hausdorff, r2.hausdorff);
  EXPECT_EQ(r1.mrms, r2.mrms);
  EXPECT_EQ(r1.ref_to_test.mean, r2.ref_to_test.mean);
  const auto swapped = surface_distance(b, a, with_samples(100000, 9));
  EXPECT_NEAR(swapped.ref_to_test.rms, r1.test_to_ref.rms, 0.01 * r1.test_to_ref.rms);
  EXPECT_NEAR(swapped.hausdorff, r1.hausdorff, 2e-3 * r1.hausdorff);
}

TEST(SurfaceDistance, DefaultSamplingIsStableAcrossSeeds) {
  const jt::Mesh a = jt::make_torus(1.0, 0.35, 64, 32);
  const jt::Mesh b = jt::test::with_uniform_noise(a, 0.01, 5);
  SurfaceDistanceOptions o;
  double lo = 1e300, hi = 0.0, hlo = 1e300, hhi = 0.0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    o.seed = seed;
    const auto r = surface_distance(a, b, o);
    lo = std::min(lo, r.mrms);
    hi = std::max(hi, r.mrms);
    hlo = std::min(hlo, r.hausdorff);
    hhi = std::max(hhi, r.hausdorff);
  }
  EXPECT_GT(hi, lo);  // the seed does change the samples
  EXPECT_LT((hi - lo) / lo, 0.01);
  EXPECT_LT((hhi - hlo) / hlo, 0.01);
}

TEST(SurfaceDistance, SharedPairIsStableAcrossSeeds) {
  JT_REQUIRE_SHARED();
  const jt::Mesh* ref = jt::test::shared_mesh("lionstatue.obj");
  ASSERT_NE(ref, nullptr);
  const jt::Mesh test =
      jt::load_mesh((jt::test::shared_dir() / "reference/distorted/lionstatue.qem_20.obj").string()).mesh;
  SurfaceDistanceOptions o;
  o.seed = 1;
  const auto r1 = surface_distance(*ref, test, o);
  o.seed = 2;
  const auto r2 = surface_distance(*ref, test, o);
  EXPECT_LT(std::abs(r1.mrms - r2.mrms) / r1.mrms, 0.01);
  EXPECT_LT(std::abs(r1.hausdorff - r2.hausdorff) / r1.hausdorff, 0.01);
  // The coarse test faces hold the farthest points from the reference: only the refinement pins
  // that maximum down, and it must have been certified within the budget.
  EXPECT_LE(r1.test_to_ref.max_upper_bound,
            (1.0 + 1.01 * jt::metric::kHausdorffTolerance) * r1.test_to_ref.max);
}

TEST(DistanceCatalog, VertexMetricsRefuseDifferentConnectivity) {
  const jt::Mesh a = jt::make_icosphere(1.0, 3), b = jt::make_icosphere(1.0, 2);
  jt::metric::MetricRequest request;
  request.surface_samples = 20000;
  for (const char* name : {"rms", "gl1", "gl2", "sf"}) {
    const auto* info = jt::metric::find_metric(name);
    ASSERT_NE(info, nullptr) << name;
    EXPECT_STREQ(info->requirement, "same connectivity");
    EXPECT_THROW(info->compute(a, b, request), jt::metric::NotApplicable) << name;
  }
  for (const char* name : {"hausdorff", "mrms"}) {
    const auto* info = jt::metric::find_metric(name);
    ASSERT_NE(info, nullptr) << name;
    EXPECT_GT(info->compute(a, b, request).value, 0.0) << name;
  }
}

TEST(DistanceCatalog, TranslatedGridScoresTheTranslationEverywhere) {
  const jt::Mesh a = jt::make_grid_plane(kGridN, 1.0);
  const jt::Mesh b = translated(a, {0, 0, 0.02});
  jt::metric::MetricRequest request;
  request.surface_samples = 20000;
  request.want_map = true;
  for (const char* name : {"hausdorff", "mrms", "rms"}) {
    const auto s = jt::metric::find_metric(name)->compute(a, b, request);
    EXPECT_NEAR(s.value, 0.02, 1e-12) << name;
    bool has_relative = false;
    for (const auto& [key, value] : s.details)
      if (key == "relative") {
        has_relative = true;
        EXPECT_NEAR(value, 0.02 / std::sqrt(2.0), 1e-12) << name;
      }
    EXPECT_TRUE(has_relative) << name;
  }
  const auto h = jt::metric::find_metric("hausdorff")->compute(a, b, request);
  ASSERT_EQ(h.test_map.size(), b.num_vertices());
  for (double v : h.test_map) EXPECT_NEAR(v, 0.02, 1e-12);
}

}  // namespace
