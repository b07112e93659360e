// The local distortion maps of Guo et al. 2015: attributes on analytic surfaces, eq. 3's averaging,
// and maps that vanish on identical meshes and peak where the test mesh was displaced.
#include "metric/local/local_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/primitives.h"
#include "metric/local/local_attributes.h"
#include "metric/local/local_map_average.h"
#include "metric/local/local_map_named.h"
#include "retarget/study/statistics.h"
#include "support/test_support.h"

namespace jt::metric {
namespace {

constexpr LocalAttribute kAll[] = {
    LocalAttribute::min_curvature,  LocalAttribute::max_curvature,
    LocalAttribute::mean_curvature, LocalAttribute::gaussian_curvature,
    LocalAttribute::shape_index,    LocalAttribute::curvedness,
    LocalAttribute::position,       LocalAttribute::dihedral_angle,
    LocalAttribute::normal,         LocalAttribute::saliency,
    LocalAttribute::laplacian,      LocalAttribute::laplacian_of_gaussian_curvature};

Mesh flipped(Mesh m) {
  for (Tri& t : m.faces) std::swap(t[1], t[2]);
  return m;
}

// A unit sphere with a smooth outward bump of height `height` around +z (angular radius 0.35).
constexpr double kBumpAngle = 0.35;
Mesh bumped_sphere(int level, double height) {
  Mesh m = make_icosphere(1.0, level);
  for (Vec3& p : m.positions) {
    const double angle = std::acos(std::clamp(p.normalized().z(), -1.0, 1.0));
    if (angle < kBumpAngle) {
      const double c = std::cos(0.5 * M_PI * angle / kBumpAngle);
      p *= 1.0 + height * c * c;
    }
  }
  return m;
}
double angle_from_pole(const Vec3& p) { return std::acos(std::clamp(p.normalized().z(), -1.0, 1.0)); }

// The estimator converges to 1/R from below as the tessellation gets finer relative to the radius
// (about 0.88 of it at level 6 with r = 0.2 R, see msdm2_curvature_test), hence the tolerances.
class LocalAttributesSphere : public ::testing::Test {
 protected:
  static constexpr double kRadius = 2.0;
  static void SetUpTestSuite() {
    sphere_ = new Mesh(make_icosphere(kRadius, 6));
    concave_ = new Mesh(flipped(*sphere_));
    LocalAttributeOptions options;
    options.curvature_radius = 0.1;  // of R = 2·radius: r = 0.2·radius
    convex_set_ = new AttributeSet(*sphere_, AttributeScale::of(*sphere_), options);
    concave_set_ = new AttributeSet(*concave_, AttributeScale::of(*concave_), options);
  }
  static void TearDownTestSuite() {
    delete convex_set_;
    delete concave_set_;
    delete sphere_;
    delete concave_;
  }
  static Mesh* sphere_;
  static Mesh* concave_;
  static AttributeSet* convex_set_;
  static AttributeSet* concave_set_;
};
Mesh* LocalAttributesSphere::sphere_ = nullptr;
Mesh* LocalAttributesSphere::concave_ = nullptr;
AttributeSet* LocalAttributesSphere::convex_set_ = nullptr;
AttributeSet* LocalAttributesSphere::concave_set_ = nullptr;

TEST_F(LocalAttributesSphere, CurvaturesAreOneOverRadiusWithOutwardSign) {
  const double k = 1.0 / kRadius;
  const auto& kmin = convex_set_->get(LocalAttribute::min_curvature);
  const auto& kmax = convex_set_->get(LocalAttribute::max_curvature);
  const auto& mean = convex_set_->get(LocalAttribute::mean_curvature);
  const auto& gauss = convex_set_->get(LocalAttribute::gaussian_curvature);
  const auto& curv = convex_set_->get(LocalAttribute::curvedness);
  for (std::size_t v = 0; v < sphere_->num_vertices(); v += 101) {
    EXPECT_LE(kmin.at(v), kmax.at(v));
    EXPECT_NEAR(kmin.at(v), k, 0.2 * k) << v;
    EXPECT_NEAR(kmax.at(v), k, 0.2 * k) << v;
    EXPECT_NEAR(mean.at(v), k, 0.15 * k) << v;
    EXPECT_NEAR(gauss.at(v), k * k, 0.3 * k * k) << v;
    EXPECT_NEAR(curv.at(v), k, 0.15 * k) << v;
  }
}

TEST_F(LocalAttributesSphere, ShapeIndexIsPlusOneConvexMinusOneConcave) {
  const auto& convex = convex_set_->get(LocalAttribute::shape_index);
  const auto& concave = concave_set_->get(LocalAttribute::shape_index);
  const auto& concave_mean = concave_set_->get(LocalAttribute::mean_curvature);
  for (std::size_t v = 0; v < sphere_->num_vertices(); v += 101) {
    EXPECT_GT(convex.at(v), 0.85) << v;
    EXPECT_LE(convex.at(v), 1.0) << v;
    EXPECT_LT(concave.at(v), -0.85) << v;
    EXPECT_NEAR(concave_mean.at(v), -1.0 / kRadius, 0.15 / kRadius) << v;
  }
}

TEST_F(LocalAttributesSphere, NormalsPointOutwardAndLaplacianInward) {
  const auto& n = convex_set_->get(LocalAttribute::normal);
  const auto& lap = convex_set_->get(LocalAttribute::laplacian);
  for (std::size_t v = 0; v < sphere_->num_vertices(); v += 101) {
    const Vec3 radial = sphere_->positions[v].normalized();
    const Vec3 normal(n.at(v, 0), n.at(v, 1), n.at(v, 2));
    EXPECT_NEAR(normal.dot(radial), 1.0, 1e-3);
    EXPECT_GT(Vec3(lap.at(v, 0), lap.at(v, 1), lap.at(v, 2)).dot(radial), 0.0);  // p above its neighbours
  }
}

TEST(LocalAttributes, PlaneInteriorIsZeroForEveryScalarAttribute) {
  const Mesh plane = make_grid_plane(40, 1.0);
  AttributeSet set(plane, AttributeScale::of(plane));
  for (LocalAttribute a : kAll) {
    if (a == LocalAttribute::position || a == LocalAttribute::normal) continue;
    const AttributeField& f = set.get(a);
    ASSERT_EQ(f.values.size(), plane.num_vertices() * f.dims) << attribute_name(a);
    for (std::size_t v = 0; v < plane.num_vertices(); ++v) {
      const Vec3& p = plane.positions[v];
      // The angle defect is non-zero at the four corners, which the cotangent Laplacian spreads
      // one ring; the graph Laplacian is non-zero on the border.
      if (std::min({p.x(), p.y(), 1.0 - p.x(), 1.0 - p.y()}) < 0.1) continue;
      for (int d = 0; d < f.dims; ++d)
        EXPECT_NEAR(f.at(v, d), 0.0, 1e-12) << attribute_name(a) << " at " << v;
    }
  }
}

TEST(LocalAttributes, NamesRoundTripAndUnknownIsRejected) {
  for (LocalAttribute a : kAll) EXPECT_EQ(parse_attribute(attribute_name(a)), a);
  EXPECT_FALSE(parse_attribute("curvature"));
  EXPECT_NO_THROW(check_map_name("curvedness"));
  EXPECT_NO_THROW(check_map_name("msdm2"));
  EXPECT_THROW(check_map_name("nope"), std::invalid_argument);
  EXPECT_EQ(attribute_dimensions(LocalAttribute::normal), 3);
  EXPECT_EQ(attribute_dimensions(LocalAttribute::saliency), 1);
}

TEST(LocalMapAverage, KeepsConstantsAndLinearFieldsAwayFromTheBorder) {
  const Mesh plane = make_grid_plane(50, 1.0);
  const MeshGraph graph(plane);
  std::vector<double> constant(plane.num_vertices(), 3.5), linear(plane.num_vertices());
  for (std::size_t v = 0; v < linear.size(); ++v)
    linear[v] = 2.0 * plane.positions[v].x() - plane.positions[v].y();
  const auto averaged = gaussian_averages(plane, graph, linear, {0.0, 0.05, 0.1});
  const auto flat = gaussian_average(plane, graph, constant, 0.1);
  ASSERT_EQ(averaged.size(), 3u);
  EXPECT_EQ(averaged[0], linear);
  for (std::size_t v = 0; v < linear.size(); ++v) {
    EXPECT_NEAR(flat[v], 3.5, 1e-12);
    const Vec3& p = plane.positions[v];
    if (std::min({p.x(), p.y(), 1.0 - p.x(), 1.0 - p.y()}) < 0.15) continue;
    // The grid's diagonals make the neighbourhood only nearly symmetric.
    EXPECT_NEAR(averaged[1][v], linear[v], 0.01) << v;
    EXPECT_NEAR(averaged[2][v], linear[v], 0.02) << v;
  }
}

TEST(LocalMapAverage, SpreadsASpikeAndRejectsBadInput) {
  const Mesh plane = make_grid_plane(40, 1.0);
  const MeshGraph graph(plane);
  std::vector<double> spike(plane.num_vertices(), 0.0);
  std::size_t centre = 0;
  for (std::size_t v = 0; v < spike.size(); ++v)
    if ((plane.positions[v] - Vec3(0.5, 0.5, 0)).norm() < 1e-9) centre = v;
  spike[centre] = 1.0;
  const auto averaged = gaussian_average(plane, graph, spike, 0.1);
  EXPECT_GT(averaged[centre], 0.0);
  EXPECT_LT(averaged[centre], 1.0);
  for (std::size_t v = 0; v < spike.size(); ++v) {
    const double d = (plane.positions[v] - plane.positions[centre]).norm();
    if (d > 0.1 + 0.025 * std::sqrt(2.0) + 1e-9) {  // past the last edge crossing the sphere
      EXPECT_EQ(averaged[v], 0.0) << v;
    }
    if (d > 0 && d < 0.05) {
      EXPECT_GT(averaged[v], 0.0) << v;
    }
  }
  EXPECT_THROW(gaussian_average(plane, graph, std::vector<double>(3, 0.0), 0.1), std::invalid_argument);
  EXPECT_THROW(gaussian_average(plane, graph, spike, -1.0), std::invalid_argument);
}

TEST(LocalMap, IdenticalMeshesGiveZeroMaps) {
  const Mesh sphere = bumped_sphere(3, 0.05);
  LocalMapper mapper(sphere, sphere);
  for (LocalAttribute a : kAll)
    for (AttributeDifference d : {AttributeDifference::simple, AttributeDifference::normalized})
      for (int scale : {0, 1, 2}) {
        const std::vector<double> map = mapper.attribute_map(a, d, scale);
        ASSERT_EQ(map.size(), sphere.num_vertices());
        const double worst = *std::max_element(map.begin(), map.end());
        EXPECT_LT(worst, 1e-9) << attribute_name(a) << " " << difference_name(d) << " scale " << scale;
        EXPECT_GE(*std::min_element(map.begin(), map.end()), 0.0);
      }
}

TEST(LocalMap, ADisplacedBumpIsWhereEveryMapPeaks) {
  const Mesh reference = make_icosphere(1.0, 4);
  const Mesh test = bumped_sphere(4, 0.06);
  LocalMapper mapper(reference, test);
  for (LocalAttribute a : kAll)
    for (AttributeDifference d : {AttributeDifference::simple, AttributeDifference::normalized})
      for (int scale : {0, 1}) {
        const std::vector<double> map = mapper.attribute_map(a, d, scale);
        const std::string what =
            std::string(attribute_name(a)) + " " + difference_name(d) + " " + std::to_string(scale);
        const std::size_t peak = std::max_element(map.begin(), map.end()) - map.begin();
        EXPECT_GT(map[peak], 0.0) << what;
        // A 0.036 R averaging or the one-ring operators may carry the peak just past the edge.
        EXPECT_LT(angle_from_pole(test.positions[peak]), kBumpAngle + 0.1) << what;
        double inside = 0, outside = 0;
        std::size_t n_in = 0, n_out = 0;
        for (std::size_t v = 0; v < map.size(); ++v) {
          const double angle = angle_from_pole(test.positions[v]);
          if (angle < kBumpAngle) inside += map[v], ++n_in;
          if (angle > 3 * kBumpAngle) outside += map[v], ++n_out;
        }
        // Saliency is rescaled by its global maximum, which the bump moves: far from it the two
        // meshes' saliency differ a little everywhere, and eq. 2 divides those small values by
        // small values.
        if (a == LocalAttribute::saliency && d == AttributeDifference::normalized) continue;
        EXPECT_GT(inside / n_in, 5.0 * outside / n_out) << what;
      }
}

TEST(LocalMap, PositionMapIsTheDistanceToTheReference) {
  const Mesh reference = make_icosphere(1.0, 3);
  Mesh test = reference;
  for (Vec3& p : test.positions) p *= 1.01;  // every vertex 0.01 outside the sphere's vertices
  LocalMapper mapper(reference, test);
  const auto simple = mapper.attribute_map(LocalAttribute::position, AttributeDifference::simple, 0);
  const auto normalized = mapper.attribute_map(LocalAttribute::position, AttributeDifference::normalized, 0);
  for (std::size_t v = 0; v < simple.size(); ++v) {
    EXPECT_GE(simple[v], 0.01 - 1e-12);  // the faces are inside the sphere: farther than 0.01
    EXPECT_LT(simple[v], 0.03);
    EXPECT_NEAR(normalized[v], simple[v] / mapper.largest_side(), 1e-15);
  }
}

TEST(LocalMap, CatalogMapsAreTakenGenerically) {
  const Mesh reference = make_icosphere(1.0, 3);
  const Mesh test = bumped_sphere(3, 0.05);
  NamedMaps maps(reference, test);
  const auto msdm2 = maps.map("msdm2", AttributeDifference::simple, 0);
  ASSERT_EQ(msdm2.size(), test.num_vertices());
  EXPECT_GT(*std::max_element(msdm2.begin(), msdm2.end()), 0.0);
  const auto averaged = maps.map("msdm2", AttributeDifference::simple, 2);
  EXPECT_NE(averaged, msdm2);
  EXPECT_THROW(maps.map("msdm2", AttributeDifference::normalized, 0), std::invalid_argument);
  EXPECT_THROW(maps.map("curvedness", AttributeDifference::simple, 3), std::invalid_argument);
  EXPECT_THROW(maps.map("appearance", AttributeDifference::simple, 0), std::invalid_argument);  // no map
}

// A real CAD mesh with noise on one half: the noisy half is what a local map must single out
// (a sanity check of the whole chain on real data, not the subjective dataset of paper 002).
TEST(LocalMap, NoisyHalfOfARealMeshIsFound) {
  JT_REQUIRE_SHARED();
  const Mesh* fandisk = test::shared_mesh("fandisk.obj");
  ASSERT_NE(fandisk, nullptr);
  const Mesh noisy_all = test::with_uniform_noise(*fandisk, 0.002 * fandisk->bbox().largest_side(), 7);
  Mesh test = *fandisk;
  const double mid = fandisk->bbox().center().x();
  std::vector<bool> noisy(test.num_vertices());
  for (std::size_t v = 0; v < test.num_vertices(); ++v) {
    noisy[v] = fandisk->positions[v].x() > mid;
    if (noisy[v]) test.positions[v] = noisy_all.positions[v];
  }
  NamedMaps maps(*fandisk, test);
  for (const char* name : {"curvedness", "normal", "laplacian_of_gaussian_curvature", "msdm2"}) {
    const double auc = retarget::roc_curve(maps.map(name, AttributeDifference::simple, 1), noisy).auc;
    EXPECT_GT(auc, 0.9) << name;
  }
}

}  // namespace
}  // namespace jt::metric
