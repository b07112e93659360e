#include "retarget/study/metric_evaluation.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace jt::retarget {

Correlations correlate(const std::vector<double>& values, const std::vector<double>& scores) {
  Correlations c;
  c.n = values.size();
  c.spearman = spearman(values, scores);
  c.kendall = kendall_tau_b(values, scores);
  c.fit = fit_sigmoid(values, scores, SigmoidKind::Psychometric);
  c.pearson = std::numeric_limits<double>::quiet_NaN();
  // An undefined fit (NaN rmse) has parameters that mean nothing; an unconverged one is still the
  // best curve found and is reported with its flag.
  if (std::isfinite(c.fit.rmse)) {
    std::vector<double> predicted(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) predicted[i] = c.fit(values[i]);
    c.pearson = pearson(predicted, scores);
  }
  return c;
}

MetricEvaluation evaluate_metric(const std::vector<EvaluationSample>& samples) {
  std::vector<double> values, scores;
  values.reserve(samples.size());
  scores.reserve(samples.size());
  std::unordered_map<std::string, std::size_t> group_of;
  std::vector<std::string> names;
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const EvaluationSample& s = samples[i];
    if (!std::isfinite(s.value) || !std::isfinite(s.score))
      throw std::invalid_argument("evaluation: sample " + std::to_string(i + 1) + " (" + s.object +
                                  ") has a non-finite metric value or score");
    values.push_back(s.value);
    scores.push_back(s.score);
    const auto [it, added] = group_of.emplace(s.object, groups.size());
    if (added) {
      names.push_back(s.object);
      groups.emplace_back();
    }
    groups[it->second].push_back(i);
  }
  MetricEvaluation e;
  e.overall = correlate(values, scores);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::vector<double> x, y;
    for (std::size_t i : groups[g]) {
      x.push_back(values[i]);
      y.push_back(scores[i]);
    }
    e.per_object.emplace_back(names[g], correlate(x, y));
  }
  return e;
}

}  // namespace jt::retarget
