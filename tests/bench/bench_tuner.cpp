// `tune` on nefertiti.obj (100K triangles), default grid: at defaults (the rendered JOD decides,
// smart search) against the geometric metrics alone (msdm2,fmpd, the default before the rendered
// JOD: the rendered default may take at most 3x its time), and the geometric metrics with
// exhaustive search and with the appearance metric (Phong) on top, which shows what --shading
// costs. Loading is outside the timing.
#include <benchmark/benchmark.h>

#include <memory>
#include <optional>

#include "core/mesh_io.h"
#include "support/test_support.h"
#include "tuner/tune.h"

namespace {

const jt::Mesh* nefertiti() { return jt::test::shared_mesh("nefertiti.obj"); }

void run(benchmark::State& state, jt::tuner::SearchMode mode, jt::tuner::MetricChoice metric,
         std::optional<jt::metric::Shading> shading = std::nullopt) {
  const jt::Mesh* mesh = nefertiti();
  if (!mesh) {
    state.SkipWithError("../shared is absent: nefertiti.obj not available");
    return;
  }
  jt::tuner::TuneOptions options;
  options.search.mode = mode;
  options.grid.metric = metric;
  options.grid.shading = shading;
  std::size_t scored = 0, bytes = 0;
  double jod = 0.0;
  for (auto _ : state) {
    const jt::tuner::TuneRun run = jt::tuner::tune(*mesh, options);
    scored = run.result.candidates.size();
    if (run.result.chosen) {
      bytes = run.result.candidates[*run.result.chosen].bytes;
      jod = run.result.candidates[*run.result.chosen].judgement.jod;
    }
    state.counters["levels_s"] = run.result.timings.levels;
    state.counters["encode_s"] = run.result.timings.encode;
    state.counters["scoring_s"] = run.result.timings.scoring;
  }
  state.counters["scored"] = double(scored);
  state.counters["chosen_bytes"] = double(bytes);
  state.counters["chosen_jod"] = jod;
}

using jt::tuner::MetricChoice;
using jt::tuner::SearchMode;
void BM_TuneNefertitiDefault(benchmark::State& state) {
  run(state, SearchMode::Smart, jt::tuner::kDefaultMetric);
}
void BM_TuneNefertitiSmart(benchmark::State& state) { run(state, SearchMode::Smart, MetricChoice::Both); }
void BM_TuneNefertitiExhaustive(benchmark::State& state) {
  run(state, SearchMode::Exhaustive, MetricChoice::Both);
}
void BM_TuneNefertitiSmartPhong(benchmark::State& state) {
  run(state, SearchMode::Smart, MetricChoice::Both, jt::metric::Shading::Phong);
}

BENCHMARK(BM_TuneNefertitiDefault)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_TuneNefertitiSmart)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_TuneNefertitiExhaustive)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_TuneNefertitiSmartPhong)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
