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

namespace jt::tuner {

SwapCriterion parse_swap_criterion(const std::string& name) {
  if (name == "cumulative") return SwapCriterion::Cumulative;
  if (name == "step") return SwapCriterion::Step;
  throw std::runtime_error("unknown criterion '" + name + "' (expected cumulative or step)");
}

std::string to_string(SwapCriterion c) { return c == SwapCriterion::Cumulative ? "cumulative" : "step"; }

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// A level as it would ship: the decoded mesh when Draco-encoded (what the metrics must see), the
// level itself otherwise.
struct Shipped {
  Mesh mesh;
  std::size_t bytes = 0;
  int qp = 0;
};

Shipped ship(const CandidateSource& source, const lod::LodLevel& level, std::size_t index, int qp,
             const codecs::EncodeOptions& base) {
  Shipped s;
  if (qp <= 0) {
    s.mesh = level.mesh;
    s.bytes = source.uncompressed_level_bytes(index);
    return s;
  }
  codecs::EncodeOptions e = base;
  e.qp = qp;
  codecs::Encoded enc = source.encode(index, e);
  s.mesh = std::move(enc.decoded);
  s.bytes = enc.glb_bytes;
  s.qp = qp;
  return s;
}

struct DistanceNeed {
  double distance = 0.0;
  std::string metric;  // the metric that needed the largest distance
};

// The model's inverse over every (metric, type) pair a level uses: all of them must hold the
// budget, so the level needs the largest distance any of them needs.
class SwapModel {
 public:
  SwapModel(const LodTableOptions& o, double me) : o_(o), me_(me) {}

  DistanceNeed need(const MetricValues& v, retarget::CandidateKind kind, double budget) const {
    const retarget::TypeTable types;
    std::vector<std::string> type_names;
    if (kind != retarget::CandidateKind::Simplification) type_names.push_back(types.quantization);
    if (kind != retarget::CandidateKind::Quantization) type_names.push_back(types.simplification);
    DistanceNeed out;
    auto consider = [&](const char* metric, const char* label, double x) {
      if (!std::isfinite(x)) return;
      for (const auto& type : type_names) {
        const double d = retarget::min_distance_within_budget(
            metric, type, x, budget, me_, o_.viewing.fov_deg, o_.viewing.display_fov_deg, o_.distance_model);
        if (out.metric.empty() || d > out.distance) {
          out.distance = d;
          out.metric = label;
        }
      }
    };
    consider("MSDM2", "msdm2", v.msdm2);
    consider("FMPD", "fmpd", v.fmpd);
    return out;
  }

  double jod_at(const MetricValues& v, retarget::CandidateKind kind, double distance) const {
    return judge(v, kind, o_.viewing.at_distance(distance, me_), o_.distance_model).jod;
  }

 private:
  const LodTableOptions& o_;
  double me_;
};

}  // namespace

