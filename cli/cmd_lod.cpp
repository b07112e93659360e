// `jodtune lod MESH`: levels of detail and the distances at which each may be swapped in.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "cli/json_commands.h"
#include "cli/tune_cli.h"
#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "tuner/candidate_grid.h"
#include "tuner/html_report.h"
#include "tuner/lod_table.h"
#include "tuner/tune_input.h"

namespace {

struct LodArgs {
  std::string mesh, out_dir, report, html;
  std::string ratios = jt::tuner::format_ratio_list(jt::tuner::LodTableOptions{}.ratios);
  std::string qp;  // empty: uncompressed levels; N; or "auto"
  std::string auto_qps = jt::tuner::format_qp_list(jt::tuner::LodTableOptions{}.auto_qps);
  std::string criterion = jt::tuner::to_string(jt::tuner::LodTableOptions{}.criterion);
  std::string metric = jt::tuner::to_string(jt::tuner::LodTableOptions{}.metric);
  double threshold = jt::tuner::LodTableOptions{}.threshold;
  std::string images = "auto";
  bool json = false, quiet = false;
  jt::cli::ViewingCli viewing;
  jt::cli::AppearanceCli appearance;
  jt::cli::RenderViewsCli rendered;
  jt::cli::InputCli input;
  jt::cli::CodecCli codec;
};

struct LodOutcome {
  jt::tuner::LodTable table;
  jt::tuner::LodTableOptions options;
  nlohmann::json json;
};

// The table and the files it leaves (--out-dir, --report, --html), for the command and the Python module.
LodOutcome build_and_write(const LodArgs& a) {
  using namespace jt::cli;  // and, through it, jt::tuner
  if (!a.report.empty()) jt::check_output_path(a.report);
  if (!a.html.empty()) {
    jt::check_output_path(a.html);
    check_html_tools();  // fail before the work when three.js is missing
  }
  if (!a.out_dir.empty()) jt::check_output_dir(a.out_dir);
  const TuneInput input = load_tune_input(a.mesh, a.input.uris());
  InputCli::print_warnings(input);
  const jt::LoadedMesh& loaded = input.loaded;
  LodTableOptions o;
  o.ratios = parse_ratio_list(a.ratios);
  if (a.qp == "auto") {
    o.qp_auto = true;
    o.auto_qps = parse_qp_list(a.auto_qps);
  } else if (!a.qp.empty()) {
    o.qp = parse_qp_list(a.qp).front();
    if (parse_qp_list(a.qp).size() != 1)
      throw std::runtime_error("--qp takes one value or 'auto', got '" + a.qp + "'");
  }
  o.criterion = parse_swap_criterion(a.criterion);
  o.metric = parse_metric_choice(a.metric);
  o.rendered = a.rendered.options();
  o.shading = a.appearance.shading_choice();
  o.appearance_threshold = a.appearance.threshold;
  o.threshold = a.threshold;
  o.viewing = a.viewing.spec();
  o.distance_model = a.viewing.model();
  o.size_images = a.images == "auto";
  o.encode.codec = a.codec.choice();

  LodTable table = build_lod_table(loaded.mesh, o, input.source({}, o.encode));
  nlohmann::json j = a.out_dir.empty() ? lod_json(table, o) : write_lod_dir(table, o, a.out_dir);
  j["input"] = {
      {"path", a.mesh}, {"vertices", loaded.mesh.num_vertices()}, {"faces", loaded.mesh.num_faces()}};
  if (!a.report.empty()) jt::write_file_atomically(a.report, j.dump(2) + "\n");
  if (!a.html.empty()) jt::write_file_atomically(a.html, lod_html(table, j));
  return {std::move(table), o, std::move(j)};
}

int run_lod(const LodArgs& a) {
  using namespace jt::cli;  // and, through it, jt::tuner
  const LodOutcome outcome = build_and_write(a);
  const LodTable& table = outcome.table;
  const LodTableOptions& o = outcome.options;
  const nlohmann::json& j = outcome.json;
  if (a.json) {
    std::cout << j.dump() << "\n";
    return 0;
  }
  if (a.quiet) return 0;
  std::printf(
      "%s: %zu triangles, me = %.4g, camera fov %.1f deg, display %s (%.1f deg); %s criterion, "
      "delta = %.2f JOD\n",
      a.mesh.c_str(), j["input"]["faces"].get<std::size_t>(), table.me, o.viewing.fov_deg,
      o.viewing.display.c_str(), o.viewing.display_fov_deg(), to_string(o.criterion).c_str(), o.threshold);
  std::printf(
      "%5s %8s %9s %4s %10s %12s %10s %10s %10s %8s%s\n", "level", "ratio", "faces", "qp", "bytes",
      "swap_dist", "screen", "unity_h", "unreal_ss", "jod",
      o.shading ? ("  appearance (" + std::string(jt::metric::shading_name(*o.shading)) + ")").c_str() : "");
  for (const LodRow& r : table.levels) {
    std::string app;
    if (o.shading) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "  %10.4g", r.metrics.appearance);
      app = buf;
      if (o.appearance_threshold && !appearance_within(r.metrics.appearance, o.appearance_threshold))
        app += " (over threshold)";
    }
    std::printf("%5zu %8.4g %9zu %4s %10zu %12.5g %10s %10.4f %10.4f %8s%s\n", r.level, r.ratio, r.faces,
                r.qp ? std::to_string(r.qp).c_str() : "-", r.bytes, r.swap_distance,
                r.screen_fraction ? std::to_string(*r.screen_fraction).c_str() : "-",
                r.unity_transition_height, r.unreal_screen_size,
                r.jod_at_swap ? std::to_string(*r.jod_at_swap).substr(0, 7).c_str() : "-", app.c_str());
  }
  if (!a.out_dir.empty())
    std::printf("wrote %zu levels and lod.json to %s\n", table.levels.size(), a.out_dir.c_str());
  return 0;
}

