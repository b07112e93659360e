// Reader speed on generated files: OBJ text parsing (the 100 MB-in-seconds target) and binary PLY.
#include <benchmark/benchmark.h>

#include <charconv>

#include "core/mesh_io.h"
#include "core/mesh_readers.h"
#include "core/mesh_writers.h"
#include "core/primitives.h"
#include "core/topology.h"
#include "support/test_support.h"

namespace {

// An n×n grid with jittered heights written as OBJ text, about 60 bytes per vertex.
std::string grid_obj(int n) {
  const jt::Mesh m = jt::make_grid_plane(n, 1.0);
  std::string s;
  s.reserve(m.num_vertices() * 40 + m.num_faces() * 24);
  char buf[32];
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    s += "v ";
    for (int k = 0; k < 3; ++k) {
      const double x = k == 2 ? 0.001 * double((v * 2654435761u) % 1000) : m.positions[v][k];
      s.append(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
      s += k < 2 ? ' ' : '\n';
    }
  }
  for (const jt::Tri& t : m.faces) {
    s += 'f';
    for (auto i : t) s += ' ', s.append(buf, std::to_chars(buf, buf + sizeof buf, i + 1).ptr);
    s += '\n';
  }
  return s;
}

void BM_ParseObj(benchmark::State& state) {
  const std::string text = grid_obj(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    jt::CleanReport report;
    jt::Mesh m = jt::read_obj(text, "bench.obj", report);
    jt::clean_mesh(m, "bench.obj", report);
    benchmark::DoNotOptimize(m.faces.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
  state.counters["MB"] = double(text.size()) / 1e6;
}
BENCHMARK(BM_ParseObj)->Arg(256)->Arg(1200)->Unit(benchmark::kMillisecond);

void BM_LoadBinaryPly(benchmark::State& state) {
  jt::test::TempDir dir;
  const std::string path = dir.file("m.ply").string();
  jt::save_ply(jt::make_grid_plane(static_cast<int>(state.range(0)), 1.0), path);
  for (auto _ : state) benchmark::DoNotOptimize(jt::load_mesh(path).mesh.faces.data());
}
BENCHMARK(BM_LoadBinaryPly)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_TopologyFacts(benchmark::State& state) {
  const jt::Mesh m = jt::make_grid_plane(static_cast<int>(state.range(0)), 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(jt::topology_facts(m).edges);
}
BENCHMARK(BM_TopologyFacts)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
