#include "tuner/lod_table.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>

#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "tuner/asset_candidates.h"
#include "tuner/search.h"

namespace jt::tuner {

SwapCriterion parse_swap_criterion(const std::string& name) {
  if (name == "cumulative") return SwapCriterion::Cumulative;
  if (name == "step") return SwapCriterion::Step;
  throw std::runtime_error("unknown criterion '" + name + "' (expected cumulative or step)");
}

std::string to_string(SwapCriterion c) { return c == SwapCriterion::Cumulative ? "cumulative" : "step"; }

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

void check_options(const LodTableOptions& o) {
  if (!(o.threshold > 0.0))
    throw std::invalid_argument("LOD threshold must be > 0, got " + std::to_string(o.threshold));
  if (o.qp_auto && o.auto_qps.empty()) throw std::invalid_argument("automatic qp needs qps to choose from");
  check_appearance_threshold(o.appearance_threshold, o.shading);
}

std::unique_ptr<SwapJudge> make_judge(const Mesh& mesh, const LodTableOptions& o,
                                      const CandidateSource& source, double me) {
  const SwapGeometry geometry{o.viewing, me, o.distance_model};
  if (o.metric != MetricChoice::Cvvdp)
    return geometric_swap_judge(mesh, mesh.num_faces(), o.metric, o.shading, geometry);
  const std::shared_ptr<const GltfAsset> asset = source.gltf_asset();
  const RenderedOptions nearest = rendered_at(o.rendered, o.viewing, me);
  auto base = asset ? std::make_unique<RenderedScorer>(asset, nearest)
                    : std::make_unique<RenderedScorer>(mesh, nearest);
  return rendered_swap_judge(std::move(base), geometry);
}

// The measured levels and where they swap in.
struct PlacedLevels {
  std::vector<ShippedLevel> shipped;
  std::vector<std::size_t> ids;  // the judge's
  std::vector<DistanceNeed> swaps;
};

double budget_of(const LodTableOptions& o, std::size_t i) {
  return o.criterion == SwapCriterion::Cumulative ? double(i) * o.threshold : o.threshold;
}

// Step compares each level with the previous one as shipped; cumulative with the original.
const ShippedLevel* reference_of(const LodTableOptions& o, const std::vector<ShippedLevel>& shipped,
                                 std::size_t i) {
  return i > 0 && o.criterion == SwapCriterion::Step ? &shipped[i - 1] : nullptr;
}

// Every level at one qp (or uncompressed): ship, measure, place.
PlacedLevels place_fixed_qp(const LodTableOptions& o, const CandidateSource& source,
                            const std::vector<lod::LodLevel>& levels, SwapJudge& judge) {
  const std::size_t n = levels.size();
  PlacedLevels p;
  p.shipped.resize(n);
  const int qp = o.qp.value_or(0);
  tbb::parallel_for(std::size_t(0), n,
                    [&](std::size_t i) { p.shipped[i] = ship_level(source, levels[i], i, qp, o.encode); });
  std::vector<SwapJudge::Request> requests(n);
  for (std::size_t i = 0; i < n; ++i) requests[i] = {&p.shipped[i], reference_of(o, p.shipped, i)};
  p.ids = judge.measure(requests);
  p.swaps.resize(n);
  for (std::size_t i = 1; i < n; ++i)
    p.swaps[i] = judge.need(p.ids[i], budget_of(o, i), p.swaps[i - 1].distance);
  return p;
}

// --qp auto: level by level, because a level's reference (step) and its swap distance depend on
// the previous level's choice. A qp is acceptable when the encoded level holds its budget where the
// plain level would swap in, so encoding does not push the swap farther out; level 0 is held to
// delta at the nearest viewing given. Without an acceptable qp, the one closest to holding.
PlacedLevels place_auto_qp(const LodTableOptions& o, const CandidateSource& source,
                           const std::vector<lod::LodLevel>& levels, SwapJudge& judge) {
  const std::size_t n = levels.size();
  PlacedLevels p;
  p.shipped.reserve(n);  // reference_of points into it: no reallocation
  p.swaps.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ShippedLevel* against = reference_of(o, p.shipped, i);
    std::vector<ShippedLevel> tries(o.auto_qps.size());
    tbb::parallel_for(std::size_t(0), tries.size(), [&](std::size_t k) {
      tries[k] = ship_level(source, levels[i], i, o.auto_qps[k], o.encode);
    });
    std::vector<SwapJudge::Request> requests;
    for (const ShippedLevel& t : tries) requests.push_back({&t, against});
    const std::vector<std::size_t> ids = judge.measure(requests);
    const double previous = i > 0 ? p.swaps[i - 1].distance : 0.0;
    double target = 0.0;
    if (i > 0) {
      const ShippedLevel plain = ship_level(source, levels[i], i, 0, o.encode);
      const std::size_t plain_id = judge.measure({{&plain, against}}).front();
      target = judge.need(plain_id, budget_of(o, i), previous).distance;
    }
    std::size_t pick = tries.size(), fallback = 0;
    double fallback_cost = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < tries.size(); ++k) {
      const double appearance = judge.values(ids[k]).appearance;
      const double jod = i == 0 ? judge.jod_nearest(ids[k]) : 0.0;
      const double cost = i == 0 ? -jod - o.threshold : judge.shortfall(ids[k], budget_of(o, i), target);
      // Level 0 is judged at one view, by the budget rule itself; the others by where they swap in.
      const bool ok = i == 0 ? within_budget(jod, appearance, o.threshold, o.appearance_threshold)
                             : cost <= 0.0 && appearance_within(appearance, o.appearance_threshold);
      if (ok && (pick == tries.size() || tries[k].bytes() < tries[pick].bytes())) pick = k;
      if (cost < fallback_cost) {
        fallback_cost = cost;
        fallback = k;
      }
    }
    if (pick == tries.size()) pick = fallback;
    p.shipped.push_back(std::move(tries[pick]));
    p.ids.push_back(ids[pick]);
    if (i > 0) p.swaps[i] = judge.need(ids[pick], budget_of(o, i), previous);
  }
  return p;
}

