#include "retarget/study/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "retarget/study/levenberg_marquardt.h"

namespace jt::retarget {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
}

void check_same_length(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw std::invalid_argument("correlation of columns of different lengths (" + std::to_string(x.size()) +
                                " and " + std::to_string(y.size()) + ")");
}

// Number of pairs tied within runs of equal values of an already sorted sequence.
template <class Equal>
double tied_pairs(std::size_t n, Equal equal) {
  double ties = 0, run = 1;
  for (std::size_t i = 1; i <= n; ++i) {
    if (i < n && equal(i - 1, i)) {
      ++run;
    } else {
      ties += run * (run - 1) / 2;
      run = 1;
    }
  }
  return ties;
}

}  // namespace

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  check_same_length(x, y);
  const std::size_t n = x.size();
  if (n < 2) return kNaN;
  // Two passes (means first) keep the sums of products free of the cancellation a one-pass formula has.
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - mx, dy = y[i] - my;
    sxy += dx * dy;
    sxx += dx * dx;
    syy += dy * dy;
  }
  if (sxx <= 0 || syy <= 0) return kNaN;
  return sxy / std::sqrt(sxx * syy);
}

std::vector<double> average_ranks(const std::vector<double>& v) {
  const std::size_t n = v.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> ranks(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && v[order[j]] == v[order[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k) ranks[order[k]] = rank;
    i = j;
  }
  return ranks;
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  check_same_length(x, y);
  if (!all_finite(x) || !all_finite(y)) return kNaN;
  return pearson(average_ranks(x), average_ranks(y));
}

double kendall_tau_b(const std::vector<double>& x, const std::vector<double>& y) {
  check_same_length(x, y);
  const std::size_t n = x.size();
  if (n < 2 || !all_finite(x) || !all_finite(y)) return kNaN;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return x[a] < x[b] || (x[a] == x[b] && y[a] < y[b]); });
  const double ties_x =
      tied_pairs(n, [&](std::size_t i, std::size_t j) { return x[order[i]] == x[order[j]]; });
  const double ties_xy = tied_pairs(n, [&](std::size_t i, std::size_t j) {
    return x[order[i]] == x[order[j]] && y[order[i]] == y[order[j]];
  });
  // Bottom-up merge sort on y counts the discordant pairs as the inversions it undoes; equal y
  // values are not inversions because the merge takes from the left run first.
  std::vector<double> a(n), buf(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = y[order[i]];
  double swaps = 0;
  for (std::size_t width = 1; width < n; width *= 2) {
    for (std::size_t lo = 0; lo < n; lo += 2 * width) {
      const std::size_t mid = std::min(lo + width, n), hi = std::min(lo + 2 * width, n);
      std::size_t i = lo, j = mid, k = lo;
      while (i < mid && j < hi) {
        if (a[i] <= a[j]) {
          buf[k++] = a[i++];
        } else {
          swaps += static_cast<double>(mid - i);
          buf[k++] = a[j++];
        }
      }
      while (i < mid) buf[k++] = a[i++];
      while (j < hi) buf[k++] = a[j++];
    }
    a.swap(buf);
  }
  const double ties_y = tied_pairs(n, [&](std::size_t i, std::size_t j) { return a[i] == a[j]; });
  const double pairs = static_cast<double>(n) * static_cast<double>(n - 1) / 2;
  const double denom = std::sqrt((pairs - ties_x) * (pairs - ties_y));
  if (!(denom > 0)) return kNaN;
  return (pairs - ties_x - ties_y + ties_xy - 2 * swaps) / denom;
}

