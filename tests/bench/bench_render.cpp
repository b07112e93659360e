// Rendering speed (render/renderer.h): a 100K-triangle view at 1080p (1920 x 1080), untextured and
// textured, 2 x 2 and 3 x 3 supersampling; scene building (the per-candidate cost before rendering);
// a default-condition view (916 x 916) of ../shared/assets/Duck.glb when present.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "core/gltf_asset.h"
#include "core/primitives.h"
#include "render/accelerator.h"
#include "render/rasterizer.h"
#include "render/renderer.h"
#include "support/gltf_test_assets.h"
#include "support/test_support.h"

namespace {

// 2 * 320 * 160 = 102,400 triangles.
const jt::Mesh& torus() {
  static const jt::Mesh m = jt::make_torus(1.0, 0.35, 320, 160);
  return m;
}

// A 1920 x 1080 camera on the scene, the object spanning the image height as in a close-up.
jt::render::Camera hd_camera(const jt::render::Scene& s, const jt::render::ViewDirection& dir) {
  const jt::render::Bounds box = jt::render::drawn_bounds(s);
  jt::render::ViewingCondition v;
  v.distance = box.half_diagonal() / std::tan(0.5 * v.fov_deg * M_PI / 180);  // its sphere fills the height
  jt::render::Camera cam = jt::render::frame_camera(box, dir, v);
  cam.width = 1920;
  cam.height = 1080;
  cam.tan_half_x = cam.tan_half_y * 1920.0 / 1080.0;
  return cam;
}

void BM_RenderTorus100K_1080p(benchmark::State& state) {
  const jt::render::Scene scene = jt::render::build_scene(torus(), "torus");
  const jt::render::Camera cam = hd_camera(scene, {30, 40});
  jt::render::RenderSettings settings;
  settings.samples_per_side = int(state.range(0));
  settings.ray_cast = state.range(1) != 0;
  jt::render::ray_accelerator(scene);  // built once, outside the timing, as a tune's scenes share it
  for (auto _ : state) benchmark::DoNotOptimize(jt::render::render(scene, cam, settings).rgb.data());
  state.counters["triangles"] = double(scene.num_triangles());
  state.counters["samples"] = 1920.0 * 1080 * settings.samples_per_side * settings.samples_per_side;
}
// Second argument: 0 rasterized (the default), 1 ray cast (the reference path).
BENCHMARK(BM_RenderTorus100K_1080p)
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({3, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// textured_grid(224): 100,352 triangles with the checker texture, seen obliquely.
void BM_RenderTexturedGrid100K_1080p(benchmark::State& state) {
  jt::test::TempDir dir;
  const jt::GltfAsset asset = jt::read_gltf_asset(jt::test::textured_grid(dir.path(), 224).path.string());
  const jt::render::Scene scene = jt::render::build_scene(asset);
  const jt::render::Camera cam = hd_camera(scene, {20, 10});
  jt::render::RenderSettings settings;
  settings.ray_cast = state.range(0) != 0;
  jt::render::ray_accelerator(scene);
  for (auto _ : state) benchmark::DoNotOptimize(jt::render::render(scene, cam, settings).rgb.data());
  state.counters["triangles"] = double(scene.num_triangles());
}
BENCHMARK(BM_RenderTexturedGrid100K_1080p)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Visibility alone: which triangle each sample sees, by z-buffer rasterization (render/rasterizer.h)
// and by casting the same rays (what render() spends outside shading).
void BM_RasterizeTorus100K_1080p(benchmark::State& state) {
  const jt::render::Scene scene = jt::render::build_scene(torus(), "torus");
  const jt::render::Camera cam = hd_camera(scene, {30, 40});
  for (auto _ : state) benchmark::DoNotOptimize(jt::render::rasterize(scene, cam, 2).triangle.data());
  state.counters["samples"] = 1920.0 * 1080 * 4;
}
BENCHMARK(BM_RasterizeTorus100K_1080p)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BuildScene100K(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(jt::render::build_scene(torus(), "torus").triangles.data());
}
BENCHMARK(BM_BuildScene100K)->Unit(benchmark::kMillisecond)->UseRealTime();

// What a ray-cast render adds to a scene before its first ray (a rasterized render skips it).
void BM_BuildAccelerator100K(benchmark::State& state) {
  const jt::render::Scene scene = jt::render::build_scene(torus(), "torus");
  for (auto _ : state) benchmark::DoNotOptimize(jt::render::build_accelerator(scene).get());
}
BENCHMARK(BM_BuildAccelerator100K)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderDuckDefaultView(benchmark::State& state) {
  const auto path = jt::test::shared_dir() / "assets" / "Duck.glb";
  if (jt::test::shared_dir().empty() || !std::filesystem::exists(path))
    return state.SkipWithError("../shared/assets/Duck.glb is absent");
  const jt::GltfAsset asset = jt::read_gltf_asset(path.string());
  const jt::render::Scene scene = jt::render::build_scene(asset);
  // tune's default viewing: the bounding box's largest side spans 18 degrees.
  const jt::render::Bounds box = jt::render::drawn_bounds(scene);
  jt::render::ViewingCondition v;
  v.distance = v.distance_for_visual_angle(18, box.half_largest_side());
  const jt::render::Camera cam = jt::render::frame_camera(box, {0, 0}, v);
  for (auto _ : state) benchmark::DoNotOptimize(jt::render::render(scene, cam).rgb.data());
  state.counters["side"] = cam.width;
}
BENCHMARK(BM_RenderDuckDefaultView)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
