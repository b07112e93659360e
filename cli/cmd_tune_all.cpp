// `jodtune tune-all DIR --out-dir OUT`: tune every mesh under DIR, resumably.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "core/file_bytes.h"
#include "tuner/batch.h"
#include "tuner/tune_cli.h"

namespace {

struct TuneAllArgs {
  std::string dir, out_dir;
  unsigned jobs = 1;
  jt::tuner::SearchCli search;
  bool quiet = false, reports_only = false, best_effort = false;
  jt::tuner::ViewingCli viewing;
  jt::tuner::GridCli grid;
  jt::tuner::AppearanceCli appearance;
};

int run_tune_all(const TuneAllArgs& a) {
  using namespace jt::tuner;
  jt::check_output_dir(a.out_dir);
  BatchOptions o;
  o.tune.grid = a.grid.options(a.viewing.model());
  o.tune.grid.shading = a.appearance.shading_choice();
  o.tune.viewing = a.viewing.spec();
  o.tune.search = a.search.options();
  o.tune.search.appearance_threshold = a.appearance.threshold;
  o.out_dir = a.out_dir;
  o.jobs = a.jobs;
  o.write_files = !a.reports_only;
  o.best_effort = a.best_effort;
  std::size_t failed = 0, done = 0;
  const std::size_t total = find_meshes(a.dir, a.out_dir).size();
  const auto start = std::chrono::steady_clock::now();
  const auto entries = tune_all(a.dir, o, [&](const BatchEntry& e) {
    ++done;
    if (e.status == "failed") {
      ++failed;
      std::cerr << "jodtune tune-all: " << e.error << "\n";
    } else if (!a.quiet) {
      // Time left: the pace so far (wall time per finished mesh, all jobs together) times what is left.
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double left = done ? elapsed / double(done) * double(total > done ? total - done : 0) : 0.0;
      std::printf("%-8s %s (%.1f s)  [%zu/%zu, about %.0f s left]\n", e.status.c_str(), e.mesh.c_str(),
                  e.seconds, done, total, left);
      std::fflush(stdout);
    }
  });
  if (!a.quiet)
    std::printf("%zu meshes, %zu failed; summary: %s/summary.csv\n", entries.size(), failed,
                a.out_dir.c_str());
  return failed ? 1 : 0;
}

jt::cli::RegisterCommand reg{
    "tune-all", "tune every mesh in a folder (recursively): one report each plus summary.csv",
    [](CLI::App& app) {
      auto a = std::make_shared<TuneAllArgs>();
      app.add_option("dir", a->dir, "folder of meshes")->required();
      app.add_option("--out-dir", a->out_dir,
                     "where the tuned files (the input tree mirrored), reports and summary.csv go")
          ->required();
      app.add_flag("--reports-only", a->reports_only,
                   "write the reports and summary.csv, not the tuned files");
      app.add_flag("--best-effort", a->best_effort,
                   "when nothing is within budget, write the best JOD's candidate anyway");
      app.add_option("--jobs", a->jobs, "meshes tuned at once")->capture_default_str();
      a->search.add(app);
      a->grid.add(app);
      a->viewing.add(app);
      a->appearance.add(app, "accept only appearance error <= X as well as the JOD budget");
      app.add_flag("--quiet", a->quiet, "only errors");
      return [a]() { return run_tune_all(*a); };
    }};

}  // namespace
