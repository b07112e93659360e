// How well a metric's values predict subjective scores, as the metric-comparison papers report it
// (Lavoue & Corsini 2010, Tables 2-3): Pearson correlation after fitting the cumulative-Gaussian
// psychometric curve from metric to score (their eq. 13), and Spearman and Kendall rank
// correlations, over all pairs and per reference object.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "retarget/study/statistics.h"

namespace jt::retarget {

// One scored pair: which reference object the test mesh was made from, the metric's value on the
// pair and the observers' score.
struct EvaluationSample {
  std::string object;
  double value = 0.0;
  double score = 0.0;
};

struct Correlations {
  std::size_t n = 0;
  // Pearson of the fitted curve's predictions against the scores; NaN when the fit is undefined
  // (fewer than 3 pairs, constant scores).
  double pearson = 0.0;
  // Of the raw metric values against the scores, signed: negative when larger metric values go with
  // lower scores (a quality score rather than an impairment score). The fit does not change ranks.
  double spearman = 0.0;
  double kendall = 0.0;
  SigmoidFit fit;
};

struct MetricEvaluation {
  Correlations overall;
  // Per reference object, in order of first appearance.
  std::vector<std::pair<std::string, Correlations>> per_object;
};

Correlations correlate(const std::vector<double>& values, const std::vector<double>& scores);

// Throws std::invalid_argument on a non-finite value or score (the caller decides what to skip).
MetricEvaluation evaluate_metric(const std::vector<EvaluationSample>& samples);

}  // namespace jt::retarget
