#include "tuner/batch_resume.h"

#include <filesystem>

#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "core/sha256.h"
#include "metric/appearance/appearance_shading.h"

namespace jt::tuner {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Bumped when what a report holds changes in a way the options do not show.
constexpr int kResumeFormat = 1;

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

// "threshold 0.5 -> 1, qps [8,9] -> [10]": the top-level keys that differ.
std::string differences(const json& was, const json& now) {
  std::string out;
  auto add = [&](const std::string& key, const json& a, const json& b) {
    if (!out.empty()) out += ", ";
    out += key + " " + (a.is_null() ? std::string("(none)") : a.dump()) + " -> " +
           (b.is_null() ? std::string("(none)") : b.dump());
  };
  if (!was.is_object()) return "the recorded options are not an object";
  for (const auto& [key, value] : now.items())
    if (!was.contains(key) || was[key] != value) add(key, was.value(key, json()), value);
  for (const auto& [key, value] : was.items())
    if (!now.contains(key)) add(key, value, json());
  return out;
}

}  // namespace

json options_fingerprint(const BatchOptions& o) {
  const TuneOptions& t = o.tune;
  const GridOptions& g = t.grid;
  json params = "shipped";
  if (g.params) {
    params = {{"path", g.params->path}};
    try {
      params["sha256"] = sha256_hex(read_file_bytes(g.params->path));
    } catch (const MeshIoError&) {
      params["sha256"] = nullptr;  // read already; what matters then is that it is the same path
    }
  }
  const RenderedOptions& r = t.rendered;
  return {{"format", kResumeFormat},
          {"ratios", g.ratios},
          {"qps", g.qps},
          {"metric", to_string(g.metric)},
          {"shading", g.shading ? json(metric::shading_name(*g.shading)) : json(nullptr)},
          {"container", to_string(g.container)},
          {"distance_model", g.distance_model == retarget::DistanceModel::Fitted ? "fitted" : "paper"},
          {"qn", g.encode.qn},
          {"qt", g.encode.qt},
          {"qc", g.encode.qc},
          {"speed", g.encode.speed},
          {"codec", codecs::to_string(g.encode.codec)},
          {"normal_auto", g.attributes.normal_auto},
          {"texcoord_auto", g.attributes.texcoord_auto},
          {"normal_error_deg", g.attributes.normal_error_deg},
          {"texcoord_default", g.attributes.texcoord_default},
          {"color_min", g.attributes.color_min},
          {"lock_boundary", g.simplify.lock_boundary},
          {"lock_seams", g.simplify.lock_seams},
          {"params", params},
          {"viewing",
           {{"kind", static_cast<int>(t.viewing.kind)},
            {"distance", t.viewing.distance},
            {"fov_deg", t.viewing.fov_deg},
            {"display", t.viewing.display},
            {"display_fov_deg", optional_number(t.viewing.display_fov_override)},
            {"screen_fraction", t.viewing.screen_fraction},
            {"visual_angle_deg", t.viewing.visual_angle_deg}}},
          {"search", to_string(t.search.mode)},
          {"threshold", t.search.threshold},
          {"search_margin", t.search.margin},
          {"appearance_threshold", optional_number(t.search.appearance_threshold)},
          {"rendered",
           {{"views", r.views},
            {"display", r.viewing.display.name},
            {"margin", r.viewing.margin},
            {"samples_per_side", r.settings.samples_per_side}}},
          {"check_rendered", t.check_rendered},
          {"images",
           {{"mode", to_string(t.images.mode)},
            {"encoders", t.images.encoders},
            {"qualities", t.images.qualities},
            {"min_side", t.images.min_side},
            {"fallback", t.images.fallback}}},
          {"animations",
           {{"mode", to_string(t.animations.mode)},
            {"levels", t.animations.levels},
            {"encoding", codecs::animation_encoding_name(t.animations.encoding)}}},
          {"write_files", o.write_files},
          {"best_effort", o.best_effort},
          {"confine_uris", o.uris.confine}};
}

json input_fingerprint(const std::string& mesh, const TuneInput& input) {
  const fs::path folder = fs::path(mesh).parent_path();
  std::vector<fs::path> files = {fs::path(mesh)};
  if (input.asset)
    files.insert(files.end(), input.asset->external_files.begin(), input.asset->external_files.end());
  json out = json::array();
  for (const fs::path& f : files) {
    const std::string bytes = read_file_bytes(f.string());
    out.push_back({{"path", f.lexically_relative(folder).lexically_normal().generic_string()},
                   {"bytes", bytes.size()},
                   {"sha256", sha256_hex(bytes)}});
  }
  return out;
}

json resume_record(const BatchEntry& e, const BatchOptions& options, const TuneInput& input) {
  return {{"options", options_fingerprint(options)},
          {"inputs", input_fingerprint(e.mesh, input)},
          {"output", e.output.empty() ? json(nullptr) : json(fs::path(e.output).filename().string())},
          {"retuned_because", e.reason.empty() ? json(nullptr) : json(e.reason)}};
}

ResumeCheck check_resume(const BatchEntry& e, const BatchOptions& options) {
  ResumeCheck check;
  std::error_code ec;
  if (!fs::exists(e.report, ec)) return check;
  json report;
  try {
    report = json::parse(read_file_bytes(e.report));
  } catch (const std::exception&) {
    check.reason = "its report cannot be read";
    return check;
  }
  if (!report.is_object() || !report.contains("resume") || !report["resume"].is_object() ||
      !report["resume"].contains("options") || !report["resume"].contains("inputs") ||
      !report["resume"]["inputs"].is_array()) {
    check.reason = "its report does not record the options and input it was made from";
    return check;
  }
  const json& resume = report["resume"];
  const json now = options_fingerprint(options);
  if (resume["options"] != now) {
    check.reason = "the options differ: " + differences(resume["options"], now);
    return check;
  }
  const fs::path folder = fs::path(e.mesh).parent_path();
  for (const json& f : resume["inputs"]) {
    if (!f.is_object() || !f.contains("path") || !f["path"].is_string()) {
      check.reason = "its report's input record is malformed";
      return check;
    }
    const std::string rel = f["path"].get<std::string>();
    const fs::path path = folder / rel;
    std::string bytes;
    try {
      bytes = read_file_bytes(path.string());
    } catch (const MeshIoError&) {
      check.reason = "input file " + rel + " is gone";
      return check;
    }
    if (f.value("bytes", json()) != json(bytes.size())) {
      check.reason = "input file " + rel + " changed size (" + f.value("bytes", json()).dump() + " -> " +
                     std::to_string(bytes.size()) + " bytes)";
      return check;
    }
    if (f.value("sha256", json()) != json(sha256_hex(bytes))) {
      check.reason = "input file " + rel + " changed (its SHA-256 differs)";
      return check;
    }
  }
  if (options.write_files && resume.contains("output") && resume["output"].is_string() && !e.output.empty() &&
      !fs::exists(e.output, ec)) {
    check.reason = "its tuned file " + e.output + " is missing";
    return check;
  }
  check.keep = true;
  return check;
}

}  // namespace jt::tuner
