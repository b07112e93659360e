// `--html FILE` of tune, lod and rd: one self-contained page (three.js, the data and the meshes
// inlined) that opens from file:// and makes no network request. Meshes are embedded as GLB with
// their geometry decoded and uncompressed, so no Draco decoder has to ship with the page, and with
// the images the written file has (tune's image search, lod's images per level).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "tuner/lod_table.h"
#include "tuner/rd.h"
#include "tuner/tune.h"
#include "tuner/tune_input.h"
#include "tuner/tune_output.h"

namespace jt::tuner {

// tune's page: the input and the chosen candidate (and the qp 11 and 14 full-resolution baselines)
// side by side with linked cameras, the rate-distortion chart, every candidate, the files' bytes.
std::string tune_html(const TuneInput& input, const std::string& input_path, const TuneRun& run,
                      const TuneOutput& output);
// lod's page: the levels in one viewer swapped at their distances, and the table. `json` is lod's.
std::string lod_html(const LodTable& table, const nlohmann::json& json);
// rd's page: the chart, the table and the CSV as a download.
std::string rd_html(const RdResult& rd, double threshold);

// The three.js files the page inlines: JODTUNE_THREE_DIR, or tools/web/node_modules/three of the
// source tree. Throws std::runtime_error naming what is missing.
std::string three_dir();

}  // namespace jt::tuner
