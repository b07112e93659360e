// The z-buffer rasterizer's visibility against the ray caster's (Embree) on the same sample grid,
// its exact rules on shared edges and vertices, near-plane clipping and determinism.
#include "render/rasterizer.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>

#include "core/gltf_asset.h"
#include "core/primitives.h"
#include "render/accelerator.h"
#include "render/scene.h"
#include "support/gltf_test_assets.h"
#include "support/test_support.h"

namespace {

using jt::render::Camera;
using jt::render::Scene;
using jt::render::Visibility;

// A square camera at `eye` looking at `target` with the given vertical field of view.
Camera look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double fov_deg, int side) {
  Camera c;
  c.eye = eye;
  c.forward = (target - eye).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  if (std::abs(c.forward.dot(up)) > 0.999) up = Eigen::Vector3d::UnitZ();
  c.right = c.forward.cross(up).normalized();
  c.up = c.right.cross(c.forward).normalized();
  c.tan_half_x = c.tan_half_y = std::tan(0.5 * fov_deg * 3.14159265358979323846 / 180.0);
  c.width = c.height = side;
  return c;
}

// What the ray caster sees through every sample, in Visibility's layout.
std::vector<std::uint32_t> ray_cast(const Scene& s, const Camera& cam, int ss) {
  std::vector<std::uint32_t> out;
  out.reserve(std::size_t(cam.width) * std::size_t(cam.height) * std::size_t(ss * ss));
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x)
      for (int j = 0; j < ss; ++j)
        for (int i = 0; i < ss; ++i) {
          const double sx = (x + (i + 0.5) / ss) / cam.width * 2.0 - 1.0;
          const double sy = 1.0 - (y + (j + 0.5) / ss) / cam.height * 2.0;
          const Eigen::Vector3d d =
              cam.forward + sx * cam.tan_half_x * cam.right + sy * cam.tan_half_y * cam.up;
          RTCRayHit r{};
          r.ray.org_x = float(cam.eye.x()), r.ray.org_y = float(cam.eye.y()),
          r.ray.org_z = float(cam.eye.z());
          r.ray.dir_x = float(d.x()), r.ray.dir_y = float(d.y()), r.ray.dir_z = float(d.z());
          r.ray.tnear = 0.f;
          r.ray.tfar = std::numeric_limits<float>::infinity();
          r.ray.mask = 0xffffffffu;
          r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
          r.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
          jt::render::intersect(jt::render::ray_accelerator(s), &r, 1);
          out.push_back(r.hit.geomID == RTC_INVALID_GEOMETRY_ID
                            ? Visibility::kNone
                            : jt::render::ray_accelerator(s).triangle(r.hit.geomID, r.hit.primID));
        }
  return out;
}

struct Agreement {
  std::size_t samples = 0, covered = 0, coverage_differs = 0, triangle_differs = 0;
};

Agreement compare(const Visibility& v, const std::vector<std::uint32_t>& rays) {
  Agreement a;
  a.samples = rays.size();
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const bool hit_r = v.triangle[k] != Visibility::kNone, hit_c = rays[k] != Visibility::kNone;
    a.covered += hit_r || hit_c;
    if (hit_r != hit_c)
      ++a.coverage_differs;
    else if (v.triangle[k] != rays[k])
      ++a.triangle_differs;
  }
  return a;
}

