// `jodtune lod`: levels of detail with the distances at which each may replace the previous one,
// from the inverse of the retargeting model, in engine terms too (Unity, Unreal).
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "codecs/draco_codec.h"
#include "lod/simplify.h"
#include "tuner/candidate_source.h"
#include "tuner/defaults.h"
#include "tuner/lod_images.h"
#include "tuner/lod_judges.h"
#include "tuner/rendered_scorer.h"
#include "tuner/scorer.h"
#include "tuner/viewing_spec.h"

namespace jt::tuner {

// cumulative (the paper's): JOD(L0 → Li) ≥ −i·δ; step: JOD(L(i−1) → Li) ≥ −δ.
enum class SwapCriterion { Cumulative, Step };
SwapCriterion parse_swap_criterion(const std::string& name);
std::string to_string(SwapCriterion criterion);

struct LodTableOptions {
  std::vector<double> ratios = kLodRatios;
  // No value: levels ship uncompressed. A value: every level at that qp.
  std::optional<int> qp;
  // --qp auto: per level, the cheapest of these qps within budget at the level's swap distance.
  bool qp_auto = false;
  std::vector<int> auto_qps = default_qps();
  SwapCriterion criterion = SwapCriterion::Cumulative;
  double threshold = kLodDelta;  // δ
  // Cvvdp: each swap distance is searched for with the level rendered from that camera distance
  // and judged by ColorVideoVDP (tuner/lod_judges.h); the geometric choices invert the model.
  MetricChoice metric = kDefaultMetric;
  RenderedOptions rendered;  // views and samples of the rendered JOD (the display is the viewing's)
  // Set: every level also reports its appearance error (against the same reference as its metrics).
  std::optional<metric::Shading> shading;
  // Needs shading. It has no viewing distance in it, so it cannot move a swap distance and does not
  // drop levels (coarse levels are meant to be seen only from far away, which the error ignores).
  // It applies where this table makes a choice at a known view: under --qp auto a qp is acceptable
  // only when its level's error is within it. Otherwise levels are only flagged against it.
  std::optional<double> appearance_threshold;
  // fov and display fov are the camera's; the resolved viewing is the closest one expected, used
  // to choose level 0's qp under --qp auto.
  ViewingSpec viewing;
  retarget::DistanceModel distance_model = retarget::DistanceModel::Fitted;
  codecs::EncodeOptions encode;
  lod::SimplifyOptions simplify;
  // glTF assets: each level from 1 on gets its images sized for its swap distance
  // (tuner/lod_images.h); false keeps every image as read.
  bool size_images = true;
};

struct LodRow {
  std::size_t level = 0;
  double ratio = 1.0;
  std::size_t faces = 0, vertices = 0;
  int qp = 0;                  // 0: uncompressed
  std::size_t bytes = 0;       // GLB as shipped
  MetricValues metrics;        // against L0 (cumulative) or the previous level (step); L0: vs original
  double budget = 0.0;         // the JOD budget this level's swap is held to
  double swap_distance = 0.0;  // scene units; 0 for level 0
  std::optional<double> screen_fraction;  // object half-height / screen half-height at the swap
  double unity_transition_height = 1.0;   // Unity LODGroup screen-relative height at the swap
  double unreal_screen_size = 1.0;        // Unreal LOD screen size at the swap
  std::optional<double> jod_at_swap;      // the prediction at the swap distance
  std::string decided_by;                 // metric that set the distance
  bool budget_reached = true;    // false: the budget does not hold even at the farthest distance searched
  std::string file;              // set when written
  Mesh mesh;                     // the level as shipped (decoded when encoded): what the metrics saw
  std::size_t source_level = 0;  // the source's level this row ships
  // The level's images (glTF assets with images, levels from 1 on, when sized): bytes and
  // jod_at_swap above are then the file's with them.
  std::optional<LevelImages> images;
};

struct LodTable {
  std::shared_ptr<CandidateSource> source;  // writes the levels
  double me = 0.0, bounding_radius = 0.0;
  std::vector<LodRow> levels;
  double seconds = 0.0;
};

// `source` supplies the levels and their encodings (a glTF asset's, tuner/asset_candidates.h);
// without one the mesh itself is simplified. `mesh` is what the metrics compare against.
LodTable build_lod_table(const Mesh& mesh, const LodTableOptions& options,
                         std::shared_ptr<CandidateSource> source = nullptr);

// Writes one GLB per level (level_<i>.glb, Draco-compressed when the level has a qp) and lod.json;
// fills in each row's file. Returns the lod.json object.
nlohmann::json write_lod_dir(LodTable& table, const LodTableOptions& options, const std::string& dir);

// {"levels": [{"level", "ratio", "faces", "bytes", "file", "swap_distance", "screen_fraction",
//   "unity_transition_height", "unreal_screen_size", "jod_at_swap", ...}], "threshold",
//   "criterion", "viewing"}
nlohmann::json lod_json(const LodTable& table, const LodTableOptions& options);

}  // namespace jt::tuner
