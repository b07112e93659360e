#include "retarget/study/subjective_study.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "core/mesh_io.h"
#include "retarget/study/metric_evaluation_csv.h"

namespace jt::retarget {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> object_names(const std::vector<EvaluationRow>& rows) {
  std::map<std::string, std::string> path_of_stem;
  bool clash = false;
  for (const auto& r : rows) {
    const std::string stem = fs::path(r.reference).stem().string();
    const auto [it, added] = path_of_stem.emplace(stem, r.reference);
    if (!added && it->second != r.reference) clash = true;
  }
  std::vector<std::string> names;
  for (const auto& r : rows) names.push_back(clash ? r.reference : fs::path(r.reference).stem().string());
  return names;
}

// The meshes of the CSV, each loaded once however many rows name it.
class MeshCache {
 public:
  explicit MeshCache(std::vector<Mesh>& meshes) : meshes_(meshes) {}
  std::size_t get(const fs::path& path, const std::string& where) {
    const std::string key = path.lexically_normal().string();
    const auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    try {
      meshes_.push_back(load_mesh(key).mesh);
    } catch (const std::exception& e) {
      throw std::runtime_error(where + ": " + e.what());
    }
    return index_.emplace(key, meshes_.size() - 1).first->second;
  }

 private:
  std::map<std::string, std::size_t> index_;
  std::vector<Mesh>& meshes_;
};

}  // namespace

Study load_study(const std::string& csv) {
  Study study;
  study.csv = csv;
  const std::vector<EvaluationRow> rows = read_evaluation_csv(csv);
  study.rows = rows.size();
  const fs::path base = fs::path(csv).parent_path();
  const std::vector<std::string> objects = object_names(rows);
  const auto resolve = [&base](const std::string& p) {
    return fs::path(p).is_absolute() ? fs::path(p) : base / p;
  };
  MeshCache cache(study.meshes);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const std::string where = csv + ": line " + std::to_string(r.line);
    const std::size_t ref = cache.get(resolve(r.reference), where);
    const std::size_t test = cache.get(resolve(r.test), where);
    study.pairs.push_back({r.line, ref, test, objects[i], r.score});
  }
  return study;
}

MetricOutcome evaluate_on_study(const Study& study, const PairScorer& score) {
  MetricOutcome out;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<EvaluationSample> samples;
  auto skip = [&out](const std::string& reason) {
    ++out.skipped;
    for (auto& [r, count] : out.reasons)
      if (r == reason) {
        ++count;
        return;
      }
    out.reasons.emplace_back(reason, 1);
  };
  for (std::size_t i = 0; i < study.pairs.size(); ++i) {
    const StudyPair& p = study.pairs[i];
    PairScore s;
    try {
      s = score(p, i);
    } catch (const std::exception& e) {
      throw std::runtime_error(study.csv + ": line " + std::to_string(p.line) + ": " + e.what());
    }
    if (!s.skip.empty())
      skip(s.skip);
    else if (std::isfinite(s.value))
      samples.push_back({p.object, s.value, p.score});
    else
      skip("non-finite metric value");
  }
  out.evaluation = evaluate_metric(samples);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void require_some_scored(const Study& study, const std::vector<MetricOutcome>& outcomes) {
  for (const MetricOutcome& m : outcomes)
    if (m.evaluation.overall.n > 0) return;
  std::string why;
  for (const MetricOutcome& m : outcomes)
    for (const auto& [reason, count] : m.reasons) why += (why.empty() ? "" : "; ") + reason;
  throw std::invalid_argument(study.csv + ": no chosen metric could score any row (" + why + ")");
}

nlohmann::json to_json(const Correlations& c) {
  return {{"n", c.n},
          {"pearson", c.pearson},
          {"spearman", c.spearman},
          {"kendall", c.kendall},
          {"fit", {{"a", c.fit.a}, {"b", c.fit.b}, {"converged", c.fit.converged}, {"rmse", c.fit.rmse}}}};
}

nlohmann::json to_json(const MetricOutcome& m) {
  nlohmann::json per = nlohmann::json::object();
  for (const auto& [name, c] : m.evaluation.per_object) per[name] = to_json(c);
  nlohmann::json reasons = nlohmann::json::object();
  for (const auto& [reason, count] : m.reasons) reasons[reason] = count;
  return {{"overall", to_json(m.evaluation.overall)},
          {"per_object", per},
          {"skipped", m.skipped},
          {"skipped_reasons", reasons},
          {"seconds", m.seconds}};
}

}  // namespace jt::retarget