// The engine-facing row of each level: swap distance, screen sizes, the JOD there.
std::vector<LodRow> table_rows(const LodTableOptions& o, const LodTable& table, PlacedLevels& p,
                               const std::vector<lod::LodLevel>& levels, SwapJudge& judge) {
  const double tan_half_fov = std::tan(0.5 * o.viewing.fov_deg * kDegToRad);
  std::vector<LodRow> rows;
  for (std::size_t i = 0; i < p.shipped.size(); ++i) {
    LodRow row;
    row.level = i;
    row.ratio = levels[i].ratio;
    row.faces = p.shipped[i].shipped.decoded.num_faces();
    row.vertices = p.shipped[i].shipped.decoded.num_vertices();
    row.qp = p.shipped[i].qp;
    row.bytes = p.shipped[i].bytes();
    row.metrics = judge.values(p.ids[i]);
    row.budget = i == 0 ? o.threshold : budget_of(o, i);
    row.swap_distance = p.swaps[i].distance;
    row.decided_by = p.swaps[i].metric;
    row.budget_reached = p.swaps[i].reached;
    if (i == 0) {
      // Level 0 is on screen from point-blank range; with a qp its JOD is stated at the nearest
      // viewing given (default the study's close view).
      row.jod_at_swap = p.shipped[i].qp > 0 ? judge.jod_nearest(p.ids[0]) : 0.0;
    } else if (row.swap_distance > 0.0) {
      // Unity: object height (2·me) over the view's height at that distance; Unreal: the bounding
      // sphere's projected diameter over the screen height (its ComputeBoundsScreenSize).
      const double s = (table.me / row.swap_distance) / tan_half_fov;
      row.screen_fraction = s;
      row.unity_transition_height = std::min(1.0, s);
      row.unreal_screen_size = (table.bounding_radius / row.swap_distance) / tan_half_fov;
      row.jod_at_swap = judge.jod_at(p.ids[i], row.swap_distance);
    }
    row.mesh = std::move(p.shipped[i].shipped.decoded);
    row.source_level = i;
    rows.push_back(std::move(row));
  }
  return rows;
}

// Each level from 1 on with images sized for its swap distance (tuner/lod_images.h), its bytes and
// JOD at the swap then the file's with them.
void size_images(const LodTableOptions& o, LodTable& table, const PlacedLevels& p) {
  const auto* source = dynamic_cast<const AssetSource*>(table.source.get());
  if (!source || source->asset().images.empty()) return;
  const std::shared_ptr<const GltfAsset> asset = source->gltf_asset();
  std::unique_ptr<RenderedScorer> base;
  for (std::size_t i = 1; i < table.levels.size(); ++i) {
    LodRow& row = table.levels[i];
    if (!(row.swap_distance > 0.0)) continue;
    if (!base) {
      RenderedOptions at = rendered_at(o.rendered, o.viewing, table.me);
      at.viewing.distance = row.swap_distance;  // the reference is drawn where it is first needed
      base = std::make_unique<RenderedScorer>(asset, at);
    }
    std::shared_ptr<const render::Scene> against;
    if (o.criterion == SwapCriterion::Step)
      against = std::make_shared<const render::Scene>(base->candidate_scene(p.shipped[i - 1].shipped));
    LevelImages images = size_level_images(*asset, *base, p.shipped[i].shipped, row.swap_distance, against,
                                           row.budget, row.jod_at_swap.value_or(-row.budget));
    if (images.any_replaced()) {
      codecs::EncodeOptions e = o.encode;
      e.qp = row.qp;
      row.bytes = row.qp > 0 ? source->glb_bytes(row.source_level, e, images.slots())
                             : source->uncompressed_level_bytes(row.source_level, images.slots());
      row.jod_at_swap = images.rendered_jod;
    }
    row.images = std::move(images);
  }
}

}  // namespace

