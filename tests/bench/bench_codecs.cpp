// The tuner's Draco candidates of one level (qp 6-16, encoded in parallel as the candidate grid
// encodes them) and single encodes on nefertiti.obj (100K triangles); skipped without ../shared.
#include <benchmark/benchmark.h>
#include <tbb/parallel_for.h>

#include "codecs/draco_codec.h"
#include "core/mesh_io.h"
#include "support/test_support.h"
#include "tuner/defaults.h"

namespace {

const jt::Mesh* nefertiti() { return jt::test::shared_mesh("nefertiti.obj"); }

void BM_SweepQp6To16(benchmark::State& state) {
  const jt::Mesh* mesh = nefertiti();
  if (!mesh) return state.SkipWithError("../shared/meshes/nefertiti.obj is absent");
  const std::vector<int> qps = jt::tuner::default_qps();
  for (auto _ : state) {
    std::vector<jt::codecs::Encoded> out(qps.size());
    tbb::parallel_for(std::size_t(0), qps.size(), [&](std::size_t i) {
      jt::codecs::EncodeOptions o;
      o.qp = qps[i];
      out[i] = jt::codecs::encode(*mesh, o);
    });
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["candidates"] = double(qps.size());
}
BENCHMARK(BM_SweepQp6To16)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EncodeOne(benchmark::State& state) {
  const jt::Mesh* mesh = nefertiti();
  if (!mesh) return state.SkipWithError("../shared/meshes/nefertiti.obj is absent");
  jt::codecs::EncodeOptions o;
  o.qp = int(state.range(0));
  double encode = 0, decode = 0;
  std::size_t glb = 0;
  for (auto _ : state) {
    const auto e = jt::codecs::encode(*mesh, o);
    encode = e.encode_seconds;
    decode = e.decode_seconds;
    glb = e.glb_bytes;
  }
  state.counters["draco_encode_ms"] = 1000 * encode;
  state.counters["draco_decode_ms"] = 1000 * decode;
  state.counters["glb_bytes"] = double(glb);
}
BENCHMARK(BM_EncodeOne)->Arg(11)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
