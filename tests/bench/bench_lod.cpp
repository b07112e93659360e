// QEM chain and single simplification on nefertiti.obj (100K triangles); skipped without ../shared.
#include <benchmark/benchmark.h>

#include "core/mesh_io.h"
#include "lod/simplify.h"
#include "support/test_support.h"

namespace {

const jt::Mesh* nefertiti() { return jt::test::shared_mesh("nefertiti.obj"); }

void BM_ChainSixLevels(benchmark::State& state) {
  const jt::Mesh* mesh = nefertiti();
  if (!mesh) return state.SkipWithError("../shared/meshes/nefertiti.obj is absent");
  std::size_t last = 0;
  for (auto _ : state) {
    const auto chain = jt::lod::simplify_chain(*mesh);
    last = chain.back().faces;
    benchmark::DoNotOptimize(chain.data());
  }
  state.counters["input_faces"] = double(mesh->num_faces());
  state.counters["last_level_faces"] = double(last);
}
BENCHMARK(BM_ChainSixLevels)->Unit(benchmark::kMillisecond);

void BM_SimplifyQuarter(benchmark::State& state) {
  const jt::Mesh* mesh = nefertiti();
  if (!mesh) return state.SkipWithError("../shared/meshes/nefertiti.obj is absent");
  jt::lod::SimplifyOptions opt;
  opt.ratio = 0.25;
  for (auto _ : state) benchmark::DoNotOptimize(jt::lod::simplify(*mesh, opt).faces);
}
BENCHMARK(BM_SimplifyQuarter)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