LodTable build_lod_table(const Mesh& mesh, const LodTableOptions& o,
                         std::shared_ptr<CandidateSource> source) {
  const auto start = std::chrono::steady_clock::now();
  if (mesh.num_faces() == 0) throw std::runtime_error("mesh has no faces");
  check_options(o);
  LodTable table;
  table.source = source ? std::move(source) : std::shared_ptr<CandidateSource>(mesh_source(mesh));
  table.me = object_half_size(mesh);
  table.bounding_radius = 0.5 * mesh.bbox().diagonal();
  if (!(table.me > 0.0)) throw std::runtime_error("mesh has a degenerate bounding box");

  const std::vector<lod::LodLevel>& levels = table.source->build_levels(o.ratios, o.simplify);
  const std::unique_ptr<SwapJudge> judge = make_judge(mesh, o, *table.source, table.me);
  PlacedLevels placed = o.qp_auto ? place_auto_qp(o, *table.source, levels, *judge)
                                  : place_fixed_qp(o, *table.source, levels, *judge);
  table.levels = table_rows(o, table, placed, levels, *judge);
  if (o.size_images) size_images(o, table, placed);
  table.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return table;
}

nlohmann::json lod_json(const LodTable& table, const LodTableOptions& o) {
  auto opt = [](const std::optional<double>& v) {
    return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
  };
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json levels = nlohmann::json::array();
  for (const LodRow& r : table.levels) {
    levels.push_back(
        {{"level", r.level},
         {"ratio", r.ratio},
         {"faces", r.faces},
         {"vertices", r.vertices},
         {"bytes", r.bytes},
         {"file", r.file.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.file)},
         {"swap_distance", r.swap_distance},
         {"screen_fraction", opt(r.screen_fraction)},
         {"unity_transition_height", r.unity_transition_height},
         {"unreal_screen_size", r.unreal_screen_size},
         {"jod_at_swap", opt(r.jod_at_swap)},
         {"qp", r.qp ? nlohmann::json(r.qp) : nlohmann::json(nullptr)},
         {"budget", r.budget},
         {"msdm2", num(r.metrics.msdm2)},
         {"fmpd", num(r.metrics.fmpd)},
         {"appearance", num(r.metrics.appearance)},
         {"within_appearance_threshold",
          o.appearance_threshold
              ? nlohmann::json(appearance_within(r.metrics.appearance, o.appearance_threshold))
              : nlohmann::json(nullptr)},
         {"decided_by", r.decided_by},
         {"budget_reached", r.budget_reached},
         {"images", r.images ? level_images_json(*r.images) : nlohmann::json(nullptr)},
         {"images_judged", r.images ? nlohmann::json(r.images->judged) : nlohmann::json(nullptr)}});
  }
  nlohmann::json viewing = o.viewing.to_json(table.me);
  viewing["bounding_radius"] = table.bounding_radius;
  return {
      {"levels", levels},
      {"threshold", o.threshold},
      {"criterion", to_string(o.criterion)},
      {"metric", to_string(o.metric)},
      {"shading", o.shading ? nlohmann::json(metric::shading_name(*o.shading)) : nlohmann::json(nullptr)},
      {"appearance_threshold",
       o.appearance_threshold ? nlohmann::json(*o.appearance_threshold) : nlohmann::json(nullptr)},
      {"rendered", o.metric == MetricChoice::Cvvdp
                       ? nlohmann::json{{"views", o.rendered.views},
                                        {"display", o.viewing.display},
                                        {"samples_per_side", o.rendered.settings.samples_per_side},
                                        {"aggregate", "worst view"},
                                        {"swap_search", "grow x1.5 from the previous swap, then 5 halvings"}}
                       : nlohmann::json(nullptr)},
      {"distance_model", o.distance_model == retarget::DistanceModel::Fitted ? "fitted" : "paper"},
      {"viewing", viewing},
      {"seconds", table.seconds}};
}

nlohmann::json write_lod_dir(LodTable& table, const LodTableOptions& o, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create folder: " + ec.message());
  for (LodRow& r : table.levels) {
    r.file = "level_" + std::to_string(r.level) + ".glb";
    const std::string path = (std::filesystem::path(dir) / r.file).string();
    const auto* assets = dynamic_cast<const AssetSource*>(table.source.get());
    const ImageReplacements images = r.images ? r.images->slots() : ImageReplacements{};
    if (r.qp > 0) {
      codecs::EncodeOptions e = o.encode;
      e.qp = r.qp;
      if (assets)
        assets->write(r.source_level, e, path, images);
      else
        table.source->write(r.source_level, e, path);
    } else if (assets) {
      assets->write_uncompressed(r.source_level, path, images);
    } else {
      table.source->write_uncompressed(r.source_level, path);
    }
  }
  const nlohmann::json j = lod_json(table, o);
  write_file_atomically((std::filesystem::path(dir) / "lod.json").string(), j.dump(2) + "\n");
  return j;
}

}  // namespace jt::tuner
