// FMPD's own cost, loading excluded: igea.ply (134K vertices) against a noisy copy, generated here.
// Skips when ../shared is absent. Run: build/tests/bench/bench_fmpd --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include "core/mesh_io.h"
#include "metric/fmpd/fmpd.h"
#include "support/test_support.h"

namespace {

struct Pair {
  jt::Mesh ref, test;
};

// The mesh and a copy with ±0.2% (of the bounding box's largest side) uniform noise on every
// coordinate, the reference CSV's noise_0.2 distortion. Loaded once per mesh name; on failure the
// benchmark is skipped with the reason.
const Pair* pair_or_skip(benchmark::State& state, const std::string& name) {
  static std::map<std::string, std::optional<Pair>> cache;
  static std::map<std::string, std::string> failures;
  auto [it, fresh] = cache.try_emplace(name);
  if (fresh) {
    try {
      const auto dir = jt::test::shared_dir();
      if (dir.empty()) throw std::runtime_error("../shared is absent");
      Pair p;
      p.ref = jt::load_mesh((dir / "meshes" / name).string()).mesh;
      p.test = p.ref;
      const double amplitude = 0.002 * p.ref.bbox().largest_side();
      std::mt19937 rng(2012);
      std::uniform_real_distribution<double> u(-amplitude, amplitude);
      for (jt::Vec3& v : p.test.positions) v += jt::Vec3(u(rng), u(rng), u(rng));
      it->second = std::move(p);
    } catch (const std::exception& e) {
      failures[name] = e.what();
    }
  }
  if (!it->second) {
    state.SkipWithError(failures[name].c_str());
    return nullptr;
  }
  state.counters["vertices"] = double(it->second->ref.positions.size());
  return &*it->second;
}

// Both meshes from scratch: what `jodtune metric --metric fmpd` spends after loading.
void BM_FmpdPair(benchmark::State& state, const std::string& name) {
  const Pair* pair = pair_or_skip(state, name);
  if (!pair) return;
  for (auto _ : state) benchmark::DoNotOptimize(jt::metric::fmpd(pair->ref, pair->test).value);
}

// One candidate against a cached reference: what the tuner spends per candidate.
void BM_FmpdCachedReference(benchmark::State& state, const std::string& name) {
  const Pair* pair = pair_or_skip(state, name);
  if (!pair) return;
  const jt::metric::FmpdReference ref(pair->ref);
  for (auto _ : state) benchmark::DoNotOptimize(jt::metric::fmpd(ref, pair->test).value);
}

// The one-off reference-side cost.
void BM_FmpdReferenceBuild(benchmark::State& state, const std::string& name) {
  const Pair* pair = pair_or_skip(state, name);
  if (!pair) return;
  for (auto _ : state)
    benchmark::DoNotOptimize(jt::metric::FmpdReference(pair->ref).roughness().mean_roughness);
}

// A candidate with its local map, the AABB tree already built.
void BM_FmpdWithMap(benchmark::State& state, const std::string& name) {
  const Pair* pair = pair_or_skip(state, name);
  if (!pair) return;
  const jt::metric::FmpdReference ref(pair->ref);
  ref.projector();
  for (auto _ : state) benchmark::DoNotOptimize(jt::metric::fmpd(ref, pair->test, true).test_map.data());
}

}  // namespace

BENCHMARK_CAPTURE(BM_FmpdPair, igea, std::string("igea.ply"))->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_FmpdCachedReference, igea, std::string("igea.ply"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_FmpdReferenceBuild, igea, std::string("igea.ply"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_FmpdWithMap, igea, std::string("igea.ply"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_FmpdPair, nefertiti, std::string("nefertiti.obj"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