LodTable build_lod_table(const Mesh& mesh, const LodTableOptions& o,
                         std::shared_ptr<CandidateSource> source) {
  const auto start = std::chrono::steady_clock::now();
  if (mesh.num_faces() == 0) throw std::runtime_error("mesh has no faces");
  if (!(o.threshold > 0.0)) throw std::runtime_error("LOD threshold must be > 0");
  if (o.qp_auto && o.auto_qps.empty()) throw std::runtime_error("--qp auto needs qps to choose from");
  LodTable table;
  table.source = source ? std::move(source) : std::shared_ptr<CandidateSource>(mesh_source(mesh));
  table.me = object_half_size(mesh);
  table.bounding_radius = 0.5 * mesh.bbox().diagonal();
  if (!(table.me > 0.0)) throw std::runtime_error("mesh has a degenerate bounding box");
  const SwapModel model(o, table.me);
  const retarget::Viewing nearest = o.viewing.resolve(table.me);

  const std::vector<lod::LodLevel>& levels = table.source->build_levels(o.ratios, o.simplify);
  const std::size_t n = levels.size();
  std::vector<Shipped> shipped(n);
  std::vector<MetricValues> values(n);
  std::vector<double> distance(n, 0.0);
  std::vector<std::string> decided(n);
  check_appearance_threshold(o.appearance_threshold, o.shading);
  const ReferenceScorer original(mesh, o.metric, o.shading);

  auto kind_of = [&](std::size_t i, int qp) {
    if (levels[i].faces == mesh.num_faces()) return retarget::CandidateKind::Quantization;
    return qp > 0 ? retarget::CandidateKind::Both : retarget::CandidateKind::Simplification;
  };
  auto budget_of = [&](std::size_t i) {
    return o.criterion == SwapCriterion::Cumulative ? double(i) * o.threshold : o.threshold;
  };

  if (!o.qp_auto) {
    const int qp = o.qp.value_or(0);
    tbb::parallel_for(std::size_t(0), n,
                      [&](std::size_t i) { shipped[i] = ship(*table.source, levels[i], i, qp, o.encode); });
    // Step compares each level with the previous one as shipped; cumulative with the original.
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
      if (i == 0 || o.criterion == SwapCriterion::Cumulative)
        values[i] = original.measure(shipped[i].mesh);
      else
        values[i] = ReferenceScorer(shipped[i - 1].mesh, o.metric, o.shading).measure(shipped[i].mesh);
    });
    for (std::size_t i = 1; i < n; ++i) {
      const DistanceNeed need = model.need(values[i], kind_of(i, qp), budget_of(i));
      distance[i] = std::max(need.distance, distance[i - 1]);
      decided[i] = need.metric;
    }
  } else {
    // Level by level, because a level's reference (step) and its swap distance depend on the
    // previous level's choice.
    for (std::size_t i = 0; i < n; ++i) {
      std::unique_ptr<ReferenceScorer> previous;
      if (i > 0 && o.criterion == SwapCriterion::Step)
        previous = std::make_unique<ReferenceScorer>(shipped[i - 1].mesh, o.metric, o.shading);
      const ReferenceScorer& ref = previous ? *previous : original;
      std::vector<Shipped> tries(o.auto_qps.size());
      std::vector<MetricValues> scored(o.auto_qps.size());
      tbb::parallel_for(std::size_t(0), tries.size(), [&](std::size_t k) {
        tries[k] = ship(*table.source, levels[i], i, o.auto_qps[k], o.encode);
        scored[k] = ref.measure(tries[k].mesh);
      });
      // A qp is acceptable when the encoded level holds its budget where the plain level would
      // swap in, so encoding does not push the swap farther out; level 0 is held to δ at the
      // nearest viewing given. Without an acceptable qp, the one needing the least distance.
      double target = 0.0;
      if (i > 0) {
        const MetricValues plain = ref.measure(levels[i].mesh);
        target = std::max(model.need(plain, kind_of(i, 0), budget_of(i)).distance, distance[i - 1]);
      }
      std::size_t pick = tries.size(), fallback = 0;
      double fallback_cost = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < tries.size(); ++k) {
        const retarget::CandidateKind kind = kind_of(i, tries[k].qp);
        const double cost = i == 0 ? -judge(scored[k], kind, nearest, o.distance_model).jod
                                   : model.need(scored[k], kind, budget_of(i)).distance;
        const bool ok = (i == 0 ? cost <= o.threshold : cost <= target) &&
                        appearance_within(scored[k].appearance, o.appearance_threshold);
        if (ok && (pick == tries.size() || tries[k].bytes < tries[pick].bytes)) pick = k;
        if (cost < fallback_cost) {
          fallback_cost = cost;
          fallback = k;
        }
      }
      if (pick == tries.size()) pick = fallback;
      shipped[i] = std::move(tries[pick]);
      values[i] = scored[pick];
      if (i > 0) {
        const DistanceNeed need = model.need(values[i], kind_of(i, shipped[i].qp), budget_of(i));
        distance[i] = std::max(need.distance, distance[i - 1]);
        decided[i] = need.metric;
      }
    }
  }

  const double tan_half_fov = std::tan(0.5 * o.viewing.fov_deg * kDegToRad);
  for (std::size_t i = 0; i < n; ++i) {
    LodRow row;
    row.level = i;
    row.ratio = levels[i].ratio;
    row.faces = shipped[i].mesh.num_faces();
    row.vertices = shipped[i].mesh.num_vertices();
    row.qp = shipped[i].qp;
    row.bytes = shipped[i].bytes;
    row.metrics = values[i];
    row.budget = i == 0 ? o.threshold : budget_of(i);
    row.swap_distance = distance[i];
    row.decided_by = decided[i];
    const retarget::CandidateKind kind = kind_of(i, shipped[i].qp);
    if (i == 0) {
      // Level 0 is on screen from point-blank range; with a qp its JOD is stated at the nearest
      // viewing given (default the study's close view).
      row.jod_at_swap = shipped[i].qp > 0 ? judge(values[0], kind, nearest, o.distance_model).jod : 0.0;
    } else if (distance[i] > 0.0) {
      // Unity: object height (2·me) over the view's height at that distance; Unreal: the bounding
      // sphere's projected diameter over the screen height (its ComputeBoundsScreenSize).
      const double s = (table.me / distance[i]) / tan_half_fov;
      row.screen_fraction = s;
      row.unity_transition_height = std::min(1.0, s);
      row.unreal_screen_size = (table.bounding_radius / distance[i]) / tan_half_fov;
      row.jod_at_swap = model.jod_at(values[i], kind, distance[i]);
    }
    row.mesh = std::move(shipped[i].mesh);
    row.source_level = i;
    table.levels.push_back(std::move(row));
  }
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
    levels.push_back({{"level", r.level},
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
                      {"decided_by", r.decided_by}});
  }
  nlohmann::json viewing = o.viewing.to_json(table.me);
  viewing["bounding_radius"] = table.bounding_radius;
  return {{"levels", levels},
          {"threshold", o.threshold},
          {"criterion", to_string(o.criterion)},
          {"metric", to_string(o.metric)},
          {"shading", o.shading ? nlohmann::json(metric::shading_name(*o.shading)) : nlohmann::json(nullptr)},
          {"appearance_threshold",
           o.appearance_threshold ? nlohmann::json(*o.appearance_threshold) : nlohmann::json(nullptr)},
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
    if (r.qp > 0) {
      codecs::EncodeOptions e = o.encode;
      e.qp = r.qp;
      table.source->write(r.source_level, e, path);
    } else {
      table.source->write_uncompressed(r.source_level, path);
    }
  }
  const nlohmann::json j = lod_json(table, o);
  write_file_atomically((std::filesystem::path(dir) / "lod.json").string(), j.dump(2) + "\n");
  return j;
}

}  // namespace jt::tuner
