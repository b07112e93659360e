// MSDM2 speed on lionstatue vs its Draco qp11 version (../shared): cold (both meshes prepared per
// call, as a one-off `jodtune metric` run does) and against a reference prepared once (the tuner).
#include <benchmark/benchmark.h>

#include "core/mesh_io.h"
#include "metric/msdm2.h"
#include "support/test_support.h"

namespace {

struct Pair {
  jt::Mesh reference, test;
  bool ok = false;
};

const Pair& lion_pair() {
  static const Pair pair = [] {
    Pair p;
    const auto shared = jt::test::shared_dir();
    if (shared.empty()) return p;
    p.reference = jt::load_mesh((shared / "meshes" / "lionstatue.obj").string()).mesh;
    p.test = jt::load_mesh((shared / "reference" / "distorted" / "lionstatue.draco_qp11.obj").string()).mesh;
    p.ok = true;
    return p;
  }();
  return pair;
}

void BM_Msdm2LionQp11Cold(benchmark::State& state) {
  const Pair& p = lion_pair();
  if (!p.ok) return state.SkipWithError("../shared is absent");
  for (auto _ : state) benchmark::DoNotOptimize(jt::metric::msdm2(p.reference, p.test).symmetric);
}
BENCHMARK(BM_Msdm2LionQp11Cold)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Msdm2LionQp11PreparedReference(benchmark::State& state) {
  const Pair& p = lion_pair();
  if (!p.ok) return state.SkipWithError("../shared is absent");
  const jt::metric::Msdm2Reference ref(p.reference);
  for (auto _ : state) benchmark::DoNotOptimize(jt::metric::msdm2(ref, p.test).symmetric);
}
BENCHMARK(BM_Msdm2LionQp11PreparedReference)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Msdm2PrepareLionReference(benchmark::State& state) {
  const Pair& p = lion_pair();
  if (!p.ok) return state.SkipWithError("../shared is absent");
  for (auto _ : state)
    benchmark::DoNotOptimize(jt::metric::Msdm2Reference(p.reference).prepared().largest_side);
}
BENCHMARK(BM_Msdm2PrepareLionReference)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
