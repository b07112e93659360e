// `jodtune tune MESH`: the cheapest Draco/QEM candidate within a JOD budget.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "cli/json_commands.h"
#include "cli/tune_cli.h"
#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "tuner/animation_report.h"
#include "tuner/asset_report.h"
#include "tuner/html_report.h"
#include "tuner/report.h"
#include "tuner/tune.h"
#include "tuner/tune_input.h"
#include "tuner/tune_output.h"

namespace {

struct TuneArgs {
  std::string mesh, out, report, csv, html;
  bool best_effort = false, quiet = false, json = false;
  jt::cli::TuneRunCli run;
  jt::cli::InputCli input;
};

struct TuneOutcome {
  nlohmann::json report;
  std::string summary;  // what `tune` prints without --json
  bool within_budget = false;
};

// The tuning itself and the files it leaves (--out, --report, --csv, --html), for the command and for the
// Python module alike.
TuneOutcome tune_and_write(const TuneArgs& a, bool show_progress) {
  using namespace jt::cli;  // and, through it, jt::tuner
  // Every output is checked before the search, which can take seconds to minutes.
  for (const std::string* path : {&a.out, &a.report, &a.csv, &a.html})
    if (!path->empty()) jt::check_output_path(*path);
  if (!a.html.empty()) check_html_tools();  // fail before the work when three.js is missing
  const TuneInput input = load_tune_input(a.mesh, a.input.uris());
  InputCli::print_warnings(input);
  const jt::LoadedMesh& loaded = input.loaded;
  if (!a.out.empty()) check_output_kind(input, a.out);
  TuneOptions options = a.run.options();
  options.progress = terminal_progress("tune", a.quiet || !show_progress);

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
  if (!a.html.empty()) jt::write_file_atomically(a.html, tune_html(input, a.mesh, run, output));
  std::string summary = tune_summary(facts, options, r) + (asset ? asset_summary(*asset) : std::string());
  if (const auto* source = dynamic_cast<const AssetSource*>(&run.grid->source()))
    summary += animation_summary(animation_result(r, source->asset(), options));
  return {report, summary, r.within_budget};
}

int run_tune(const TuneArgs& a) {
  const TuneOutcome outcome = tune_and_write(a, true);
  if (a.json)
    std::cout << outcome.report.dump() << "\n";
  else if (!a.quiet)
    std::cout << outcome.summary;

  if (!outcome.within_budget) {
    std::cerr << "jodtune tune: " << a.mesh << ": no candidate is within JOD -" << a.run.search.threshold
              << (a.run.appearance.threshold
                      ? " and appearance <= " + std::to_string(*a.run.appearance.threshold)
                      : "")
              << " at this viewing geometry"
              << (a.best_effort ? " (best effort: reporting the best JOD found)"
                                : " (use --best-effort to take the best one anyway)")
              << "\n";
    return a.best_effort ? 0 : 2;
  }
  return 0;
}

void add_tune_options(CLI::App& app, TuneArgs* a) {
  app.add_option("mesh", a->mesh, "input mesh")->required();
  a->input.add(app);
  a->run.add(app);
  app.add_flag("--best-effort", a->best_effort,
               "when nothing is within budget, take the best JOD and exit 0");
  app.add_option("--out", a->out,
                 "write the chosen candidate (.glb or .drc; a glTF input is written whole as .glb, or as "
                 ".gltf + .bin + images)");
  app.add_option("--report", a->report, "write the full JSON report");
  app.add_option("--csv", a->csv, "write the scored candidates as CSV");
  app.add_option("--html", a->html,
                 "write a self-contained HTML report: viewers, rate-distortion chart, candidates");
  app.add_flag("--quiet", a->quiet, "no progress line, no summary");
  app.add_flag("--json", a->json, "print the report as one JSON object on stdout");
}

jt::cli::RegisterCommand reg{"tune",
                             "choose the cheapest Draco qp / QEM level whose predicted JOD is within budget",
                             [](CLI::App& app) {
                               auto a = std::make_shared<TuneArgs>();
                               add_tune_options(app, a.get());
                               return [a]() { return run_tune(*a); };
                             }};

// Not within budget is no error here: the report says so (chosen.within_budget), as tune-all's do.
jt::cli::RegisterJsonCommand json_reg{"tune", [](CLI::App& app) {
                                        auto a = std::make_shared<TuneArgs>();
                                        add_tune_options(app, a.get());
                                        return [a]() { return tune_and_write(*a, false).report; };
                                      }};

}  // namespace
