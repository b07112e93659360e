// Choosing the cheapest candidate within a JOD budget over a grid of (QEM level × Draco qp),
// against an abstract evaluator so the search is testable without meshes.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tuner/defaults.h"

namespace jt::tuner {

// One grid point: levels are ordered finest (ratio 1) to coarsest, qps ascending.
struct GridIndex {
  std::size_t level = 0;
  std::size_t qp_index = 0;
  bool operator==(const GridIndex& o) const { return level == o.level && qp_index == o.qp_index; }
};

// What the search asks about candidates. bytes() must be cheap (the encoded size is known before
// any metric runs); evaluate() is the expensive part, so implementations score a batch in parallel.
class CandidateEvaluator {
 public:
  virtual ~CandidateEvaluator() = default;
  virtual std::size_t num_levels() const = 0;
  virtual std::size_t num_qps() const = 0;
  virtual std::size_t bytes(const GridIndex& c) const = 0;
  // The predicted JOD (≤ 0, 0 = indistinguishable) of each candidate, in the batch's order.
  virtual std::vector<double> evaluate(const std::vector<GridIndex>& batch) = 0;
  // The raw appearance error of a candidate evaluate() has scored, NaN when not computed. Asked
  // only when SearchOptions::appearance_threshold is set.
  virtual double appearance(const GridIndex&) const { return std::numeric_limits<double>::quiet_NaN(); }
};

enum class SearchMode { Smart, Exhaustive };
SearchMode parse_search_mode(const std::string& name);  // "smart" | "exhaustive"
std::string to_string(SearchMode mode);

struct SearchOptions {
  // The three JOD settings positionally, so {mode, threshold, margin} stays valid with the
  // appearance fields after them left at their defaults.
  SearchOptions(SearchMode mode_ = SearchMode::Smart, double threshold_ = kJodThreshold, double margin_ = 0.1)
      : mode(mode_), threshold(threshold_), margin(margin_) {}
  SearchMode mode = SearchMode::Smart;
  double threshold = kJodThreshold;  // within budget ⇔ JOD ≥ −threshold
  // Slack of the monotonicity assumption, in JOD. Smart search only infers "fails" from a point that
  // fails by more than this, and a pair of evaluated points that breaks monotonicity by more than
  // this switches both their levels to exhaustive evaluation. Metric noise between neighbouring qps
  // is a few hundredths of a JOD on the shared meshes; 0.1 leaves room for it.
  double margin = 0.1;
  // A second budget on the raw appearance error: a candidate passes only when its error is ≤ this
  // as well. The smart search assumes it is monotone in the same order as the JOD (finer level and
  // more bits never look worse), checks that like the JOD, and falls back the same way; the
  // flat/Phong ranking inversions of the appearance paper are between a simplified and a quantized
  // candidate, which that order does not compare, so they do not break it.
  std::optional<double> appearance_threshold;
  // The appearance error's slack, as a fraction of appearance_threshold (its units are squared
  // colour distances, with no fixed scale to state an absolute slack in).
  double appearance_margin = 0.1;
};

// A pair of evaluated candidates where the coarser/lower-qp one scored better than the finer/higher
// one by more than the margin.
// On the appearance error (appearance = true) the comparison is the other way round: the
// coarser/lower-qp one had the smaller error by more than the appearance margin.
struct MonotonicityViolation {
  GridIndex worse_expected, better_expected;
  double jod_worse_expected, jod_better_expected;
  bool appearance = false;
  double appearance_worse_expected = std::numeric_limits<double>::quiet_NaN();
  double appearance_better_expected = std::numeric_limits<double>::quiet_NaN();
};

struct SearchResult {
  // The cheapest candidate within budget (ties: better JOD, then finer level, then lower qp), or
  // none when no evaluated candidate is within budget.
  std::optional<GridIndex> chosen;
  // When nothing is within budget: the evaluated candidate with the best JOD (ties: fewer bytes).
  std::optional<GridIndex> best_effort;
  std::vector<GridIndex> evaluated;  // every candidate scored, in evaluation order
  std::vector<double> jods;          // their JODs
  std::vector<double> appearances;   // their appearance errors (NaN unless there is a threshold)
  std::vector<MonotonicityViolation> violations;
  std::vector<std::size_t> exhaustive_levels;  // levels smart search fell back to exhaustive on
  std::size_t rounds = 0;                      // evaluate() calls
};

SearchResult search(CandidateEvaluator& evaluator, const SearchOptions& options);

// The one budget rule (search, the grid's records, tune, rd, lod's --qp auto): JOD >= -threshold
// and, with an appearance threshold, an appearance error no larger than it (NaN is not).
bool within_budget(double jod, double appearance, double threshold,
                   const std::optional<double>& appearance_threshold);

// The tie-break rule on its own, for callers that rank candidates themselves (reports, tests).
// True when a should be chosen over b; both are within budget.
bool cheaper_candidate(std::size_t bytes_a, double jod_a, const GridIndex& a, std::size_t bytes_b,
                       double jod_b, const GridIndex& b);

// The one choice among scored candidates (search and tune): the cheapest within budget
// (cheaper_candidate's ties), or with none within budget the best JOD (ties: fewer bytes).
struct ScoredCandidate {
  GridIndex index;
  std::size_t bytes = 0;
  double jod = 0.0;
  bool within_budget = false;
};
struct Choice {
  std::size_t position = 0;  // into the candidates given
  bool within_budget = false;
};
std::optional<Choice> choose(const std::vector<ScoredCandidate>& candidates);  // nullopt: none given

}  // namespace jt::tuner
