// Tunes one mesh through the library: the cheapest Draco/QEM candidate within 1 JOD at the study's
// close view, printed with its savings against Draco's default qp 11.
// Usage: tune_one_mesh MESH [THRESHOLD]
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "core/mesh_io.h"
#include "tuner/tune.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MESH [THRESHOLD]\n", argv[0]);
    return 2;
  }
  try {
    const jt::LoadedMesh loaded = jt::load_mesh(argv[1]);
    jt::tuner::TuneOptions options;  // default grid, smart search, θ = 18°
    if (argc > 2) options.search.threshold = std::atof(argv[2]);
    const jt::tuner::TuneRun run = jt::tuner::tune(loaded.mesh, options);
    const jt::tuner::TuneResult& r = run.result;
    if (!r.within_budget) {
      std::printf("no candidate within %.2f JOD\n", options.search.threshold);
      return 1;
    }
    const jt::tuner::CandidateRecord& c = r.candidates[*r.chosen];
    std::printf("chosen: ratio %g, qp %d, %zu bytes, JOD %.3f (%zu of %zu candidates scored)\n", c.ratio,
                c.qp, c.bytes, c.judgement.jod, r.candidates.size(), r.grid_size);
    for (const auto& b : r.baselines)
      std::printf("  %-24s %9zu bytes, JOD %.3f, saved %lld bytes (%.1f%%)\n", b.name.c_str(), b.bytes, b.jod,
                  b.saved_bytes, 100.0 * b.saved_fraction);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
  return 0;
}
