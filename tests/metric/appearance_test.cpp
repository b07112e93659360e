#include "metric/appearance/appearance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "core/primitives.h"
#include "metric/appearance/appearance_directional.h"
#include "metric/appearance/appearance_shading.h"
#include "metric/appearance/appearance_surface.h"

namespace {

using jt::metric::appearance_error;
using jt::metric::AppearanceOptions;
using jt::metric::Shading;

AppearanceOptions with(Shading s) {
  AppearanceOptions o;
  o.shading = s;
  return o;
}

// A sphere with a smooth radial bump pattern of the given amplitude.
jt::Mesh bumpy_sphere(double amplitude) {
  jt::Mesh m = jt::make_icosphere(1.0, 4);
  for (jt::Vec3& p : m.positions) {
    const double d = std::sin(5 * p.x()) * std::sin(5 * p.y()) * std::sin(5 * p.z());
    p *= 1.0 + amplitude * d;
  }
  return m;
}

jt::Mesh jittered(const jt::Mesh& m, double amplitude) {
  jt::Mesh out = m;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (jt::Vec3& p : out.positions) p += jt::Vec3(u(rng), u(rng), u(rng));
  return out;
}

jt::Mesh transformed(const jt::Mesh& m, const Eigen::Matrix3d& r) {
  jt::Mesh out = m;
  for (jt::Vec3& p : out.positions) p = r * p;
  return out;
}

Eigen::Matrix3d some_rotation() {
  return Eigen::AngleAxisd(0.7, jt::Vec3(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
}

TEST(Appearance, IdenticalMeshesGiveZero) {
  const jt::Mesh m = bumpy_sphere(0.05);
  for (Shading s : {Shading::Flat, Shading::Phong}) {
    const auto r = appearance_error(m, m, with(s));
    EXPECT_LT(r.ref_to_test, 1e-20);
    EXPECT_LT(r.test_to_ref, 1e-20);
    EXPECT_LT(r.symmetric, 1e-20);
  }
}

TEST(Appearance, RotatingBothMeshesWithTheCameraChangesNothing) {
  // The light is bound to the camera: turning the whole scene (meshes, camera, light) leaves every
  // colour, hence the error, as it was. Exactly so for Phong. Under flat shading a point that
  // projects onto an edge or a vertex of the other mesh (all the points in the wedge outside a convex
  // crease do) takes the normal of whichever adjacent face the tree returns, and the rounding of the
  // rotated coordinates can change that choice: a few parts per million.
  // The test is jittered: a copy that shares the reference's symmetry puts samples exactly on the
  // planes where the closest face switches, and the rotation's rounding would pick sides there.
  const jt::Mesh ref = bumpy_sphere(0.0), test = jittered(bumpy_sphere(0.04), 0.003);
  const Eigen::Matrix3d q = some_rotation();
  for (Shading s : {Shading::Flat, Shading::Phong}) {
    SCOPED_TRACE(jt::metric::shading_name(s));
    const double tolerance = s == Shading::Phong ? 1e-9 : 1e-4;
    const auto a = appearance_error(ref, test, with(s));
    const auto b = appearance_error(transformed(ref, q), transformed(test, q), with(s));
    EXPECT_GT(a.symmetric, 1e-4);
    EXPECT_NEAR(b.ref_to_test, a.ref_to_test, tolerance * a.ref_to_test);
    EXPECT_NEAR(b.test_to_ref, a.test_to_ref, tolerance * a.test_to_ref);
  }
}

TEST(Appearance, RotatedCopyBroughtIntoTheReferenceFrameGivesZero) {
  // A rotated copy seen by a camera that turned with it looks the same: comparing it means rotating
  // its viewing directions back, i.e. expressing it in the reference's frame. Compared where it
  // stands, the projection pairs unrelated points and the error is large.
  const jt::Mesh ref = bumpy_sphere(0.05);
  const Eigen::Matrix3d q = some_rotation();
  const jt::Mesh rotated = transformed(ref, q);
  for (Shading s : {Shading::Flat, Shading::Phong}) {
    const auto in_place = appearance_error(ref, rotated, with(s));
    const auto aligned = appearance_error(ref, transformed(rotated, q.transpose()), with(s));
    EXPECT_GT(in_place.symmetric, 1e-3);
    EXPECT_LT(aligned.symmetric, 1e-12);
  }
}

TEST(Appearance, DoublingADisplacementIncreasesTheError) {
  const jt::Mesh ref = bumpy_sphere(0.0);
  for (Shading s : {Shading::Flat, Shading::Phong}) {
    const auto one = appearance_error(ref, bumpy_sphere(0.02), with(s));
    const auto two = appearance_error(ref, bumpy_sphere(0.04), with(s));
    EXPECT_GT(one.symmetric, 0.0);
    EXPECT_GT(two.ref_to_test, 1.5 * one.ref_to_test);
    EXPECT_GT(two.test_to_ref, 1.5 * one.test_to_ref);
  }
}

// A grid plane and a copy tilted by `angle` about its middle line.
std::pair<jt::Mesh, jt::Mesh> plane_and_tilted(double angle) {
  const jt::Mesh ref = jt::make_grid_plane(8, 1.0);
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(angle, jt::Vec3::UnitX()).toRotationMatrix();
  jt::Mesh test = ref;
  for (jt::Vec3& p : test.positions) p = tilt * (p - jt::Vec3(0.5, 0.5, 0.0)) + jt::Vec3(0.5, 0.5, 0.0);
  return {ref, test};
}

TEST(Appearance, FlatAndPhongAgreeOnAPlanarPatch) {
  // On a plane the interpolated normal is the face normal, so without the specular term (which only
  // the Phong shader has) both shaders colour it alike, whichever samples they use, as long as the
  // tilted copy faces every direction of the hemisphere: the tilt stays below the lowest direction's
  // elevation. (Past it the flat shader, two-sided, lights the copy's back; Phong's does not.)
  AppearanceOptions flat = with(Shading::Flat), phong = with(Shading::Phong);
  flat.specular = phong.specular = jt::Vec3::Zero();
  const jt::metric::DirectionalError hemisphere(Shading::Flat, jt::metric::shading_model(flat),
                                                flat.lebedev_points);
  double lowest = 1.0;
  for (const auto& d : hemisphere.directions()) lowest = std::min(lowest, d.z);
  const double angle = 0.9 * std::asin(lowest);
  const auto [ref, test] = plane_and_tilted(angle);
  const auto f = appearance_error(ref, test, flat);
  const auto p = appearance_error(ref, test, phong);
  EXPECT_GT(f.symmetric, 1e-6);
  EXPECT_NEAR(p.ref_to_test, f.ref_to_test, 1e-12);
  EXPECT_NEAR(p.test_to_ref, f.test_to_ref, 1e-12);
  // Every sample sees the same normal pair, so the error is the hemisphere error of that pair.
  EXPECT_NEAR(f.ref_to_test, hemisphere(std::sin(angle), std::cos(angle)), 1e-12);
}

TEST(Appearance, FlatAndPhongPartWhereTheCopyIsSeenFromBehind) {
  // Tilted further, some hemisphere directions see the copy from behind: the flat shader's
  // derivative normal still faces the camera (lit), Phong's interpolated normal does not (ambient
  // only), so the two errors stop agreeing.
  AppearanceOptions flat = with(Shading::Flat), phong = with(Shading::Phong);
  flat.specular = phong.specular = jt::Vec3::Zero();
  const auto [ref, test] = plane_and_tilted(0.3);
  const double f = appearance_error(ref, test, flat).ref_to_test;
  const double p = appearance_error(ref, test, phong).ref_to_test;
  EXPECT_GT(std::abs(p - f), 1e-3 * f);
}

TEST(Appearance, MeanOverTheSurfaceIsAreaWeighted) {
  // Two unit squares far apart: one made of 2 triangles, tilted in the test; one made of 40, left in
  // place. Weighted by area the error is half the tilted square's; weighted by sample count it
  // would be 2/42 of it.
  jt::Mesh ref, test;
  auto add_strip = [](jt::Mesh& m, int n, double z) {
    for (int i = 0; i < n; ++i) {
      const double a = double(i) / n, b = double(i + 1) / n;
      const auto base = static_cast<std::uint32_t>(m.positions.size());
      m.positions.insert(m.positions.end(), {{a, 0, z}, {b, 0, z}, {b, 1, z}, {a, 1, z}});
      m.faces.push_back({base, base + 1, base + 2});
      m.faces.push_back({base, base + 2, base + 3});
    }
  };
  add_strip(ref, 1, 0.0);
  add_strip(ref, 20, 10.0);
  // The tilted square is larger, so every point of the coarse square projects inside it.
  const double angle = 0.3;
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(angle, jt::Vec3::UnitX()).toRotationMatrix();
  const jt::Vec3 centre(0.5, 0.5, 0.0);
  for (const jt::Vec3& p : {jt::Vec3(-1, -1, 0), jt::Vec3(2, -1, 0), jt::Vec3(2, 2, 0), jt::Vec3(-1, 2, 0)})
    test.positions.push_back(tilt * (p - centre) + centre);
  test.faces = {{0, 1, 2}, {0, 2, 3}};
  add_strip(test, 20, 10.0);
  const AppearanceOptions o = with(Shading::Flat);
  const jt::metric::DirectionalError hemisphere(Shading::Flat, jt::metric::shading_model(o),
                                                o.lebedev_points);
  EXPECT_NEAR(appearance_error(ref, test, o).ref_to_test, 0.5 * hemisphere(std::sin(angle), std::cos(angle)),
              1e-12);
}

TEST(Appearance, SurfaceSamplesIntegrateLinearFunctionsExactly) {
  // Both sample layouts are exact for functions linear over each triangle: weights sum to the area,
  // and the first moments are the area-weighted centroids.
  const jt::Mesh m = bumpy_sphere(0.05);
  double area = 0.0;
  jt::Vec3 moment = jt::Vec3::Zero();
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& t = m.faces[f];
    const double a = jt::face_area(m, f);
    area += a;
    moment += a * (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0;
  }
  for (Shading s : {Shading::Flat, Shading::Phong}) {
    const jt::metric::AppearanceSurface surface(m, "test", s);
    EXPECT_NEAR(surface.area(), area, 1e-12 * area);
    EXPECT_NEAR(surface.integrate([](const jt::Vec3&, const jt::Vec3&) { return 1.0; }), area, 1e-12 * area);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(surface.integrate([k](const jt::Vec3& p, const jt::Vec3&) { return p[k] + 2.0; }),
                  moment[k] + 2.0 * area, 1e-12 * area);
    // Every shading normal is a unit vector.
    EXPECT_NEAR(surface.integrate([](const jt::Vec3&, const jt::Vec3& n) { return n.norm(); }), area,
                1e-12 * area);
  }
}

TEST(Appearance, ShadersFollowTheAppendix) {
  const jt::metric::ShadingModel m;
  const glm::dvec3 up(0, 0, 1);
  // Head-on: full Lambert term; Phong adds the full highlight.
  EXPECT_NEAR(jt::metric::flat_radiance(m, up, up).x, 0.7, 1e-15);
  EXPECT_NEAR(jt::metric::phong_radiance(m, up, up).x, 1.0, 1e-15);
  // Flat shading is two-sided (its normal comes from screen-space derivatives); Phong's is not.
  EXPECT_NEAR(jt::metric::flat_radiance(m, -up, up).x, 0.7, 1e-15);
  EXPECT_NEAR(jt::metric::phong_radiance(m, glm::dvec3(1, 0, 0), up).x, 0.1, 1e-15);
  // At 60° the Lambert term is 1/2 and R·E = 2cos²θ − 1 < 0: no highlight.
  const glm::dvec3 w(std::sin(M_PI / 3), 0, std::cos(M_PI / 3));
  EXPECT_NEAR(jt::metric::phong_radiance(m, up, w).x, 0.1 + 0.6 * 0.5, 1e-12);
  // At 20°: R·E = cos 40°, raised to spec_coef.
  const glm::dvec3 w20(std::sin(M_PI / 9), 0, std::cos(M_PI / 9));
  EXPECT_NEAR(jt::metric::phong_radiance(m, up, w20).x,
              0.1 + 0.6 * std::cos(M_PI / 9) + 0.3 * std::pow(std::cos(2 * M_PI / 9), 32.0), 1e-12);
}

TEST(Appearance, ReferenceIsReusableAcrossThreads) {
  const jt::Mesh ref = bumpy_sphere(0.0);
  const jt::metric::AppearanceReference prepared(ref, with(Shading::Phong));
  const jt::Mesh a = bumpy_sphere(0.02), b = bumpy_sphere(0.04);
  const auto expect_a = appearance_error(ref, a, with(Shading::Phong));
  const auto expect_b = appearance_error(ref, b, with(Shading::Phong));
  jt::metric::AppearanceResult got_a, got_b;
  std::thread ta([&] { got_a = prepared.compare(a); });
  std::thread tb([&] { got_b = prepared.compare(b); });
  ta.join();
  tb.join();
  EXPECT_EQ(got_a.symmetric, expect_a.symmetric);
  EXPECT_EQ(got_b.symmetric, expect_b.symmetric);
}

TEST(Appearance, RejectsBadInput) {
  const jt::Mesh m = jt::make_icosphere(1.0, 1);
  AppearanceOptions o;
  o.lebedev_points = 51;
  EXPECT_THROW(appearance_error(m, m, o), std::invalid_argument);
  o = AppearanceOptions();
  o.spec_coef = -1;
  EXPECT_THROW(appearance_error(m, m, o), std::invalid_argument);
  jt::Mesh flat_only = m;
  for (auto& f : flat_only.faces) f = {f[0], f[0], f[1]};
  EXPECT_THROW(appearance_error(m, flat_only, AppearanceOptions()), std::invalid_argument);
  EXPECT_THROW(appearance_error(jt::Mesh(), m, AppearanceOptions()), std::invalid_argument);
}

}  // namespace
