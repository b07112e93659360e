// jodtune simplify MESH --ratio R | --faces N --out FILE [--json]
// jodtune simplify MESH --chain [--ratios LIST] --out-dir DIR [--format glb|obj|ply|drc] [--json]
// QEM levels of detail: one level, or a chain of levels from one decimation pass (one file each).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli/command_registry.h"
#include "cli/tune_cli.h"
#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "core/seconds_since.h"
#include "lod/simplify.h"
#include "tuner/asset_candidates.h"
#include "tuner/tune_input.h"

namespace {

namespace fs = std::filesystem;

struct SimplifyArgs {
  std::string mesh, out, out_dir, format = "glb";
  double ratio = 0.0;
  std::size_t faces = 0;
  bool chain = false, json = false, unlock_boundary = false, unlock_seams = false;
  std::vector<double> ratios = jt::lod::kDefaultChainRatios;
  jt::cli::InputCli input;
};

int run_single(const SimplifyArgs& a, const jt::Mesh& mesh, jt::lod::SimplifyOptions opt) {
  if (a.out.empty()) throw std::runtime_error("--out FILE is required (or use --chain --out-dir DIR)");
  if ((a.ratio > 0.0) == (a.faces > 0))
    throw std::runtime_error("give exactly one of --ratio R and --faces N");
  opt.ratio = a.ratio > 0.0 ? a.ratio : 1.0;
  opt.target_faces = a.faces;
  const auto start = std::chrono::steady_clock::now();
  const jt::lod::SimplifyResult r = jt::lod::simplify(mesh, opt);
  const double seconds = jt::seconds_since(start);
  jt::save_mesh(r.mesh, a.out);
  nlohmann::json j;
  j["file"] = a.out;
  j["input_faces"] = mesh.num_faces();
  j["target_faces"] = a.faces > 0 ? std::min(a.faces, mesh.num_faces())
                                  : jt::lod::target_face_count(mesh.num_faces(), a.ratio);
  j["faces"] = r.faces;
  j["vertices"] = r.mesh.num_vertices();
  j["reached_target"] = r.reached_target;
  j["limit_reason"] = r.limit_reason;
  j["max_quadric_error"] = r.max_quadric_error;
  j["nonmanifold_faces"] = r.nonmanifold_faces;
  j["seconds"] = seconds;
  if (a.json) {
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::cout << a.out << ": " << r.faces << " faces (target " << j["target_faces"] << " of "
            << mesh.num_faces() << "), " << r.mesh.num_vertices() << " vertices, max quadric error "
            << r.max_quadric_error << ", " << seconds << " s\n";
  if (!r.reached_target) std::cout << "  target not reached: " << r.limit_reason << "\n";
  if (r.nonmanifold_faces > 0)
    std::cout << "  " << r.nonmanifold_faces << " non-manifold input faces kept in place (locked)\n";
  return 0;
}

// A glTF input: every tuned primitive simplified with its attributes, the rest of the asset as it was,
// geometry written uncompressed.
int run_asset(const SimplifyArgs& a, const jt::tuner::TuneInput& input, const jt::lod::SimplifyOptions& opt) {
  const std::size_t input_faces = input.loaded.mesh.num_faces();
  std::vector<double> ratios = a.ratios;
  std::vector<std::string> files;
  const std::string format = a.format == "glb" || a.format == "gltf" ? a.format : "";
  if (a.chain) {
    if (a.out_dir.empty()) throw std::runtime_error("--chain needs --out-dir DIR");
    if (format.empty())
      throw std::runtime_error("a glTF input's levels are written as glb or gltf (--format)");
    fs::create_directories(a.out_dir);
  } else {
    if (a.out.empty()) throw std::runtime_error("--out FILE is required (or use --chain --out-dir DIR)");
    if ((a.ratio > 0.0) == (a.faces > 0))
      throw std::runtime_error("give exactly one of --ratio R and --faces N");
    jt::tuner::check_output_kind(input, a.out);
    ratios = {a.ratio > 0.0 ? a.ratio : std::min(1.0, double(a.faces) / double(input_faces))};
  }
  const auto start = std::chrono::steady_clock::now();
  jt::tuner::AssetSource source(input.asset);
  const auto& levels = source.build_levels(ratios, opt);
  const double seconds = jt::seconds_since(start);
  const std::string stem = fs::path(a.mesh).stem().string();
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const std::string file =
        a.chain ? (fs::path(a.out_dir) / (stem + "_lod" + std::to_string(i) + "." + format)).string() : a.out;
    const std::size_t bytes = source.write_uncompressed(i, file);
    out.push_back({{"file", file},
                   {"ratio", levels[i].ratio},
                   {"target_faces", levels[i].target_faces},
                   {"faces", levels[i].faces},
                   {"vertices", levels[i].mesh.num_vertices()},
                   {"reached_target", levels[i].reached_target},
                   {"limit_reason", levels[i].limit_reason},
                   {"max_quadric_error", levels[i].max_quadric_error},
                   {"bytes", bytes}});
  }
  nlohmann::json j =
      a.chain ? nlohmann::json{{"input_faces", input_faces}, {"levels", out}, {"seconds", seconds}} : out[0];
  if (!a.chain) {
    j["input_faces"] = input_faces;
    j["seconds"] = seconds;
  }
  if (a.json) {
    std::cout << j.dump() << "\n";
    return 0;
  }
  for (const auto& l : out)
    std::cout << l["file"].get<std::string>() << ": ratio " << l["ratio"].get<double>() << ", " << l["faces"]
              << " faces of " << input_faces << ", " << l["bytes"] << " bytes\n";
  return 0;
}

int run_chain(const SimplifyArgs& a, const jt::Mesh& mesh, const jt::lod::SimplifyOptions& opt) {
  if (a.out_dir.empty()) throw std::runtime_error("--chain needs --out-dir DIR");
  if (!a.out.empty() || a.ratio > 0.0 || a.faces > 0)
    throw std::runtime_error("--chain takes --ratios and --out-dir, not --ratio, --faces or --out");
  fs::create_directories(a.out_dir);
  const auto start = std::chrono::steady_clock::now();
  const auto chain = jt::lod::simplify_chain(mesh, a.ratios, opt);
  const double seconds = jt::seconds_since(start);
  const std::string stem = fs::path(a.mesh).stem().string();
  nlohmann::json levels = nlohmann::json::array();
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const auto& level = chain[i];
    const std::string file =
        (fs::path(a.out_dir) / (stem + "_lod" + std::to_string(i) + "." + a.format)).string();
    jt::save_mesh(level.mesh, file);
    levels.push_back({{"file", file},
                      {"ratio", level.ratio},
                      {"target_faces", level.target_faces},
                      {"faces", level.faces},
                      {"vertices", level.mesh.num_vertices()},
                      {"reached_target", level.reached_target},
                      {"limit_reason", level.limit_reason},
                      {"max_quadric_error", level.max_quadric_error},
                      {"bytes", fs::file_size(file)}});
  }
  nlohmann::json j{{"input_faces", mesh.num_faces()}, {"levels", levels}, {"seconds", seconds}};
  if (a.json) {
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::cout << chain.size() << " levels of " << a.mesh << " in " << seconds << " s\n";
  for (const auto& l : levels) {
    std::cout << "  " << l["file"].get<std::string>() << ": ratio " << l["ratio"].get<double>() << ", "
              << l["faces"] << " faces (target " << l["target_faces"] << "), max quadric error "
              << l["max_quadric_error"].get<double>() << "\n";
    if (!l["reached_target"].get<bool>()) std::cout << "    " << l["limit_reason"].get<std::string>() << "\n";
  }
  if (chain.size() < a.ratios.size())
    std::cout << "  (the chain stopped: the next level could not get smaller)\n";
  return 0;
}

jt::cli::RegisterCommand reg{
    "simplify", "QEM-simplify a mesh to a ratio or face count, or write a chain of levels of detail",
    [](CLI::App& app) {
      auto a = std::make_shared<SimplifyArgs>();
      app.add_option("mesh", a->mesh, "Mesh file (.obj .ply .off .stl .gltf .glb .drc)")->required();
      a->input.add(app);
      app.add_option("--ratio", a->ratio, "Fraction of the triangles to keep, in (0, 1]");
      app.add_option("--faces", a->faces, "Number of triangles to keep");
      app.add_option("--out", a->out, "Output file (.obj .ply .glb .drc)");
      app.add_flag("--chain", a->chain, "Write a chain of levels from one decimation pass");
      app.add_option("--ratios", a->ratios, "Chain ratios, comma separated")
          ->delimiter(',')
          ->capture_default_str();
      app.add_option("--out-dir", a->out_dir, "Folder for the chain's files (<stem>_lod<i>.<format>)");
      app.add_option("--format", a->format, "Chain file format")
          ->check(CLI::IsMember({"glb", "gltf", "obj", "ply", "drc"}))
          ->capture_default_str();
      app.add_flag("--unlock-boundary", a->unlock_boundary, "Let boundary vertices move along the boundary");
      app.add_flag("--unlock-seams", a->unlock_seams, "Let seam vertices slide along their seam");
      app.add_flag("--json", a->json, "Print one JSON object instead of text");
      return [a]() -> int {
        if (!a->out.empty()) jt::check_output_path(a->out);
        if (!a->out_dir.empty()) jt::check_output_dir(a->out_dir);
        const jt::tuner::TuneInput input = jt::tuner::load_tune_input(a->mesh, a->input.uris());
        jt::cli::InputCli::print_warnings(input);
        jt::lod::SimplifyOptions opt;
        opt.lock_boundary = !a->unlock_boundary;
        opt.lock_seams = !a->unlock_seams;
        if (input.asset) return run_asset(*a, input, opt);
        const jt::Mesh& mesh = input.loaded.mesh;
        return a->chain ? run_chain(*a, mesh, opt) : run_single(*a, mesh, opt);
      };
    }};

}  // namespace
