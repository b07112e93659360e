// What reading and writing whole glTF assets costs `tune` on the shared assets (../shared/assets):
// the asset path (read the document, tune its primitives, write the asset back) against the bare-mesh
// path the tuner had before (load the merged triangles, tune them as one mesh, write one Draco GLB).
// The asset path should add at most 10%. Also the reader and writer alone, and the tune with its
// images kept (BM_TuneAssetImagesKept) against the default image search (BM_TuneAssetPath).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "core/gltf_asset.h"
#include "core/gltf_writer.h"
#include "core/mesh_io.h"
#include "support/test_support.h"
#include "tuner/tune.h"
#include "tuner/tune_input.h"

namespace {

namespace fs = std::filesystem;

std::string asset_path(const char* name) {
  const fs::path shared = jt::test::shared_dir();
  return shared.empty() ? std::string() : (shared / "assets" / name).string();
}

jt::tuner::TuneOptions quiet_options() {
  jt::tuner::TuneOptions o;
  o.progress = nullptr;
  return o;
}

void BM_TuneAssetPath(benchmark::State& state, const char* name) {
  const std::string path = asset_path(name);
  if (path.empty() || !fs::exists(path)) return state.SkipWithError("../shared/assets is absent");
  jt::test::TempDir dir;
  for (auto _ : state) {
    const jt::tuner::TuneInput input = jt::tuner::load_tune_input(path);
    const jt::tuner::TuneRun run = jt::tuner::tune(input.loaded.mesh, quiet_options(), input.source());
    state.counters["bytes"] = double(run.write_chosen(dir.file("out.glb").string()));
  }
}

// The same tune with every image kept as read (`--images keep`), against BM_TuneAssetPath's default,
// where image candidates are searched with the geometry: what the image search costs.
void BM_TuneAssetImagesKept(benchmark::State& state, const char* name) {
  const std::string path = asset_path(name);
  if (path.empty() || !fs::exists(path)) return state.SkipWithError("../shared/assets is absent");
  jt::test::TempDir dir;
  jt::tuner::TuneOptions options = quiet_options();
  options.images.mode = jt::tuner::ImageMode::Keep;
  for (auto _ : state) {
    const jt::tuner::TuneInput input = jt::tuner::load_tune_input(path);
    const jt::tuner::TuneRun run = jt::tuner::tune(input.loaded.mesh, options, input.source());
    state.counters["bytes"] = double(run.write_chosen(dir.file("out.glb").string()));
  }
}

void BM_TuneBareMeshPath(benchmark::State& state, const char* name) {
  const std::string path = asset_path(name);
  if (path.empty() || !fs::exists(path)) return state.SkipWithError("../shared/assets is absent");
  jt::test::TempDir dir;
  for (auto _ : state) {
    const jt::LoadedMesh loaded = jt::load_mesh(path);
    const jt::tuner::TuneRun run = jt::tuner::tune(loaded.mesh, quiet_options());
    state.counters["bytes"] = double(run.write_chosen(dir.file("out.glb").string()));
  }
}

void BM_ReadAsset(benchmark::State& state, const char* name) {
  const std::string path = asset_path(name);
  if (path.empty() || !fs::exists(path)) return state.SkipWithError("../shared/assets is absent");
  for (auto _ : state) benchmark::DoNotOptimize(jt::read_gltf_asset(path));
}

void BM_WriteAssetUnchanged(benchmark::State& state, const char* name) {
  const std::string path = asset_path(name);
  if (path.empty() || !fs::exists(path)) return state.SkipWithError("../shared/assets is absent");
  const jt::GltfAsset asset = jt::read_gltf_asset(path);
  const jt::AssetReplacements none(asset.primitives.size(), nullptr);
  for (auto _ : state) benchmark::DoNotOptimize(jt::serialize_asset(asset, none, jt::AssetFormat::Glb, "x"));
}

#define JT_ASSET_BENCHES(name)                                                                              \
  BENCHMARK_CAPTURE(BM_TuneAssetPath, name, #name ".glb")->Unit(benchmark::kMillisecond)->UseRealTime();    \
  BENCHMARK_CAPTURE(BM_TuneAssetImagesKept, name, #name ".glb")                                             \
      ->Unit(benchmark::kMillisecond)                                                                       \
      ->UseRealTime();                                                                                      \
  BENCHMARK_CAPTURE(BM_TuneBareMeshPath, name, #name ".glb")->Unit(benchmark::kMillisecond)->UseRealTime(); \
  BENCHMARK_CAPTURE(BM_ReadAsset, name, #name ".glb")->Unit(benchmark::kMillisecond);                       \
  BENCHMARK_CAPTURE(BM_WriteAssetUnchanged, name, #name ".glb")->Unit(benchmark::kMillisecond);

JT_ASSET_BENCHES(Duck)
JT_ASSET_BENCHES(Avocado)
JT_ASSET_BENCHES(CesiumMan)
JT_ASSET_BENCHES(BoxTextured)

}  // namespace

BENCHMARK_MAIN();
