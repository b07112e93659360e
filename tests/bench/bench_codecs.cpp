// Draco qp sweep (6-16, parallel) and single encodes on nefertiti.obj (100K triangles); skipped
// without ../shared.
#include <benchmark/benchmark.h>

#include "codecs/draco_codec.h"
#include "core/mesh_io.h"
#include "support/test_support.h"

namespace {

const jt::Mesh* nefertiti() { return jt::test::shared_mesh("nefertiti.obj"); }

void BM_SweepQp6To16(benchmark::State& state) {
  const jt::Mesh* mesh = nefertiti();
  if (!mesh) return state.SkipWithError("../shared/meshes/nefertiti.obj is absent");
  for (auto _ : state) benchmark::DoNotOptimize(jt::codecs::sweep(*mesh).data());
  state.counters["candidates"] = double(jt::codecs::default_qps().size());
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
