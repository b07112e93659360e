#include "retarget/study/power_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "retarget/study/levenberg_marquardt.h"

namespace jt::retarget {

double power_law(double a, double b, double x) { return x > 0 ? a * std::pow(x, b) : 0.0; }

PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("power-law fit: x and y differ in length");
  const std::size_t n = x.size();
  // Starting point: regression of log|y| on log x over rows where both are defined, with the sign
  // of a taken from the majority of y (JOD values are all <= 0).
  double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0, negative = 0, positive_x = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(x[i] >= 0) || !std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw std::invalid_argument("power-law fit: metric value " + std::to_string(x[i]) +
                                  " is negative or not finite");
    if (x[i] > 0) ++positive_x;
    if (y[i] < 0) ++negative;
    if (x[i] > 0 && y[i] != 0) {
      const double lx = std::log(x[i]), ly = std::log(std::fabs(y[i]));
      sx += lx;
      sy += ly;
      sxx += lx * lx;
      sxy += lx * ly;
      ++m;
    }
  }
  if (positive_x < 2)
    throw std::invalid_argument("power-law fit needs at least two rows with a metric value > 0");
  const double sign = 2 * negative >= static_cast<double>(n) ? -1.0 : 1.0;
  Eigen::VectorXd p0(2);
  const double var = sxx - (m > 0 ? sx * sx / m : 0);
  p0(1) = (m >= 2 && var > 0) ? (sxy - sx * sy / m) / var : 1.0;
  p0(0) = sign * (m > 0 ? std::exp((sy - p0(1) * sx) / m) : 1.0);
  auto residuals = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    r.resize(static_cast<Eigen::Index>(n));
    if (J) J->resize(static_cast<Eigen::Index>(n), 2);
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      const double xb = x[i] > 0 ? std::pow(x[i], p(1)) : 0.0;
      r(k) = p(0) * xb - y[i];
      if (J) {
        (*J)(k, 0) = xb;
        (*J)(k, 1) = x[i] > 0 ? p(0) * xb * std::log(x[i]) : 0.0;
      }
    }
  };
  const LmResult lm = levenberg_marquardt(residuals, p0);
  PowerLawFit fit;
  fit.a = lm.params(0);
  fit.b = lm.params(1);
  fit.n = n;
  fit.rmse = std::sqrt(lm.cost / static_cast<double>(n));
  fit.converged = lm.converged;
  return fit;
}

double fit_distance_exponent(const std::vector<double>& x, const std::vector<double>& y, double a, double b,
                             double ratio) {
  if (x.size() != y.size()) throw std::invalid_argument("distance-exponent fit: x and y differ in length");
  if (!(ratio > 0) || ratio == 1.0)
    throw std::invalid_argument("distance-exponent fit needs an angle ratio > 0 and != 1");
  double sp = 0, spp = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double p = power_law(a, b, x[i]);
    sp += p * y[i];
    spp += p * p;
  }
  const double k = spp > 0 ? sp / spp : 0.0;
  if (!(k > 0)) return std::numeric_limits<double>::quiet_NaN();
  return std::log(k) / std::log(ratio);
}

double power_law_rmse(const std::vector<double>& x, const std::vector<double>& y, double a, double b,
                      double scale) {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = scale * power_law(a, b, x[i]) - y[i];
    s += d * d;
  }
  return std::sqrt(s / static_cast<double>(x.size()));
}

std::vector<int> group_folds(const std::vector<std::string>& groups, int folds) {
  std::vector<std::string> distinct = groups;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::vector<int> fold(groups.size());
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const auto rank = std::lower_bound(distinct.begin(), distinct.end(), groups[i]) - distinct.begin();
    fold[i] = static_cast<int>(rank % folds);
  }
  return fold;
}

double cross_validated_rmse(const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<int>& fold) {
  if (x.size() != y.size() || fold.size() != x.size())
    throw std::invalid_argument("cross-validation: x, y and folds differ in length");
  const int folds = fold.empty() ? 0 : *std::max_element(fold.begin(), fold.end()) + 1;
  if (folds < 2) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  std::size_t counted = 0;
  std::vector<double> tx, ty;
  for (int f = 0; f < folds; ++f) {
    tx.clear();
    ty.clear();
    for (std::size_t i = 0; i < x.size(); ++i)
      if (fold[i] != f) {
        tx.push_back(x[i]);
        ty.push_back(y[i]);
      }
    PowerLawFit fit;
    try {
      fit = fit_power_law(tx, ty);
    } catch (const std::invalid_argument&) {
      return std::numeric_limits<double>::quiet_NaN();  // a training fold too small to fit
    }
    for (std::size_t i = 0; i < x.size(); ++i)
      if (fold[i] == f) {
        const double d = power_law(fit.a, fit.b, x[i]) - y[i];
        s += d * d;
        ++counted;
      }
  }
  return counted ? std::sqrt(s / static_cast<double>(counted)) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace jt::retarget
