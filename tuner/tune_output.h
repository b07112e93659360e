// What one tuning run leaves behind, shared by `tune` and `tune-all`: the chosen file (written first,
// so the report can state its real size) and the report, with the asset section for glTF inputs.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "tuner/asset_candidates.h"
#include "tuner/tune.h"
#include "tuner/tune_input.h"

namespace jt::tuner {

struct TuneOutput {
  nlohmann::json report;
  std::optional<AssetOutcome> asset;  // glTF inputs
  std::size_t written_bytes = 0;      // 0 when nothing was written
};

// Writes the chosen candidate to `out` when `out` is not empty and `ship` is set.
TuneOutput finish_tune(const TuneInput& input, const std::string& input_path, const TuneOptions& options,
                       const TuneRun& run, const std::string& out, bool ship);

}  // namespace jt::tuner
