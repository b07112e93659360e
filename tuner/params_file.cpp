#include "tuner/params_file.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/file_bytes.h"

namespace jt::tuner {

namespace {

constexpr const char* kFormat = "jodtune-params";

double number(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_number() || !std::isfinite(j[key].get<double>()))
    throw std::runtime_error(where + ": '" + key + "' is missing or not a finite number");
  return j[key].get<double>();
}

std::string text(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_string()) throw std::runtime_error(where + ": '" + key + "' is missing");
  return j[key].get<std::string>();
}

}  // namespace

nlohmann::json params_json(const CalibratedParams& p) {
  nlohmann::json rows = nlohmann::json::array();
  for (const retarget::ModelParams& m : p.table)
    rows.push_back({{"metric", m.metric},
                    {"type", m.type},
                    {"a", m.a},
                    {"b", m.b},
                    {"c", m.c},
                    {"x_min", m.x_min},
                    {"x_max", m.x_max},
                    {"min_jod", m.min_jod},
                    {"n", m.n},
                    {"rmse", m.rmse}});
  return {{"format", kFormat},
          {"version", 1},
          {"visual_angle_deg", p.visual_angle_deg},
          {"display", p.display},
          {"views", p.views},
          {"types",
           {{"quantization", p.types.quantization},
            {"simplification", p.types.simplification},
            {"simplification_includes_quantization", p.types.simplification_includes_quantization}}},
          {"params", rows},
          {"calibration", p.calibration}};
}

void write_params_file(const std::string& path, const CalibratedParams& params) {
  write_file_atomically(path, params_json(params).dump(2) + "\n");
}

CalibratedParams read_params_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the parameter file");
  std::stringstream buf;
  buf << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(buf.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::runtime_error(path + ": not a JSON object");
  if (!j.contains("format") || j["format"] != kFormat)
    throw std::runtime_error(path + ": not a jodtune parameter file (\"format\" is not \"" + kFormat + "\")");
  CalibratedParams p;
  p.path = path;
  p.visual_angle_deg = number(j, "visual_angle_deg", path);
  if (j.contains("display") && j["display"].is_string()) p.display = j["display"];
  if (j.contains("views") && j["views"].is_number_integer()) p.views = j["views"];
  if (!j.contains("types") || !j["types"].is_object())
    throw std::runtime_error(path + ": 'types' is missing");
  const nlohmann::json& t = j["types"];
  p.types.quantization = text(t, "quantization", path + ": types");
  p.types.simplification = text(t, "simplification", path + ": types");
  p.types.simplification_includes_quantization =
      t.contains("simplification_includes_quantization") &&
              t["simplification_includes_quantization"].is_boolean()
          ? t["simplification_includes_quantization"].get<bool>()
          : false;
  if (!j.contains("params") || !j["params"].is_array() || j["params"].empty())
    throw std::runtime_error(path + ": 'params' is missing or empty");
  for (std::size_t i = 0; i < j["params"].size(); ++i) {
    const nlohmann::json& r = j["params"][i];
    const std::string where = path + ": params[" + std::to_string(i) + "]";
    if (!r.is_object()) throw std::runtime_error(where + " is not an object");
    retarget::ModelParams m;
    m.metric = text(r, "metric", where);
    m.type = text(r, "type", where);
    m.a = number(r, "a", where);
    m.b = number(r, "b", where);
    m.c = number(r, "c", where);
    m.x_min = number(r, "x_min", where);
    m.x_max = number(r, "x_max", where);
    m.min_jod = number(r, "min_jod", where);
    if (r.contains("n") && r["n"].is_number_unsigned()) m.n = r["n"];
    if (r.contains("rmse") && r["rmse"].is_number()) m.rmse = r["rmse"];
    p.table.push_back(m);
  }
  // Every metric named must be predictable for both kinds of candidate, or a tune would fail midway.
  for (const retarget::ModelParams& m : p.table)
    for (const std::string& type : {p.types.quantization, p.types.simplification}) {
      bool found = false;
      for (const retarget::ModelParams& o : p.table)
        found = found || (o.metric == m.metric && o.type == type);
      if (!found) throw std::runtime_error(path + ": no parameters for " + m.metric + "/" + type);
    }
  if (j.contains("calibration")) p.calibration = j["calibration"];
  return p;
}

}  // namespace jt::tuner
