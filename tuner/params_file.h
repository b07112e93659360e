// Retargeting parameters calibrated on rendered views (`jodtune calibrate`), as a JSON file that
// `tune --params` reads instead of the shipped Geo-metric table (retarget/fitted_params.cpp).
//
// The file: {"format": "jodtune-params", "version": 1, "visual_angle_deg", "display", "views",
// "types": {"quantization", "simplification", "simplification_includes_quantization"},
// "params": [{"metric", "type", "a", "b", "c", "x_min", "x_max", "min_jod", "n", "rmse"}, ...],
// and whatever else the writer recorded (meshes, cross-validation) under "calibration"}.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "retarget/model.h"

namespace jt::tuner {

struct CalibratedParams {
  std::vector<retarget::ModelParams> table;
  retarget::TypeTable types;
  double visual_angle_deg = 0;  // the angle the reference views were rendered at
  std::string display;
  int views = 0;
  nlohmann::json calibration = nlohmann::json::object();  // informational, kept as written
  std::string path;                                       // where it was read from ("" when built)
};

// Throws std::runtime_error, one line naming the file and the problem, when the file is missing, is
// not JSON, or lacks a field (every metric the tuner may use needs both types).
CalibratedParams read_params_file(const std::string& path);
nlohmann::json params_json(const CalibratedParams& params);
// Writes through a temporary name and a rename.
void write_params_file(const std::string& path, const CalibratedParams& params);

}  // namespace jt::tuner
