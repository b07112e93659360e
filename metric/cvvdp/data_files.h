// The metric's calibration files: compiled into the library, or read from the folder named by
// JODTUNE_CVVDP_DATA when that is set (to try another calibration without rebuilding).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace jt::metric::cvvdp::detail {

// Defined in the file that metric/cvvdp/embed_data.cmake generates; nullptr for an unknown name.
const char* embedded_data_file(const char* name);

// The parsed json of `name` (e.g. "display_models.json"); std::runtime_error naming the file when it
// is missing or not valid json.
nlohmann::json load_data_json(const std::string& name);

}  // namespace jt::metric::cvvdp::detail
