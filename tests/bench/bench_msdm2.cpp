// MSDM2 speed on lionstatue vs its Draco qp11 version (../shared): cold (both meshes prepared per
// call, as a one-off `jodtune metric` run does) and against a reference prepared once (the tuner).
#include <benchmark/benchmark.h>

#include "core/mesh_io.h"
#include "core/process_memory.h"
#include "metric/geometry/curvature_tensor.h"
#include "metric/msdm2/msdm2.h"
#include "support/test_support.h"

namespace {

// As the jodtune executable does: the calls after the first then measure what a tuner, which scores
// many candidates in one process, gets (the first call in a fresh process also pays for faulting its
// pages in).
const bool kHeapConfigured = (jt::configure_process_heap(), true);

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

// The pieces of a cold run, to see where its time goes.

void BM_Msdm2PieceMeshPrepare(benchmark::State& state) {
  const Pair& p = lion_pair();
  if (!p.ok) return state.SkipWithError("../shared is absent");
  for (auto _ : state) benchmark::DoNotOptimize(jt::metric::Msdm2Mesh(p.test).largest_side);
}
BENCHMARK(BM_Msdm2PieceMeshPrepare)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Msdm2PieceCurvatureSixRadii(benchmark::State& state) {
  const Pair& p = lion_pair();
  if (!p.ok) return state.SkipWithError("../shared is absent");
  const jt::metric::Msdm2Mesh m(p.test);
  const auto a = jt::metric::msdm2_radii(m.largest_side, 3).curvature;
  auto radii = a;
  for (double r : a) radii.push_back(r * 1.0001);
  for (auto _ : state)
    benchmark::DoNotOptimize(jt::metric::msdm2_curvature_fields(m.mesh, m.graph, m.face_normals, radii,
                                                                std::vector<double>(6, m.largest_side)));
}
BENCHMARK(BM_Msdm2PieceCurvatureSixRadii)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Msdm2PieceOneDirection(benchmark::State& state) {
  const Pair& p = lion_pair();
  if (!p.ok) return state.SkipWithError("../shared is absent");
  const jt::metric::Msdm2Mesh a(p.test), b(p.reference);
  const auto radii = jt::metric::msdm2_radii(a.largest_side, 3);
  std::vector<std::shared_ptr<const std::vector<double>>> ca, cb;
  for (auto& f : jt::metric::msdm2_curvature_fields(a.mesh, a.graph, a.face_normals, radii.curvature,
                                                    std::vector<double>(3, a.largest_side)))
    ca.push_back(std::make_shared<const std::vector<double>>(std::move(f)));
  for (auto& f : jt::metric::msdm2_curvature_fields(b.mesh, b.graph, b.face_normals, radii.curvature,
                                                    std::vector<double>(3, a.largest_side)))
    cb.push_back(std::make_shared<const std::vector<double>>(std::move(f)));
  for (auto _ : state) benchmark::DoNotOptimize(jt::metric::msdm2_direction(a, b, radii, ca, cb, nullptr));
}
BENCHMARK(BM_Msdm2PieceOneDirection)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
