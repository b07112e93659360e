// The rasterized renderer (the default) judges what the ray caster (the reference path) judges: on
// every view a tune renders, at the tune's default viewing, ColorVideoVDP between the two renders
// is at least 9.8 JOD, on the project's own assets and meshes and on the shared ones. The two
// differ by design only where a pixel's samples see one triangle: the ray caster shades each
// sample, the rasterizer the pixel's centre once (renderer.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "core/gltf_asset.h"
#include "core/primitives.h"
#include "metric/cvvdp/cvvdp.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "support/gltf_test_assets.h"
#include "support/test_support.h"
#include "tuner/rendered_scorer.h"

namespace {

constexpr double kAgreementJod = 9.8;

// The worst view's ColorVideoVDP JOD between the two renderers over a tune's six default views
// (18 degrees on standard_fhd).
double worst_view_agreement(const jt::render::Scene& scene, const std::string& label) {
  const jt::render::Bounds box = jt::render::drawn_bounds(scene);
  jt::render::ViewingCondition viewing;
  viewing.distance = viewing.distance_for_visual_angle(18, box.half_largest_side());
  jt::render::RenderSettings raster, ray;
  ray.ray_cast = true;
  double worst = 10;
  for (const jt::render::Camera& cam : jt::render::frame_views(box, jt::render::kDefaultViews, viewing)) {
    const jt::metric::cvvdp::Reference reference(
        jt::tuner::to_cvvdp_image(jt::render::render(scene, cam, ray)), viewing.display);
    const double jod =
        reference.compare(jt::tuner::to_cvvdp_image(jt::render::render(scene, cam, raster))).jod;
    worst = std::min(worst, jod);
  }
  std::printf("[ raster vs ray ] %-28s worst view %.4f JOD\n", label.c_str(), worst);
  return worst;
}

TEST(RasterAgreement, ProjectMeshesAndAssets) {
  jt::test::TempDir dir;
  EXPECT_GE(
      worst_view_agreement(jt::render::build_scene(jt::make_icosphere(1.0, 4), "icosphere"), "icosphere"),
      kAgreementJod);
  EXPECT_GE(
      worst_view_agreement(jt::render::build_scene(jt::make_torus(1.0, 0.35, 96, 48), "torus"), "torus"),
      kAgreementJod);
  const jt::GltfAsset grid = jt::read_gltf_asset(jt::test::textured_grid(dir.path(), 32).path.string());
  EXPECT_GE(worst_view_agreement(jt::render::build_scene(grid), "textured grid"), kAgreementJod);
  const jt::GltfAsset tex =
      jt::read_gltf_asset(jt::test::texture_transform_material(dir.path()).path.string());
  EXPECT_GE(worst_view_agreement(jt::render::build_scene(tex), "texture transform"), kAgreementJod);
  const jt::GltfAsset skinned =
      jt::read_gltf_asset(jt::test::skinned_tube_and_box(dir.path(), 1.0).path.string());
  EXPECT_GE(worst_view_agreement(jt::render::build_scene(skinned), "skinned tube and box"), kAgreementJod);
}

TEST(RasterAgreement, SharedAssets) {
  JT_REQUIRE_SHARED();
  for (const char* name : {"BoxTextured.glb", "Duck.glb", "CesiumMan.glb", "Avocado.glb", "BrainStem.glb"}) {
    const std::filesystem::path path = jt::test::shared_dir() / "assets" / name;
    if (!std::filesystem::exists(path)) continue;
    const jt::GltfAsset asset = jt::read_gltf_asset(path.string());
    EXPECT_GE(worst_view_agreement(jt::render::build_scene(asset), name), kAgreementJod) << name;
  }
}

TEST(RasterAgreement, SharedMeshes) {
  JT_REQUIRE_SHARED();
  for (const char* name : {"stanford-bunny.obj", "armadillo.obj", "lionstatue.obj", "nefertiti.obj",
                           "fandisk.obj", "igea.ply", "rocker-arm.obj", "spot.obj", "suzanne.obj",
                           "teapot.obj", "human_woman.obj", "plane_holes.obj", "sword-quad-dominant.obj"}) {
    const jt::Mesh* mesh = jt::test::shared_mesh(name);
    if (!mesh) continue;
    EXPECT_GE(worst_view_agreement(jt::render::build_scene(*mesh, name), name), kAgreementJod) << name;
  }
}

}  // namespace
