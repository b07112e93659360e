// A subjective-score study as `jodtune evaluate` scores it: the (reference, test, score) rows of its
// CSV (metric_evaluation_csv.h), each mesh loaded once however many rows name it, and how well a
// metric's values on those pairs predict the scores (metric_evaluation.h). The metric itself is
// the caller's: only its values come in, so retarget does not depend on metric.
#pragma once

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh.h"
#include "retarget/study/metric_evaluation.h"

namespace jt::retarget {

struct StudyPair {
  std::size_t line = 0;                 // of the CSV
  std::size_t reference = 0, test = 0;  // indices into Study::meshes
  std::string object;                   // the reference object the row belongs to
  double score = 0.0;
};

struct Study {
  std::string csv;
  std::size_t rows = 0;
  std::vector<Mesh> meshes;
  std::vector<StudyPair> pairs;  // one per row, in file order
};

// Mesh paths are relative to the CSV's folder unless absolute. Reference objects are named by file
// stem, as the papers' tables name them, unless two different reference files share a stem. Throws
// std::runtime_error "CSV: line N: ..." for a mesh that cannot be loaded.
Study load_study(const std::string& csv);

// A metric's value on one pair, or why it cannot score the pair (a non-empty `skip`).
struct PairScore {
  double value = 0.0;
  std::string skip;
};
// Called once per pair, with the pair's index in Study::pairs.
using PairScorer = std::function<PairScore(const StudyPair& pair, std::size_t index)>;

struct MetricOutcome {
  MetricEvaluation evaluation;
  std::size_t skipped = 0;
  std::vector<std::pair<std::string, std::size_t>> reasons;  // distinct reason, rows
  double seconds = 0.0;
};

// Scores the pairs one after another (metrics parallelise inside, and not every metric promises to
// be safe to run concurrently with itself); a non-finite value is skipped. An exception from the
// scorer is rethrown as std::runtime_error "CSV: line N: what".
MetricOutcome evaluate_on_study(const Study& study, const PairScorer& score);

// Throws std::invalid_argument naming the CSV and every skip reason when no outcome scored a row.
void require_some_scored(const Study& study, const std::vector<MetricOutcome>& outcomes);

nlohmann::json to_json(const Correlations& c);
// {overall, per_object, skipped, skipped_reasons, seconds}
nlohmann::json to_json(const MetricOutcome& outcome);

}  // namespace jt::retarget
