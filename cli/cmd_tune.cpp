// `jodtune tune MESH`: the cheapest Draco/QEM candidate within a JOD budget.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "tuner/asset_report.h"
#include "tuner/report.h"
#include "tuner/tune.h"
#include "tuner/tune_cli.h"
#include "tuner/tune_input.h"
#include "tuner/tune_output.h"

namespace {

struct TuneArgs {
  std::string mesh, out, report, csv;
  jt::tuner::SearchCli search;
  bool best_effort = false, quiet = false, json = false;
  jt::tuner::ViewingCli viewing;
  jt::tuner::GridCli grid;
  jt::tuner::AppearanceCli appearance;
  jt::tuner::RenderedCli rendered;
};

int run_tune(const TuneArgs& a) {
  using namespace jt::tuner;
  // Every output is checked before the search, which can take seconds to minutes.
  for (const std::string* path : {&a.out, &a.report, &a.csv})
    if (!path->empty()) jt::check_output_path(*path);
  const TuneInput input = load_tune_input(a.mesh);
  const jt::LoadedMesh& loaded = input.loaded;
  if (!a.out.empty()) check_output_kind(input, a.out);
  TuneOptions options;
  options.grid = a.grid.options(a.viewing.model(), true);
  options.grid.params = a.rendered.params_file();
  options.rendered = a.rendered.options();
  options.check_rendered = a.rendered.check_rendered();
  options.grid.shading = a.appearance.shading_choice();
  options.viewing = a.viewing.spec();
  options.search = a.search.options();
  options.search.appearance_threshold = a.appearance.threshold;
  options.progress = terminal_progress("tune", a.quiet);

  const TuneRun run = tune(loaded.mesh, options, input.source(options.grid.attributes, options.grid.encode));
  if (options.progress) std::fprintf(stderr, "\n");
  const TuneResult& r = run.result;
  const InputFacts facts = input_facts(a.mesh, loaded);
  const bool ship = r.within_budget || a.best_effort;
  const TuneOutput output = finish_tune(input, a.mesh, options, run, a.out, ship);
  const nlohmann::json& report = output.report;
  const std::optional<AssetOutcome>& asset = output.asset;

  if (!a.report.empty()) jt::write_file_atomically(a.report, report.dump(2) + "\n");
  if (!a.csv.empty()) jt::write_file_atomically(a.csv, candidates_csv(r.candidates));

  if (a.json)
    std::cout << report.dump() << "\n";
  else if (!a.quiet)
    std::cout << tune_summary(facts, options, r) << (asset ? asset_summary(*asset) : std::string());

  if (!r.within_budget) {
    std::cerr << "jodtune tune: " << a.mesh << ": no candidate is within JOD -" << a.search.threshold
              << (a.appearance.threshold ? " and appearance <= " + std::to_string(*a.appearance.threshold)
                                         : "")
              << " at this viewing geometry"
              << (a.best_effort ? " (best effort: reporting the best JOD found)"
                                : " (use --best-effort to take the best one anyway)")
              << "\n";
    return a.best_effort ? 0 : 2;
  }
  return 0;
}

jt::cli::RegisterCommand reg{
    "tune", "choose the cheapest Draco qp / QEM level whose predicted JOD is within budget",
    [](CLI::App& app) {
      auto a = std::make_shared<TuneArgs>();
      app.add_option("mesh", a->mesh, "input mesh")->required();
      a->search.add(app);
      a->grid.add(app);
      a->viewing.add(app);
      a->appearance.add(app, "accept only appearance error <= X as well as the JOD budget");
      a->rendered.add(app);
      app.add_flag("--best-effort", a->best_effort,
                   "when nothing is within budget, take the best JOD and exit 0");
      app.add_option("--out", a->out,
                     "write the chosen candidate (.glb or .drc; a glTF input is written whole as .glb, or as "
                     ".gltf + .bin + images)");
      app.add_option("--report", a->report, "write the full JSON report");
      app.add_option("--csv", a->csv, "write the scored candidates as CSV");
      app.add_flag("--quiet", a->quiet, "no progress line, no summary");
      app.add_flag("--json", a->json, "print the report as one JSON object on stdout");
      return [a]() { return run_tune(*a); };
    }};

}  // namespace