double rmse(const std::vector<double>& predicted, const std::vector<double>& observed) {
  check_same_length(predicted, observed);
  if (predicted.empty()) return kNaN;
  double s = 0;
  for (std::size_t i = 0; i < predicted.size(); ++i)
    s += (predicted[i] - observed[i]) * (predicted[i] - observed[i]);
  return std::sqrt(s / static_cast<double>(predicted.size()));
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double normal_quantile(double p) {
  if (!(p > 0 && p < 1))
    return p == 0 ? -std::numeric_limits<double>::infinity()
                  : (p == 1 ? std::numeric_limits<double>::infinity() : kNaN);
  // Bisection on the CDF: slow next to a rational approximation, but exact to the last bits and
  // only used for starting values and constants.
  double lo = -40, hi = 40;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * std::max(1.0, std::fabs(lo)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (normal_cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double SigmoidFit::operator()(double x) const {
  const double u = a + b * x;
  const double shape = kind == SigmoidKind::Psychometric ? 1.0 - normal_cdf(u) : 1.0 / (1.0 + std::exp(u));
  return lo + (hi - lo) * shape;
}

SigmoidFit fit_sigmoid(const std::vector<double>& x, const std::vector<double>& y, SigmoidKind kind) {
  check_same_length(x, y);
  SigmoidFit fit;
  fit.kind = kind;
  fit.rmse = kNaN;
  if (x.size() < 3 || !all_finite(x) || !all_finite(y)) return fit;
  fit.lo = *std::min_element(y.begin(), y.end());
  fit.hi = *std::max_element(y.begin(), y.end());
  const double range = fit.hi - fit.lo;
  if (!(range > 0)) return fit;
  // Start from the straight line through the linearised scores (probit or logit of the scores
  // rescaled to (0,1)), which is exact when the data lie on a sigmoid.
  const std::size_t n = x.size();
  double sx = 0, sz = 0, sxx = 0, sxz = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = std::clamp((y[i] - fit.lo) / range, 0.02, 0.98);
    const double z = kind == SigmoidKind::Psychometric ? normal_quantile(1.0 - u) : std::log(1.0 / u - 1.0);
    sx += x[i];
    sz += z;
    sxx += x[i] * x[i];
    sxz += x[i] * z;
  }
  const double dn = static_cast<double>(n);
  const double var = sxx - sx * sx / dn;
  Eigen::VectorXd p0(2);
  p0(1) = var > 0 ? (sxz - sx * sz / dn) / var : 0.0;
  p0(0) = (sz - p0(1) * sx) / dn;
  const SigmoidFit shape = fit;
  auto residuals = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    SigmoidFit s = shape;
    s.a = p(0);
    s.b = p(1);
    r.resize(static_cast<Eigen::Index>(n));
    if (J) J->resize(static_cast<Eigen::Index>(n), 2);
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      r(k) = s(x[i]) - y[i];
      if (!J) continue;
      const double u = s.a + s.b * x[i];
      double d;  // d(prediction)/du
      if (kind == SigmoidKind::Psychometric) {
        d = -range * std::exp(-0.5 * u * u) / std::sqrt(2 * M_PI);
      } else {
        const double l = 1.0 / (1.0 + std::exp(u));
        d = -range * l * (1.0 - l);
      }
      (*J)(k, 0) = d;
      (*J)(k, 1) = d * x[i];
    }
  };
  // Least squares on a sigmoid has local minima: with heavy-tailed metric values (a few pairs far
  // out) the linearised start can settle on a nearly flat curve (rmse several times the best one).
  // So LM also starts from sigmoids centred at x's quantiles with slopes spanning x's spread, in both
  // directions, and the lowest cost wins.
  LmResult lm = levenberg_marquardt(residuals, p0);
  std::vector<double> sorted = x;
  std::sort(sorted.begin(), sorted.end());
  const auto quantile = [&sorted](double q) {
    return sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5)];
  };
  const double spread = quantile(0.9) - quantile(0.1);
  if (spread > 0) {
    for (double q : {0.1, 0.25, 0.5, 0.75, 0.9})
      for (double slope : {-10.0, -3.0, -1.0, 1.0, 3.0, 10.0}) {
        Eigen::VectorXd start(2);
        start(1) = slope / spread;
        start(0) = -start(1) * quantile(q);
        const LmResult candidate = levenberg_marquardt(residuals, start);
        if (candidate.cost < lm.cost) lm = candidate;
      }
  }
  fit.a = lm.params(0);
  fit.b = lm.params(1);
  fit.converged = lm.converged;
  fit.rmse = std::sqrt(lm.cost / dn);
  return fit;
}

Roc roc_curve(const std::vector<double>& scores, const std::vector<bool>& positive,
              const std::vector<double>& weights) {
  const std::size_t n = scores.size();
  if (positive.size() != n || (!weights.empty() && weights.size() != n))
    throw std::invalid_argument("ROC: scores, labels and weights differ in length");
  if (!all_finite(scores)) throw std::invalid_argument("ROC: a score is NaN or infinite");
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] > scores[b]; });
  double total_pos = 0, total_neg = 0;
  for (std::size_t i = 0; i < n; ++i)
    (positive[i] ? total_pos : total_neg) += weights.empty() ? 1.0 : weights[i];
  Roc roc;
  roc.points.push_back({std::numeric_limits<double>::infinity(), 0, 0});
  if (!(total_pos > 0) || !(total_neg > 0)) {
    roc.auc = kNaN;
    return roc;
  }
  double tp = 0, fp = 0, area = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    const double prev_tp = tp, prev_fp = fp;
    // All samples with the same score cross the threshold together: that is one diagonal step,
    // which is what makes tied positive/negative pairs count one half.
    while (j < n && scores[order[j]] == scores[order[i]]) {
      const double w = weights.empty() ? 1.0 : weights[order[j]];
      (positive[order[j]] ? tp : fp) += w;
      ++j;
    }
    area += (fp - prev_fp) * (tp + prev_tp) / 2;
    roc.points.push_back({scores[order[i]], fp / total_neg, tp / total_pos});
    i = j;
  }
  roc.auc = area / (total_pos * total_neg);
  return roc;
}

}  // namespace jt::retarget
