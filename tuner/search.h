// Choosing the cheapest candidate within a JOD budget over a grid of (QEM level × Draco qp),
// against an abstract evaluator so the search is testable without meshes.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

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
};

enum class SearchMode { Smart, Exhaustive };
SearchMode parse_search_mode(const std::string& name);  // "smart" | "exhaustive"
std::string to_string(SearchMode mode);

struct SearchOptions {
  SearchMode mode = SearchMode::Smart;
  double threshold = 1.0;  // within budget ⇔ JOD ≥ −threshold
  // Slack of the monotonicity assumption, in JOD. Smart search only infers "fails" from a point that
  // fails by more than this, and a pair of evaluated points that breaks monotonicity by more than
  // this switches both their levels to exhaustive evaluation. Metric noise between neighbouring qps
  // is a few hundredths of a JOD on the shared meshes; 0.1 leaves room for it.
  double margin = 0.1;
};

// A pair of evaluated candidates where the coarser/lower-qp one scored better than the finer/higher
// one by more than the margin.
struct MonotonicityViolation {
  GridIndex worse_expected, better_expected;
  double jod_worse_expected, jod_better_expected;
};

struct SearchResult {
  // The cheapest candidate within budget (ties: better JOD, then finer level, then lower qp), or
  // none when no evaluated candidate is within budget.
  std::optional<GridIndex> chosen;
  // When nothing is within budget: the evaluated candidate with the best JOD (ties: fewer bytes).
  std::optional<GridIndex> best_effort;
  std::vector<GridIndex> evaluated;  // every candidate scored, in evaluation order
  std::vector<double> jods;          // their JODs
  std::vector<MonotonicityViolation> violations;
  std::vector<std::size_t> exhaustive_levels;  // levels smart search fell back to exhaustive on
  std::size_t rounds = 0;                      // evaluate() calls
};

SearchResult search(CandidateEvaluator& evaluator, const SearchOptions& options);

// The tie-break rule on its own, for callers that rank candidates themselves (reports, tests).
// True when a should be chosen over b; both are within budget.
bool cheaper_candidate(std::size_t bytes_a, double jod_a, const GridIndex& a, std::size_t bytes_b,
                       double jod_b, const GridIndex& b);

}  // namespace jt::tuner