void add_lod_options(CLI::App& app, LodArgs* a) {
  app.add_option("mesh", a->mesh, "input mesh")->required();
  a->input.add(app);
  app.add_option("--ratios", a->ratios, "levels as fractions of the triangles")->capture_default_str();
  app.add_option("--qp", a->qp,
                 "Draco-encode every level at N bits, or 'auto': per level the cheapest qp "
                 "within budget at its swap distance (default: uncompressed)");
  app.add_option("--auto-qp", a->auto_qps, "qps --qp auto chooses from")->capture_default_str();
  a->codec.add(app);
  app.add_option("--criterion", a->criterion,
                 "cumulative: JOD(L0->Li) >= -i*delta; step: JOD(L(i-1)->Li) >= -delta")
      ->check(CLI::IsMember({"cumulative", "step"}))
      ->capture_default_str();
  app.add_option("--threshold", a->threshold, "delta, JOD per swap")->capture_default_str();
  app.add_option("--metric", a->metric,
                 "cvvdp: each swap distance is searched for with the level rendered at that distance's "
                 "screen size (ColorVideoVDP, worst view); msdm2, fmpd or msdm2,fmpd: the Geo-metric "
                 "model's inverse")
      ->capture_default_str();
  app.add_option("--images", a->images,
                 "glTF assets: auto (each level from 1 on gets its images resized to the texels read at its "
                 "swap distance, judged on the render there) or keep (every image as read)")
      ->check(CLI::IsMember({"auto", "keep"}))
      ->capture_default_str();
  a->rendered.add(app);
  a->appearance.add(app,
                    "under --qp auto a qp must keep the level's appearance error <= X; otherwise "
                    "levels are only flagged");
  a->viewing.add(app);
  app.add_option("--out-dir", a->out_dir, "write level_<i>.glb files and lod.json here");
  app.add_option("--report", a->report, "write the table as JSON");
  app.add_option("--html", a->html,
                 "write a self-contained HTML report: the levels swapped by a distance slider, the table");
  app.add_flag("--json", a->json, "print the table as one JSON object on stdout");
  app.add_flag("--quiet", a->quiet, "print nothing (errors still go to stderr)");
}

jt::cli::RegisterCommand reg{
    "lod", "build QEM levels of detail with perceptual swap distances (Unity/Unreal terms too)",
    [](CLI::App& app) {
      auto a = std::make_shared<LodArgs>();
      add_lod_options(app, a.get());
      return [a]() { return run_lod(*a); };
    }};

jt::cli::RegisterJsonCommand json_reg{"lod", [](CLI::App& app) {
                                        auto a = std::make_shared<LodArgs>();
                                        add_lod_options(app, a.get());
                                        return [a]() { return build_and_write(*a).json; };
                                      }};

}  // namespace
