// `jodtune rd MESH`: rate–distortion data of the whole candidate grid, as CSV and SVG.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "cli/tune_cli.h"
#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "tuner/html_report.h"
#include "tuner/rd.h"
#include "tuner/tune_input.h"

namespace {

struct RdArgs {
  std::string mesh, csv, svg, html;
  std::string y = "jod";
  double threshold = jt::tuner::RdOptions{}.threshold;
  bool quiet = false;
  jt::cli::ViewingCli viewing;
  jt::cli::GridCli grid;
  jt::cli::AppearanceCli appearance;
  jt::cli::RenderViewsCli rendered;
};

int run_rd(const RdArgs& a) {
  using namespace jt::cli;  // and, through it, jt::tuner
  for (const std::string* path : {&a.csv, &a.svg, &a.html})
    if (!path->empty()) jt::check_output_path(*path);
  if (!a.html.empty()) check_html_tools();  // fail before the work when three.js is missing
  const TuneInput input = load_tune_input(a.mesh);
  const jt::LoadedMesh& loaded = input.loaded;
  RdOptions o;
  o.grid = a.grid.options(a.viewing.model());
  o.grid.shading = a.appearance.shading_choice();
  o.rendered = a.rendered.options();
  o.viewing = a.viewing.spec();
  o.threshold = a.threshold;
  o.appearance_threshold = a.appearance.threshold;
  if (a.y == "appearance" && !o.grid.shading)
    throw std::runtime_error("--y appearance needs --shading flat|phong");
  o.progress = terminal_progress("rd", a.quiet);
  const RdResult rd = rate_distortion(loaded.mesh, o, input.source(o.grid.attributes, o.grid.encode));
  if (o.progress) std::fprintf(stderr, "\n");
  const std::string csv = rd_csv(rd);
  if (!a.csv.empty()) jt::write_file_atomically(a.csv, csv);
  if (!a.svg.empty()) jt::write_file_atomically(a.svg, rd_svg(rd, a.y));
  if (!a.html.empty()) jt::write_file_atomically(a.html, rd_html(rd, a.threshold));
  // Without --csv the data goes to stdout, so `jodtune rd mesh > rd.csv` works.
  if (a.csv.empty()) std::cout << csv;
  return 0;
}

jt::cli::RegisterCommand reg{
    "rd", "rate-distortion data of every (QEM level, Draco qp) candidate, as CSV and SVG", [](CLI::App& app) {
      auto a = std::make_shared<RdArgs>();
      app.add_option("mesh", a->mesh, "input mesh")->required();
      a->grid.add(app);
      a->rendered.add(app);
      a->viewing.add(app);
      app.add_option("--threshold", a->threshold, "JOD budget for the within_budget column")
          ->capture_default_str();
      a->appearance.add(app, "appearance budget for the within_budget column");
      app.add_option("--csv", a->csv, "write the rows here (default: stdout)");
      app.add_option("--svg", a->svg, "write a plot: one curve per QEM level");
      app.add_option("--html", a->html, "write a self-contained HTML page: chart, table, CSV download");
      app.add_option("--y", a->y, "plotted quantity: jod, jod_msdm2, jod_fmpd, msdm2, fmpd or appearance")
          ->check(CLI::IsMember({"jod", "jod_msdm2", "jod_fmpd", "msdm2", "fmpd", "appearance"}))
          ->capture_default_str();
      app.add_flag("--quiet", a->quiet, "no progress line");
      return [a]() { return run_rd(*a); };
    }};

}  // namespace
