// Least-squares fits of the retargeting model Y = a * X^b and of its distance exponent c, and the
// grouped cross-validation that estimates how well they predict meshes they were not fitted on.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace jt::retarget {

struct PowerLawFit {
  double a = 0, b = 0;
  double rmse = 0;
  std::size_t n = 0;
  bool converged = false;
};

// Minimises sum (a * x^b - y)^2 by Levenberg-Marquardt, started from the log-log regression.
// x must be >= 0 (x = 0 predicts 0). Throws std::invalid_argument with fewer than two points
// with x > 0 or a negative x.
PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

double power_law(double a, double b, double x);

// With a and b fixed, the c minimising sum ((ratio^c) * a * x^b - y)^2 for rows all seen at
// angle ratio `ratio` = theta / theta_ref (!= 1). It is closed form: the best scale k = ratio^c is
// a linear least-squares coefficient. NaN when the best scale is not positive (the far data do
// not follow the close-range model at all).
double fit_distance_exponent(const std::vector<double>& x, const std::vector<double>& y, double a, double b,
                             double ratio);

// RMSE of (scale * a * x^b) against y.
double power_law_rmse(const std::vector<double>& x, const std::vector<double>& y, double a, double b,
                      double scale = 1.0);

// Fold of each row: the distinct `groups` values, sorted, are dealt round-robin into `folds`
// folds, so every row of one group (e.g. one base mesh) is held out together.
std::vector<int> group_folds(const std::vector<std::string>& groups, int folds);
// RMSE over all rows of predictions from fits that did not see the row's fold.
double cross_validated_rmse(const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<int>& fold);

}  // namespace jt::retarget
