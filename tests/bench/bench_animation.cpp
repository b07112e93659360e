// Animation candidates: keyframe reduction and meshopt encoding of every sampler of the generated
// animated tube, and of the shared BrainStem (57 samplers of 1,309 keys) when ../shared is there.
#include <benchmark/benchmark.h>

#include "codecs/animation_candidates.h"
#include "core/gltf_asset.h"
#include "support/animated_test_assets.h"
#include "support/test_support.h"

namespace {

const jt::GltfAsset& tube() {
  static const jt::test::TempDir dir;
  static const jt::GltfAsset asset = jt::read_gltf_asset(jt::test::animated_tube(dir.path()).path.string());
  return asset;
}

void candidate(benchmark::State& state, const jt::GltfAsset& asset) {
  const auto ladder = jt::codecs::animation_ladder(2.0);
  const auto& tolerance = ladder[std::size_t(state.range(0))];
  for (auto _ : state)
    benchmark::DoNotOptimize(
        jt::codecs::animation_candidate(asset, tolerance, jt::codecs::AnimationEncoding::Meshopt));
}

void BM_AnimatedTubeCandidate(benchmark::State& state) { candidate(state, tube()); }
BENCHMARK(BM_AnimatedTubeCandidate)->Arg(0)->Arg(7)->Unit(benchmark::kMillisecond);

void BM_BrainStemCandidate(benchmark::State& state) {
  const std::filesystem::path shared = jt::test::shared_dir();
  if (shared.empty() || !std::filesystem::exists(shared / "assets" / "BrainStem.glb")) {
    state.SkipWithError("../shared/assets/BrainStem.glb is absent");
    return;
  }
  static const jt::GltfAsset asset = jt::read_gltf_asset((shared / "assets" / "BrainStem.glb").string());
  candidate(state, asset);
}
BENCHMARK(BM_BrainStemCandidate)->Arg(0)->Arg(7)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
