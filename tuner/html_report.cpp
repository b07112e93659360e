#include "tuner/html_report.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "core/file_bytes.h"
#include "core/gltf_writer.h"
#include "core/mesh_writers.h"
#include "metric/fmpd/fmpd.h"
#include "metric/geometry/distortion_colormap.h"
#include "tuner/asset_candidates.h"
#include "tuner/html_page_script.h"
#include "tuner/report.h"
#include "tuner/svg_plot.h"

#ifndef JODTUNE_SOURCE_DIR
#define JODTUNE_SOURCE_DIR "."
#endif

namespace jt::tuner {

namespace {

struct HtmlModel {
  HtmlModel(std::string l, std::vector<std::uint8_t> g) : label(std::move(l)), glb(std::move(g)) {}
  std::string label;
  std::vector<std::uint8_t> glb;
  // The same candidate coloured by a per-vertex map (empty: none), and the map's largest value.
  std::vector<std::uint8_t> heat_glb;
  double heat_max = 0.0;
};

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) | static_cast<unsigned char>(in[i + 2]);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += k[v & 63];
  }
  if (i < in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string base64(const std::vector<std::uint8_t>& in) { return base64(std::string(in.begin(), in.end())); }

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
}

std::string data_url(const std::string& js) { return "data:text/javascript;base64," + base64(js); }

// An import map whose every entry is a data: URL, so the modules load from the page itself. The
// relative imports inside the files are rewritten to the map's names.
std::string import_map() {
  const std::string dir = three_dir();
  std::string core = read_file_bytes(dir + "/build/three.core.js");
  std::string module = read_file_bytes(dir + "/build/three.module.js");
  replace_all(module, "'./three.core.js'", "'jt-three-core'");
  nlohmann::json imports = {{"jt-three-core", data_url(core)}, {"three", data_url(module)}};
  for (const char* addon : {"controls/OrbitControls.js", "loaders/GLTFLoader.js",
                            "utils/BufferGeometryUtils.js", "utils/SkeletonUtils.js"}) {
    std::string js = read_file_bytes(dir + "/examples/jsm/" + addon);
    replace_all(js, "'../", "'three/addons/");
    imports[std::string("three/addons/") + addon] = data_url(js);
  }
  return nlohmann::json{{"imports", imports}}.dump();
}

// JSON inside <script>: "</" would end the element.
std::string script_json(const nlohmann::json& j) {
  std::string s = j.dump();
  replace_all(s, "</", "<\\/");
  return s;
}

std::string escape_html(const std::string& s) { return escape_xml(s); }

std::string page(const std::string& raw_title, const nlohmann::json& data) {
  const std::string title = escape_html(raw_title);
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>";
  html += title;
  html += "</title>\n<style>";
  html += kHtmlPageStyle;
  html += "</style>\n<script type=\"importmap\">";
  html += import_map();
  html += "</script>\n<script type=\"application/json\" id=\"jt-data\">";
  html += script_json(data);
  html += "</script>\n</head><body><h1>";
  html += title;
  html += "</h1><div id=\"app\"></div>\n<script type=\"module\">";
  html += kHtmlPageScript;
  html += "</script></body></html>\n";
  return html;
}

nlohmann::json models_json(const std::vector<HtmlModel>& models) {
  nlohmann::json out = nlohmann::json::array();
  for (const HtmlModel& m : models) {
    nlohmann::json j = {{"label", m.label}, {"glb", base64(m.glb)}};
    if (!m.heat_glb.empty())
      j["heat"] = {{"glb", base64(m.heat_glb)}, {"max", m.heat_max}, {"metric", "FMPD"}};
    out.push_back(j);
  }
  return out;
}

// `images`: the images the written file has instead of the input's (the page shows what ships).
std::vector<std::uint8_t> asset_glb(const GltfAsset& asset,
                                    const std::vector<const PrimitiveGeometry*>& geometry,
                                    const ImageReplacements& images = {}) {
  std::vector<DracoReplacement> storage(asset.primitives.size());
  AssetReplacements slots(asset.primitives.size(), nullptr);
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (!asset.primitives[i].tuned || !geometry[i]) continue;
    storage[i].decoded = geometry[i];
    slots[i] = &storage[i];
  }
  const AssetFiles files = serialize_asset(asset, slots, AssetFormat::Glb, "preview", images);
  const std::string& bytes = files.files.front().second;
  return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
}

std::vector<std::uint8_t> decoded_glb(const CandidateSource& source, const codecs::Encoded& encoded,
                                      const ImageReplacements& images = {}) {
  const std::shared_ptr<const GltfAsset> asset = source.gltf_asset();
  if (!asset || encoded.primitives.size() != asset->primitives.size())
    return uncompressed_glb_bytes(encoded.decoded);
  std::vector<const PrimitiveGeometry*> geometry;
  for (const PrimitiveGeometry& g : encoded.primitives) geometry.push_back(&g);
  return asset_glb(*asset, geometry, images);
}

std::vector<std::uint8_t> input_glb(const CandidateSource& source, const Mesh& mesh) {
  const std::shared_ptr<const GltfAsset> asset = source.gltf_asset();
  if (!asset) return uncompressed_glb_bytes(mesh);
  std::vector<const PrimitiveGeometry*> geometry;
  for (const AssetPrimitive& p : asset->primitives) geometry.push_back(&p.geometry);
  return asset_glb(*asset, geometry);
}