// A hand-built scene: the rasterizer reads positions, triangles, single_sided and the bounds.
Scene triangles_scene(std::vector<Eigen::Vector3f> positions, std::vector<std::array<std::uint32_t, 3>> tris,
                      std::size_t single_sided) {
  Scene s;
  s.positions = std::move(positions);
  s.triangles = std::move(tris);
  s.single_sided = single_sided;
  Eigen::Vector3f lo = s.positions[0], hi = s.positions[0];
  for (const auto& p : s.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  s.center = (0.5f * (lo + hi)).cast<double>();
  for (const auto& p : s.positions) s.radius = std::max(s.radius, (p.cast<double>() - s.center).norm());
  return s;
}

TEST(Rasterizer, SeesWhatTheRayCasterSeesOnASphereAndATorus) {
  for (const jt::Mesh& mesh : {jt::make_icosphere(1.0, 4), jt::make_torus(1.0, 0.3, 96, 48)}) {
    const Scene s = jt::render::build_scene(mesh, "m");
    for (const Eigen::Vector3d& dir : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 2, 3).normalized()}) {
      const Camera cam = look_at(s.center + 4.0 * s.radius * dir, s.center, 32, 160);
      const Visibility v = jt::render::rasterize(s, cam, 2);
      const Agreement a = compare(v, ray_cast(s, cam, 2));
      ASSERT_GT(a.covered, a.samples / 10);
      // Both answer "the closest triangle through this sample centre"; they may differ only where
      // the sample is within rounding of an edge: a few samples in ten thousand.
      EXPECT_LT(double(a.coverage_differs), 2e-4 * double(a.covered)) << mesh.num_faces();
      EXPECT_LT(double(a.triangle_differs), 5e-3 * double(a.covered)) << mesh.num_faces();
    }
  }
}

