// Appearance metric speed on a ~100K-triangle mesh: nefertiti.obj (../shared) against a copy
// quantized on a 1024-cell grid, or a generated 100K-triangle torus when ../shared is absent. Cold
// (both sides prepared per call, as a one-off `jodtune metric` run) and with the reference prepared
// once (the tuner); flat and Phong; the Lebedev rule size as the argument.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/mesh_io.h"
#include "core/primitives.h"
#include "metric/appearance/appearance.h"
#include "support/test_support.h"

namespace {

struct Pair {
  jt::Mesh reference, test;
};

jt::Mesh quantized(const jt::Mesh& mesh, int cells) {
  const jt::BBox box = mesh.bbox();
  const double step = box.largest_side() / cells;
  jt::Mesh out = mesh;
  for (jt::Vec3& p : out.positions)
    for (int k = 0; k < 3; ++k) p[k] = box.min[k] + step * std::round((p[k] - box.min[k]) / step);
  return out;
}

const Pair& pair() {
  static const Pair p = [] {
    Pair out;
    const auto shared = jt::test::shared_dir();
    out.reference = shared.empty()
                        ? jt::make_torus(1.0, 0.35, 250, 200)
                        : jt::load_mesh((shared / "meshes" / "nefertiti.obj").string()).mesh.geometry_only();
    out.test = quantized(out.reference, 1024);
    return out;
  }();
  return p;
}

jt::metric::AppearanceOptions options(jt::metric::Shading s, int points) {
  jt::metric::AppearanceOptions o;
  o.shading = s;
  o.lebedev_points = points;
  return o;
}

void cold(benchmark::State& state, jt::metric::Shading s) {
  const Pair& p = pair();
  state.SetLabel(std::to_string(p.reference.num_faces()) + " triangles");
  for (auto _ : state)
    benchmark::DoNotOptimize(
        jt::metric::appearance_error(p.reference, p.test, options(s, static_cast<int>(state.range(0))))
            .symmetric);
}

void prepared(benchmark::State& state, jt::metric::Shading s) {
  const Pair& p = pair();
  const jt::metric::AppearanceReference ref(p.reference, options(s, static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(ref.compare(p.test).symmetric);
}

void BM_AppearanceFlatCold(benchmark::State& state) { cold(state, jt::metric::Shading::Flat); }
void BM_AppearancePhongCold(benchmark::State& state) { cold(state, jt::metric::Shading::Phong); }
void BM_AppearancePhongPreparedReference(benchmark::State& state) {
  prepared(state, jt::metric::Shading::Phong);
}
BENCHMARK(BM_AppearanceFlatCold)->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AppearancePhongCold)->Arg(26)->Arg(50)->Arg(110)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AppearancePhongPreparedReference)->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
