// One level of detail built two ways on the same welded mesh: today's QEM decimation through the
// project's API (lod/simplify.h, OpenMesh's quadric decimater, Garland–Heckbert 1997) against
// meshoptimizer 0.18's meshopt_simplify (also quadric-based, edge collapses with an error bound; its
// target error is set to FLT_MAX so the index count decides). Each takes a jt::Mesh and gives a
// jt::Mesh, so the conversions meshopt needs (float positions, compaction of the vertices it leaves
// unused) are inside the timed loop. Outside it, once per case, each result is reported as counters:
// the triangles reached, the rendered JOD against the original (tuner/rendered_scorer.h at the
// tune's default viewing, 6 views, worst view; 0 = invisible) and the symmetric MSDM2 (Lavoué 2011).
// Measurement only: meshopt_simplify is not wired into the tuner. Skipped without ../shared.
#include <benchmark/benchmark.h>
#include <meshoptimizer.h>

#include <cfloat>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lod/simplify.h"
#include "metric/msdm2/msdm2.h"
#include "support/test_support.h"
#include "tuner/rendered_scorer.h"
#include "tuner/tune.h"
#include "tuner/viewing_spec.h"

namespace {

const std::vector<std::string> kMeshes = {"stanford-bunny.obj", "armadillo.obj", "lionstatue.obj"};
const std::vector<double> kRatios = {0.5, 0.25, 0.125};

// meshopt_simplify to round(ratio * faces) triangles, boundary locked as today's default does.
jt::Mesh meshopt_level(const jt::Mesh& mesh, double ratio) {
  std::vector<float> positions(mesh.positions.size() * 3);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    for (int c = 0; c < 3; ++c) positions[3 * v + c] = float(mesh.positions[v][c]);
  std::vector<unsigned int> indices(mesh.faces.size() * 3);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (int c = 0; c < 3; ++c) indices[3 * f + c] = mesh.faces[f][c];
  const std::size_t target_indices = 3 * jt::lod::target_face_count(mesh.num_faces(), ratio);
  std::vector<unsigned int> kept(indices.size());
  kept.resize(meshopt_simplify(kept.data(), indices.data(), indices.size(), positions.data(),
                               mesh.positions.size(), 3 * sizeof(float), target_indices, FLT_MAX,
                               meshopt_SimplifyLockBorder, nullptr));
  // Only the vertices the kept triangles use, in first-use order, at their original double positions.
  jt::Mesh out;
  std::vector<std::uint32_t> remap(mesh.positions.size(), UINT32_MAX);
  out.faces.resize(kept.size() / 3);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    std::uint32_t& r = remap[kept[i]];
    if (r == UINT32_MAX) {
      r = std::uint32_t(out.positions.size());
      out.positions.push_back(mesh.positions[kept[i]]);
    }
    out.faces[i / 3][i % 3] = r;
  }
  return out;
}

jt::Mesh today_level(const jt::Mesh& mesh, double ratio) {
  jt::lod::SimplifyOptions options;
  options.ratio = ratio;
  return jt::lod::simplify(mesh, options).mesh;
}

// The judges of one original, built once per mesh and shared by its cases.
struct Judges {
  std::unique_ptr<jt::tuner::RenderedScorer> rendered;
  std::unique_ptr<jt::metric::Msdm2Reference> msdm2;
};

const Judges& judges_of(const std::string& name, const jt::Mesh& mesh) {
  static std::map<std::string, Judges> built;
  Judges& j = built[name];
  if (!j.rendered) {
    const jt::tuner::TuneOptions defaults;
    j.rendered = std::make_unique<jt::tuner::RenderedScorer>(
        mesh, jt::tuner::rendered_at(defaults.rendered, defaults.viewing, jt::tuner::object_half_size(mesh)));
    j.msdm2 = std::make_unique<jt::metric::Msdm2Reference>(mesh);
  }
  return j;
}

using LevelMaker = jt::Mesh (*)(const jt::Mesh&, double);

void run_case(benchmark::State& state, const std::string& name, double ratio, LevelMaker make) {
  const jt::Mesh* mesh = jt::test::shared_mesh(name);
  if (!mesh) return state.SkipWithError(("../shared/meshes/" + name + " is absent").c_str());
  for (auto _ : state) benchmark::DoNotOptimize(make(*mesh, ratio).faces.data());
  const jt::Mesh level = make(*mesh, ratio);
  const Judges& j = judges_of(name, *mesh);
  state.counters["input_tris"] = double(mesh->num_faces());
  state.counters["target_tris"] = double(jt::lod::target_face_count(mesh->num_faces(), ratio));
  state.counters["tris"] = double(level.num_faces());
  state.counters["rendered_jod"] = j.rendered->score_mesh(level).jod;
  state.counters["msdm2"] = jt::metric::msdm2(*j.msdm2, level).symmetric;
}

void register_cases() {
  for (const std::string& name : kMeshes)
    for (double ratio : kRatios) {
      const std::string suffix =
          "/" + name.substr(0, name.find('.')) + "/" + std::to_string(ratio).substr(0, 5);
      for (const auto& [label, make] :
           {std::pair<const char*, LevelMaker>{"BM_TodayQem", today_level},
            std::pair<const char*, LevelMaker>{"BM_MeshoptSimplify", meshopt_level}})
        benchmark::RegisterBenchmark((label + suffix).c_str(), [name, ratio,
                                                                make = make](benchmark::State& s) {
          run_case(s, name, ratio, make);
        })->Unit(benchmark::kMillisecond);
    }
}

}  // namespace

int main(int argc, char** argv) {
  register_cases();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