// A file name in the temporary folder, removed when it goes out of scope.
class TempPath {
 public:
  explicit TempPath(const std::string& name)
      : path_((std::filesystem::temp_directory_path() /
               ("jodtune-html-" + std::to_string(::getpid()) + "-" + name))
                  .string()) {}
  ~TempPath() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

std::string three_dir() {
  const char* env = std::getenv("JODTUNE_THREE_DIR");
  const std::string dir = env && *env ? env : JODTUNE_SOURCE_DIR "/tools/web/node_modules/three";
  for (const char* f :
       {"/build/three.core.js", "/build/three.module.js", "/examples/jsm/loaders/GLTFLoader.js"})
    if (!std::filesystem::is_regular_file(dir + f))
      throw std::runtime_error("three.js not found (" + dir + f +
                               " is missing); run tools/web/install.sh or set JODTUNE_THREE_DIR");
  return dir;
}

std::string tune_html(const TuneInput& input, const std::string& input_path, const TuneRun& run,
                      const TuneOutput& output) {
  const TuneResult& r = run.result;
  const CandidateSource& source = run.grid->source();
  std::vector<HtmlModel> models{{"original (uncompressed)", input_glb(source, input.loaded.mesh)}};
  nlohmann::json rows = nlohmann::json::array();
  const std::size_t input_bytes = output.asset
                                      ? output.asset->input_bytes
                                      : static_cast<std::size_t>(std::filesystem::file_size(input_path));
  rows.push_back({{"what", "input file " + input_path}, {"bytes", input_bytes}});
  if (r.chosen) {
    const CandidateRecord& c = r.candidates[*r.chosen];
    const codecs::EncodeOptions chosen = run.chosen_options();
    char label[128];
    std::snprintf(label, sizeof label, "chosen: ratio %g, qp %d, %zu B, JOD %.3f", c.ratio, c.qp, c.bytes,
                  c.judgement.jod);
    const codecs::Encoded encoded = source.encode(r.candidate_index[*r.chosen].level, chosen);
    HtmlModel model{label, decoded_glb(source, encoded, r.images ? r.images->slots() : ImageReplacements{})};
    // FMPD's local map on the decoded candidate, for the page's heat-map toggle.
    const metric::FmpdResult f = metric::fmpd(input.loaded.mesh, encoded.decoded, true);
    if (f.test_map.size() == encoded.decoded.num_vertices()) {
      Mesh heat = encoded.decoded;
      heat.colors = metric::distortion_colors(f.test_map);
      model.heat_glb = uncompressed_glb_bytes(heat);
      model.heat_max = *std::max_element(f.test_map.begin(), f.test_map.end());
    }
    models.push_back(std::move(model));
    rows.push_back({{"what", output.written_bytes ? "output file (as written)"
                                                  : "output file (chosen, as it would be written)"},
                    {"bytes", output.written_bytes ? output.written_bytes : c.bytes}});
    if (output.asset) {
      rows.push_back({{"what", "output: images"}, {"bytes", output.asset->image_bytes}});
      rows.push_back({{"what", "output: geometry"}, {"bytes", output.asset->geometry_bytes_out}});
      rows.push_back({{"what", "input: geometry"}, {"bytes", output.asset->geometry_bytes_in}});
    } else {
      rows.push_back({{"what", "output: geometry (Draco stream)"}, {"bytes", c.drc_bytes}});
    }
    for (const Baseline& b : r.baselines) {
      if (b.qp != 11 && b.qp != 14) continue;
      codecs::EncodeOptions o = chosen;
      o.qp = b.qp;
      std::snprintf(label, sizeof label, "baseline: full resolution, qp %d, %zu B, JOD %.3f", b.qp, b.bytes,
                    b.jod);
      models.push_back({label, decoded_glb(source, source.encode_input(o))});
      rows.push_back({{"what", "baseline " + b.name}, {"bytes", b.bytes}});
    }
  }
  return page("jodtune tune: " + input_path, {{"kind", "tune"},
                                              {"report", output.report},
                                              {"files", {{"rows", rows}}},
                                              {"models", models_json(models)}});
}

std::string lod_html(const LodTable& table, const nlohmann::json& json) {
  std::vector<HtmlModel> models;
  for (const LodRow& row : table.levels) {
    char label[96];
    std::snprintf(label, sizeof label, "ratio %g, %zu faces, qp %s", row.ratio, row.faces,
                  row.qp ? std::to_string(row.qp).c_str() : "none");
    std::vector<std::uint8_t> glb;
    const auto* assets = dynamic_cast<const AssetSource*>(table.source.get());
    if (assets) {
      const ImageReplacements images = row.images ? row.images->slots() : ImageReplacements{};
      codecs::EncodeOptions o;
      o.qp = row.qp;
      if (row.qp) {
        glb = decoded_glb(*table.source, table.source->encode(row.source_level, o), images);
      } else {
        const TempPath tmp("level.glb");
        assets->write_uncompressed(row.source_level, tmp.path(), images);
        const std::string bytes = read_file_bytes(tmp.path());
        glb.assign(bytes.begin(), bytes.end());
      }
    } else {
      glb = uncompressed_glb_bytes(row.mesh);
    }
    models.push_back({label, std::move(glb)});
  }
  return page("jodtune lod: " + json["input"]["path"].get<std::string>(),
              {{"kind", "lod"}, {"table", json}, {"models", models_json(models)}});
}

std::string rd_html(const RdResult& rd, double threshold) {
  nlohmann::json rows = nlohmann::json::array();
  for (const CandidateRecord& row : rd.rows) {
    nlohmann::json j = candidate_json(row);
    j["level"] = row.level;
    j["bits_per_vertex"] = bits_per_vertex(row, rd.original_vertices);
    rows.push_back(j);
  }
  return page("jodtune rd", {{"kind", "rd"},
                             {"rows", rows},
                             {"threshold", threshold},
                             {"csv", "data:text/csv;base64," + base64(rd_csv(rd))}});
}

}  // namespace jt::tuner
