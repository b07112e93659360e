// jodtune encode MESH --qp N [--qn N] [--qt N] [--qc N] [--speed S] --out FILE.glb|.drc [--json]:
// one real Draco candidate, written as a Draco-compressed glTF binary or a raw Draco bitstream.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/tune_cli.h"
#include "codecs/draco_codec.h"
#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "tuner/asset_candidates.h"
#include "tuner/asset_report.h"
#include "tuner/tune_input.h"

namespace {

struct EncodeArgs {
  std::string mesh, out;
  jt::codecs::EncodeOptions options;
  std::string qn = "auto", qt = "auto";
  double normal_error_deg = jt::tuner::AttributeRules{}.normal_error_deg;
  bool json = false;
  jt::cli::InputCli input;
};

// --qn/--qt auto: glTF assets choose from what the attribute feeds; bare meshes keep Draco's 10/12.
jt::tuner::AttributeRules rules_of(EncodeArgs& a) {
  jt::tuner::AttributeRules rules;
  rules.normal_auto = a.qn == "auto";
  rules.texcoord_auto = a.qt == "auto";
  rules.normal_error_deg = a.normal_error_deg;
  rules.finest_qp = a.options.qp;  // skin weights: within half this --qp's grid step
  if (!rules.normal_auto) a.options.qn = jt::cli::parse_bits(a.qn, "--qn");
  if (!rules.texcoord_auto) a.options.qt = jt::cli::parse_bits(a.qt, "--qt");
  return rules;
}

// What both kinds of input report.
nlohmann::json encode_facts(const EncodeArgs& a, const jt::codecs::Encoded& e, std::size_t bytes,
                            std::size_t uncompressed, const jt::Mesh& input, double seconds) {
  return {{"file", a.out},
          {"bytes", bytes},
          {"vertices", e.decoded.num_vertices()},
          {"faces", e.decoded.num_faces()},
          {"qp", a.options.qp},
          {"qn", a.options.qn},
          {"qt", a.options.qt},
          {"qc", a.options.qc},
          {"speed", a.options.speed},
          {"drc_bytes", e.drc_bytes},
          {"glb_bytes", e.glb_bytes},
          {"uncompressed_glb_bytes", uncompressed},
          {"input_vertices", input.num_vertices()},
          {"input_faces", input.num_faces()},
          {"collapsed_faces", e.collapsed_faces},
          {"seconds", seconds}};
}

// A glTF input is encoded whole: every primitive that can be carried becomes a Draco stream with all
// its attributes, and everything else is written back as it was.
int run_encode_asset(const EncodeArgs& a, const jt::tuner::TuneInput& input,
                     const jt::tuner::AttributeRules& rules) {
  const auto start = std::chrono::steady_clock::now();
  jt::tuner::check_output_kind(input, a.out);
  // `encode` writes Draco: the codec choice is tune's (and lod's).
  jt::codecs::EncodeOptions options = a.options;
  options.codec = jt::codecs::CodecChoice::Draco;
  jt::tuner::AssetSource source(input.asset, rules, options);
  source.build_levels({1.0}, {});
  const jt::codecs::Encoded e = source.encode(0, options);
  jt::tuner::AssetOutcome outcome = source.describe(0, options);
  outcome.output_bytes = source.write(0, options, a.out);
  outcome.other_bytes =
      outcome.output_bytes - std::min(outcome.output_bytes, outcome.image_bytes + outcome.geometry_bytes_out);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json j =
      encode_facts(a, e, outcome.output_bytes, source.uncompressed_bytes(), input.loaded.mesh, seconds);
  if (a.qn == "auto") j["qn"] = "auto";
  if (a.qt == "auto") j["qt"] = "auto";
  j["asset"] = jt::tuner::asset_json(outcome);
  if (a.json)
    std::cout << j.dump() << "\n";
  else
    std::cout << a.out << ": " << j["bytes"] << " bytes (qp " << a.options.qp << ", speed " << a.options.speed
              << ")\n"
              << jt::tuner::asset_summary(outcome);
  return 0;
}

int run_encode(EncodeArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  jt::check_output_path(a.out);
  const jt::tuner::AttributeRules rules = rules_of(a);
  const jt::tuner::TuneInput input = jt::tuner::load_tune_input(a.mesh, a.input.uris());
  jt::cli::InputCli::print_warnings(input);
  if (input.asset) return run_encode_asset(a, input, rules);
  const jt::Mesh& mesh = input.loaded.mesh;
  // encode() gives the decoded mesh and both container sizes; the file itself is then written
  // with the same settings, so its size is the glb_bytes / drc_bytes reported.
  const jt::codecs::Encoded e = jt::codecs::encode(mesh, a.options);
  jt::codecs::write_encoded(mesh, a.options, a.out);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  nlohmann::json j = encode_facts(a, e, std::filesystem::file_size(a.out),
                                  jt::codecs::uncompressed_glb_size(mesh), mesh, seconds);
  j["encode_seconds"] = e.encode_seconds;
  j["decode_seconds"] = e.decode_seconds;
  j["seconds"] = seconds;
  if (a.json) {
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::cout << a.out << ": " << j["bytes"] << " bytes, " << j["vertices"] << " vertices, " << j["faces"]
            << " faces (qp " << a.options.qp << ", speed " << a.options.speed << ")\n"
            << "  drc bytes:              " << e.drc_bytes << "\n"
            << "  glb bytes:              " << e.glb_bytes << "\n"
            << "  uncompressed glb bytes: " << j["uncompressed_glb_bytes"] << "\n"
            << "  faces collapsed by quantization: " << e.collapsed_faces << "\n"
            << "  encode / decode / total seconds: " << e.encode_seconds << " / " << e.decode_seconds << " / "
            << seconds << "\n";
  return 0;
}

jt::cli::RegisterCommand reg{
    "encode", "Encode a mesh with Draco at a position quantization and write .glb or .drc",
    [](CLI::App& app) {
      auto a = std::make_shared<EncodeArgs>();
      app.add_option("mesh", a->mesh, "Mesh file (.obj .ply .off .stl .gltf .glb .drc)")->required();
      a->input.add(app);
      app.add_option("--qp", a->options.qp, "Position quantization bits (1-30)")->required();
      app.add_option(
             "--qn", a->qn,
             "Normal bits (1-30), or auto: for glTF assets the fewest within --normal-error-deg (bare "
             "meshes: 10)")
          ->capture_default_str();
      app.add_option(
             "--qt", a->qt,
             "Texture-coordinate bits (1-30), or auto: for glTF assets half a texel of the largest texture "
             "the set feeds (bare meshes: 12)")
          ->capture_default_str();
      app.add_option("--normal-error-deg", a->normal_error_deg,
                     "worst normal error --qn auto allows, in degrees")
          ->capture_default_str();
      app.add_option("--qc", a->options.qc, "Colour quantization bits (1-30)")->capture_default_str();
      app.add_option("--speed", a->options.speed, "Draco encoder speed 0-10 (10 - compression level)")
          ->capture_default_str();
      app.add_option("--out", a->out, "Output .glb (KHR_draco_mesh_compression) or .drc")->required();
      app.add_flag("--json", a->json, "Print one JSON object instead of text");
      return [a]() -> int { return run_encode(*a); };
    }};

}  // namespace
