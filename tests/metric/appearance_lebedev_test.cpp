// The Lebedev tables are typed-in published constants: these tests are what shows they are right.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "metric/appearance/appearance_directional.h"
#include "metric/appearance/lebedev.h"

namespace {

using jt::metric::lebedev_point_counts;
using jt::metric::lebedev_rule;
using jt::metric::SphereRule;

// (n − 1)!! with (−1)!! = 1.
double double_factorial(int n) {
  double r = 1.0;
  for (int k = n; k > 1; k -= 2) r *= k;
  return r;
}

// Mean of x^i y^j z^k over the unit sphere: 0 unless every exponent is even, else
// (i−1)!!(j−1)!!(k−1)!! / (i+j+k+1)!!.
double sphere_mean(int i, int j, int k) {
  if (i % 2 || j % 2 || k % 2) return 0.0;
  return double_factorial(i - 1) * double_factorial(j - 1) * double_factorial(k - 1) /
         double_factorial(i + j + k + 1);
}

double rule_mean(const SphereRule& r, int i, int j, int k) {
  double sum = 0.0;
  for (std::size_t p = 0; p < r.directions.size(); ++p) {
    const auto& d = r.directions[p];
    sum += r.weights[p] * std::pow(d.x(), i) * std::pow(d.y(), j) * std::pow(d.z(), k);
  }
  return sum;
}

// The largest error over all monomials of total degree exactly n.
double worst_error_at_degree(const SphereRule& r, int n) {
  double worst = 0.0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const int k = n - i - j;
      worst = std::max(worst, std::abs(rule_mean(r, i, j, k) - sphere_mean(i, j, k)));
    }
  return worst;
}

TEST(Lebedev, OffersTheRulesTheMetricNeeds) {
  const auto counts = lebedev_point_counts();
  for (int n : {26, 50, 110}) EXPECT_NE(std::find(counts.begin(), counts.end(), n), counts.end()) << n;
  EXPECT_EQ(lebedev_rule(26).degree, 7);
  EXPECT_EQ(lebedev_rule(50).degree, 11);
  EXPECT_EQ(lebedev_rule(110).degree, 17);
  EXPECT_THROW(lebedev_rule(27), std::invalid_argument);
}

TEST(Lebedev, PointsAreDistinctUnitVectorsAndWeightsSumToOne) {
  for (int n : lebedev_point_counts()) {
    const SphereRule& r = lebedev_rule(n);
    ASSERT_EQ(r.directions.size(), static_cast<std::size_t>(n));
    ASSERT_EQ(r.weights.size(), static_cast<std::size_t>(n));
    double sum = 0.0;
    for (double w : r.weights) sum += w;
    EXPECT_NEAR(sum, 1.0, 1e-14) << n << " points";
    for (std::size_t p = 0; p < r.directions.size(); ++p) {
      EXPECT_NEAR(r.directions[p].norm(), 1.0, 1e-15);
      for (std::size_t q = 0; q < p; ++q) EXPECT_GT((r.directions[p] - r.directions[q]).norm(), 1e-3);
    }
  }
}

TEST(Lebedev, EachRuleIsExactUpToItsDegree) {
  for (int n : lebedev_point_counts()) {
    const SphereRule& r = lebedev_rule(n);
    for (int d = 0; d <= r.degree; ++d)
      EXPECT_LT(worst_error_at_degree(r, d), 1e-14) << n << " points, degree " << d;
  }
}

TEST(Lebedev, NoRuleIsExactBeyondItsDegree) {
  // What makes the test above able to fail: one degree more and every rule is visibly wrong.
  for (int n : lebedev_point_counts()) {
    const SphereRule& r = lebedev_rule(n);
    EXPECT_GT(worst_error_at_degree(r, r.degree + 1), 1e-10) << n << " points";
  }
}

TEST(Lebedev, HemisphereHalvesEveryRuleWithNoDirectionOnTheRim) {
  for (int n : lebedev_point_counts()) {
    const jt::metric::DirectionalError e(jt::metric::Shading::Phong, {}, n);
    EXPECT_EQ(e.directions().size(), static_cast<std::size_t>(n / 2));
    double sum = 0.0, lowest = 1.0;
    for (std::size_t k = 0; k < e.directions().size(); ++k) {
      sum += e.weights()[k];
      lowest = std::min(lowest, e.directions()[k].z);
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
    EXPECT_GT(lowest, 1e-4) << n << " points";
  }
}

TEST(Lebedev, HemisphereRuleIntegratesTheCosineLobe) {
  // mean over the hemisphere of cos θ is 1/2, of cos² θ is 1/3: a check of the clipping and the
  // renormalisation (odd powers are not exact on a half rule, so only a loose bound for cos θ).
  const jt::metric::DirectionalError e(jt::metric::Shading::Flat, {}, 110);
  double c1 = 0.0, c2 = 0.0;
  for (std::size_t k = 0; k < e.directions().size(); ++k) {
    c1 += e.weights()[k] * e.directions()[k].z;
    c2 += e.weights()[k] * e.directions()[k].z * e.directions()[k].z;
  }
  EXPECT_NEAR(c2, 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(c1, 0.5, 0.01);
}

}  // namespace
