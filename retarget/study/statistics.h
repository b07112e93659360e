// Correlations, psychometric fits and ROC analysis used to evaluate metrics against subjective data
// (Lavoué & Corsini 2010 eq. 13; Guo et al. 2015 section 5.1) and by `jodtune fit` / `jodtune stats`.
// Undefined results (fewer than two points, a constant column) are NaN, never an exception;
// columns of different lengths are a caller bug and throw std::invalid_argument.
#pragma once

#include <cstddef>
#include <vector>

namespace jt::retarget {

double pearson(const std::vector<double>& x, const std::vector<double>& y);
// Ranks 1..n, tied values get the average of the ranks they span.
std::vector<double> average_ranks(const std::vector<double>& v);
// Pearson of the average ranks.
double spearman(const std::vector<double>& x, const std::vector<double>& y);
// Kendall's tau-b (tie-corrected), O(n log n) by Knight's merge-sort algorithm.
double kendall_tau_b(const std::vector<double>& x, const std::vector<double>& y);
double rmse(const std::vector<double>& predicted, const std::vector<double>& observed);

// Standard normal CDF and its inverse (p in (0,1)).
double normal_cdf(double z);
double normal_quantile(double p);

// A sigmoid from metric value to subjective score, spanning the observed score range [lo, hi]:
// psychometric (eq. 13): lo + (hi - lo) * (1 - Phi(a + b x)); logistic: lo + (hi - lo) / (1 + e^(a + b x)).
enum class SigmoidKind { Psychometric, Logistic };
struct SigmoidFit {
  SigmoidKind kind = SigmoidKind::Psychometric;
  double a = 0, b = 0, lo = 0, hi = 1;
  double rmse = 0;
  bool converged = false;
  double operator()(double x) const;
};
// Least-squares fit of a and b (Levenberg-Marquardt) with lo/hi set to the range of y.
SigmoidFit fit_sigmoid(const std::vector<double>& x, const std::vector<double>& y, SigmoidKind kind);

struct RocPoint {
  double threshold;  // scores >= threshold are called positive
  double fpr, tpr;
};
struct Roc {
  std::vector<RocPoint> points;  // from (0,0) to (1,1), one point per distinct score
  double auc = 0;                // trapezoidal area; ties between classes count one half
};
// ROC of `scores` against binary `positive` labels; `weights` (optional, same length) lets one
// balance objects of different sizes as Guo et al. do by duplicating vertices. Throws
// std::invalid_argument on mismatched lengths or a non-finite score; AUC is NaN without both classes.
Roc roc_curve(const std::vector<double>& scores, const std::vector<bool>& positive,
              const std::vector<double>& weights = {});

}  // namespace jt::retarget