TEST(Rasterizer, CullsBackFacesOfSingleSidedTrianglesAsTheRayCasterDoes) {
  jt::test::TempDir dir;
  const jt::GltfAsset asset = jt::read_gltf_asset(jt::test::two_mesh_scene(dir.path()).path.string());
  const Scene s = jt::render::build_scene(asset);
  ASSERT_GT(s.single_sided, 0u);
  for (const Eigen::Vector3d& dir :
       {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(-2, 1, -1).normalized()}) {
    const Camera cam = look_at(s.center + 3.0 * s.radius * dir, s.center, 40, 128);
    const Visibility v = jt::render::rasterize(s, cam, 2);
    const Agreement a = compare(v, ray_cast(s, cam, 2));
    ASSERT_GT(a.covered, 0u);
    EXPECT_LT(double(a.coverage_differs), 1e-3 * double(a.covered));
    EXPECT_LT(double(a.triangle_differs), 5e-3 * double(a.covered));
  }
  // From behind the grid (its material is single-sided), none of its triangles may be seen.
  const Scene grid =
      triangles_scene({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, {{{0, 1, 2}}, {{0, 2, 3}}}, 2);
  const Visibility front = jt::render::rasterize(grid, look_at({0, 0, 3}, {0, 0, 0}, 60, 32), 1);
  const Visibility back = jt::render::rasterize(grid, look_at({0, 0, -3}, {0, 0, 0}, 60, 32), 1);
  EXPECT_GT(std::count_if(front.triangle.begin(), front.triangle.end(),
                          [](auto t) { return t != Visibility::kNone; }),
            0);
  EXPECT_EQ(std::count(back.triangle.begin(), back.triangle.end(), Visibility::kNone),
            std::ptrdiff_t(back.triangle.size()));
}

// The camera on the z axis sees x = 0 at the centre of an odd-sized image, exactly on a column of
// sample centres: samples on a shared edge must go to exactly one of its two triangles, whichever
// comes first in the triangle list.
TEST(Rasterizer, SamplesOnASharedEdgeGoToExactlyOneTriangle) {
  const Camera cam = look_at({0, 0, 4}, {0, 0, 0}, 40, 9);
  const std::vector<Eigen::Vector3f> p = {{-1, -1, 0}, {0, -1, 0}, {0, 1, 0},
                                          {-1, 1, 0},  {1, -1, 0}, {1, 1, 0}};
  // Left square (0,1,2,3) and right square (1,4,5,2), sharing the edge x = 0.
  const std::array<std::uint32_t, 3> l0{0, 1, 2}, l1{0, 2, 3}, r0{1, 4, 5}, r1{1, 5, 2};
  const Visibility left_first = jt::render::rasterize(triangles_scene(p, {l0, l1, r0, r1}, 0), cam, 1);
  const Visibility right_first = jt::render::rasterize(triangles_scene(p, {r0, r1, l0, l1}, 0), cam, 1);
  const int mid = 4;             // column 4 of 9: centre 4.5 = half of 9
  for (int y = 1; y < 8; ++y) {  // rows 1..7 see y in [-1, 1]
    const std::uint32_t a = left_first.at(mid, y, 0, 0), b = right_first.at(mid, y, 0, 0);
    ASSERT_NE(a, Visibility::kNone) << y;  // no gap
    ASSERT_NE(b, Visibility::kNone) << y;
    // The same side owns the sample in both orders (left: triangles 0-1 first, 2-3 second).
    EXPECT_EQ(a < 2, b >= 2) << "row " << y << ": covered by both sides, so the order decided";
  }
}

// A fan of six triangles around a vertex that projects exactly onto a sample centre: that sample is
// covered, and by the same triangle whatever the order of the list (so by exactly one).
TEST(Rasterizer, ASampleOnASharedVertexIsCoveredExactlyOnce) {
  const Camera cam = look_at({0, 0, 4}, {0, 0, 0}, 40, 9);
  std::vector<Eigen::Vector3f> p = {{0, 0, 0}};
  for (int k = 0; k < 6; ++k) {
    const double a = k * 3.14159265358979323846 / 3;
    p.push_back({float(std::cos(a)), float(std::sin(a)), 0.f});
  }
  std::vector<std::array<std::uint32_t, 3>> fan;
  for (std::uint32_t k = 0; k < 6; ++k) fan.push_back({0, 1 + k, 1 + (k + 1) % 6});
  std::vector<std::array<std::uint32_t, 3>> reversed(fan.rbegin(), fan.rend());
  const std::uint32_t a = jt::render::rasterize(triangles_scene(p, fan, 0), cam, 1).at(4, 4, 0, 0);
  const std::uint32_t b = jt::render::rasterize(triangles_scene(p, reversed, 0), cam, 1).at(4, 4, 0, 0);
  ASSERT_NE(a, Visibility::kNone);
  ASSERT_NE(b, Visibility::kNone);
  EXPECT_EQ(fan[a], reversed[b]);
}

TEST(Rasterizer, ClipsAtTheEyeAndSeesWhatARayFromInsideSees) {
  // The eye inside a sphere: every sample sees the inside (the bare mesh is double-sided), and
  // triangles behind the eye are clipped, not projected through it.
  const Scene s = jt::render::build_scene(jt::make_icosphere(1.0, 3), "sphere");
  const Camera cam = look_at({0.2, 0.1, 0.3}, {0, 0, -1}, 60, 96);
  const Visibility v = jt::render::rasterize(s, cam, 2);
  const Agreement a = compare(v, ray_cast(s, cam, 2));
  EXPECT_EQ(std::count(v.triangle.begin(), v.triangle.end(), Visibility::kNone), 0);
  EXPECT_EQ(a.coverage_differs, 0u);
  EXPECT_LT(double(a.triangle_differs), 5e-3 * double(a.samples));
}

TEST(Rasterizer, IdenticalOnAnyThreadCount) {
  const Scene s = jt::render::build_scene(jt::make_torus(1.0, 0.3, 64, 32), "torus");
  const Camera cam = look_at({2, 3, 4}, {0, 0, 0}, 30, 200);
  const Visibility all = jt::render::rasterize(s, cam, 3);
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    EXPECT_EQ(jt::render::rasterize(s, cam, 3).triangle, all.triangle) << threads;
  }
}

TEST(Rasterizer, RefusesWhatTheRendererRefuses) {
  const Scene s = jt::render::build_scene(jt::make_icosphere(1.0, 1), "s");
  Camera cam = look_at({0, 0, 3}, {0, 0, 0}, 40, 16);
  EXPECT_THROW(jt::render::rasterize(s, cam, 0), std::invalid_argument);
  EXPECT_THROW(jt::render::rasterize(s, cam, 9), std::invalid_argument);
  cam.width = 0;
  EXPECT_THROW(jt::render::rasterize(s, cam, 2), std::invalid_argument);
}

}  // namespace
