// Decoding time of whole files, Draco against EXT_meshopt_compression, on the shared assets
// (../shared/assets): each asset's tuned primitives written with one codec forced, at 14 position
// bits over the asset's side and the attribute plan tune uses, read back, and every compressed
// stream decoded with the libraries' decoders (tuner/decode_cost.h: draco::Decoder;
// meshopt_decodeVertexBuffer / meshopt_decodeIndexBuffer with the views' filters). Counters: the
// file's bytes and its compressed geometry's. Skips an asset that is absent.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "core/gltf_asset.h"
#include "support/test_support.h"
#include "tuner/asset_candidates.h"
#include "tuner/decode_cost.h"

namespace {

namespace fs = std::filesystem;

const char* const kAssets[] = {"Duck.glb", "BoxTextured.glb", "Avocado.glb", "CesiumMan.glb",
                               "BrainStem.glb"};

void BM_DecodeFile(benchmark::State& state) {
  const char* name = kAssets[state.range(0)];
  const auto codec = state.range(1) ? jt::codecs::CodecChoice::Meshopt : jt::codecs::CodecChoice::Draco;
  const fs::path shared = jt::test::shared_dir();
  const fs::path in = shared.empty() ? fs::path() : shared / "assets" / name;
  if (in.empty() || !fs::exists(in)) {
    state.SkipWithError((std::string(name) + ": ../shared/assets is absent").c_str());
    return;
  }
  const auto asset = std::make_shared<jt::GltfAsset>(jt::read_gltf_asset(in.string()));
  jt::tuner::AssetSource source(asset);
  source.build_levels({1.0}, {});
  jt::codecs::EncodeOptions options;
  options.qp = 14;
  options.codec = codec;
  const fs::path out = fs::temp_directory_path() / ("bench_codec_files_" + std::to_string(state.range(0)) +
                                                    "_" + jt::codecs::to_string(codec) + ".glb");
  const std::size_t bytes = source.write(0, options, out.string());
  const jt::GltfAsset written = jt::read_gltf_asset(out.string());
  const jt::tuner::AssetOutcome outcome = source.describe(0, options);
  fs::remove(out);
  for (auto _ : state) {
    const jt::tuner::DecodeSeconds d = jt::tuner::measure_decode_seconds(written, 1);
    state.SetIterationTime(d.draco + d.meshopt);
  }
  state.SetLabel(std::string(name) + " " + jt::codecs::to_string(codec));
  state.counters["file_bytes"] = double(bytes);
  state.counters["geometry_bytes"] = double(outcome.geometry_bytes_out);
}
BENCHMARK(BM_DecodeFile)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
