#include "retarget/study/statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace rt = jt::retarget;

namespace {

// Kendall's tau-b by its definition, over all pairs, to check the O(n log n) version against.
double brute_force_tau_b(const std::vector<double>& x, const std::vector<double>& y) {
  double concordant = 0, discordant = 0, ties_x = 0, ties_y = 0, n0 = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      ++n0;
      const double s = (x[i] - x[j]) * (y[i] - y[j]);
      if (x[i] == x[j]) ++ties_x;
      if (y[i] == y[j]) ++ties_y;
      if (s > 0) ++concordant;
      if (s < 0) ++discordant;
    }
  return (concordant - discordant) / std::sqrt((n0 - ties_x) * (n0 - ties_y));
}

}  // namespace

TEST(Statistics, HandComputedCorrelationsWithTies) {
  const std::vector<double> x = {1, 2, 3, 4, 5}, y = {2, 4, 5, 4, 5};
  EXPECT_NEAR(rt::pearson(x, y), 6 / std::sqrt(60.0), 1e-15);
  // y's average ranks: 1, 2.5, 4.5, 2.5, 4.5.
  EXPECT_EQ(rt::average_ranks(y), (std::vector<double>{1, 2.5, 4.5, 2.5, 4.5}));
  EXPECT_NEAR(rt::spearman(x, y), 7 / std::sqrt(90.0), 1e-15);
  // 7 concordant, 1 discordant, 2 pairs tied in y, none in x.
  EXPECT_NEAR(rt::kendall_tau_b(x, y), 6 / std::sqrt(80.0), 1e-15);
  // Ties in x and in y: 4 concordant, no discordant, one tie each.
  EXPECT_NEAR(rt::kendall_tau_b({1, 1, 2, 3}, {1, 2, 2, 3}), 0.8, 1e-15);
}

TEST(Statistics, KendallMatchesDefinitionOnRandomTiedData) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coarse(0, 6);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x(157), y(157);
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] = coarse(rng);
      y[i] = coarse(rng) + 0.5 * x[i];
    }
    EXPECT_NEAR(rt::kendall_tau_b(x, y), brute_force_tau_b(x, y), 1e-12);
  }
}

TEST(Statistics, UndefinedCasesAreNaN) {
  EXPECT_TRUE(std::isnan(rt::pearson({1, 1, 1}, {1, 2, 3})));
  EXPECT_TRUE(std::isnan(rt::spearman({1}, {2})));
  EXPECT_TRUE(std::isnan(rt::kendall_tau_b({2, 2}, {1, 3})));
  EXPECT_THROW(rt::pearson({1, 2}, {1}), std::invalid_argument);
}

TEST(Statistics, MonotoneTransformKeepsRankCorrelations) {
  std::vector<double> x, y;
  for (int i = 1; i <= 30; ++i) {
    x.push_back(i);
    y.push_back(std::exp(0.3 * i));
  }
  EXPECT_DOUBLE_EQ(rt::spearman(x, y), 1.0);
  EXPECT_DOUBLE_EQ(rt::kendall_tau_b(x, y), 1.0);
  EXPECT_LT(rt::pearson(x, y), 0.95);  // Pearson is not rank-based
}

TEST(Statistics, NormalQuantileInvertsCdf) {
  EXPECT_NEAR(rt::normal_quantile(0.75), 0.6744897501960817, 1e-12);
  for (double p : {1e-10, 0.01, 0.3, 0.5, 0.9, 0.999999})
    EXPECT_NEAR(rt::normal_cdf(rt::normal_quantile(p)), p, 1e-12 * std::max(p, 1e-3));
}

TEST(Statistics, SigmoidFitsRecoverTheirParameters) {
  for (auto kind : {rt::SigmoidKind::Psychometric, rt::SigmoidKind::Logistic}) {
    rt::SigmoidFit truth;
    truth.kind = kind;
    truth.a = -3.0;
    truth.b = 1.5;
    truth.lo = -2.0;
    truth.hi = 5.0;
    std::vector<double> x, y;
    // Spanning far into both tails so the observed range is the sigmoid's range.
    for (int i = 0; i <= 400; ++i) {
      x.push_back(-40 + 0.2 * i);
      y.push_back(truth(x.back()));
    }
    const rt::SigmoidFit fit = rt::fit_sigmoid(x, y, kind);
    EXPECT_TRUE(fit.converged);
    EXPECT_NEAR(fit.a, truth.a, 1e-6);
    EXPECT_NEAR(fit.b, truth.b, 1e-6);
    EXPECT_LT(fit.rmse, 1e-8);
  }
}

TEST(Statistics, SigmoidFitImprovesPearsonOnSaturatedData) {
  std::vector<double> x, y;
  for (int i = 0; i < 50; ++i) {
    x.push_back(i);
    y.push_back(i < 25 ? 0.02 * i : 1.0 - 0.001 * (50 - i));  // a saturating response
  }
  const rt::SigmoidFit fit = rt::fit_sigmoid(x, y, rt::SigmoidKind::Psychometric);
  std::vector<double> fitted;
  for (double v : x) fitted.push_back(fit(v));
  EXPECT_GT(rt::pearson(fitted, y), rt::pearson(x, y));
}

// Noisy scores against heavy-tailed metric values (a few pairs far out, as real metric data have):
// least squares on a sigmoid has local minima there, and the fit must find the global one. A coarse
// grid over centre and slope bounds the best cost from above.
TEST(Statistics, SigmoidFitFindsTheBestCurveOnHeavyTailedData) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  for (int trial = 0; trial < 150; ++trial) {
    const int n = 8 + static_cast<int>(rng() % 40);
    const double scale = std::pow(10.0, -3 + 4 * u(rng)), noise = 1 + 6 * u(rng);
    const double centre = u(rng), width = 0.02 + 0.3 * u(rng);
    std::vector<double> x(n), y(n);
    for (int i = 0; i < n; ++i) {
      const double t = std::exp(2.5 * g(rng)) / 20;
      x[i] = scale * t;
      y[i] = 10 * (1 - rt::normal_cdf((t - centre) / width)) + noise * g(rng);
    }
    const rt::SigmoidFit fit = rt::fit_sigmoid(x, y, rt::SigmoidKind::Psychometric);
    std::vector<double> sorted = x;
    std::sort(sorted.begin(), sorted.end());
    const double span = sorted.back() - sorted.front();
    double grid_rmse = INFINITY;
    for (int c = 0; c < 60; ++c)
      for (int k = -60; k <= 60; ++k) {
        rt::SigmoidFit probe = fit;
        probe.b = std::copysign(std::pow(10.0, std::abs(k) / 10.0 - 2), k) / span;
        probe.a = -probe.b * sorted[static_cast<std::size_t>(c * (n - 1) / 59)];
        double cost = 0;
        for (int i = 0; i < n; ++i) cost += (probe(x[i]) - y[i]) * (probe(x[i]) - y[i]);
        grid_rmse = std::min(grid_rmse, std::sqrt(cost / n));
      }
    EXPECT_LE(fit.rmse, grid_rmse * 1.001) << "trial " << trial << " n " << n;
  }
}

TEST(Statistics, RocAndAuc) {
  const rt::Roc roc = rt::roc_curve({0.9, 0.8, 0.7, 0.6}, {true, false, true, false});
  EXPECT_DOUBLE_EQ(roc.auc, 0.75);
  ASSERT_EQ(roc.points.size(), 5u);
  EXPECT_DOUBLE_EQ(roc.points.back().fpr, 1.0);
  EXPECT_DOUBLE_EQ(roc.points.back().tpr, 1.0);
  EXPECT_DOUBLE_EQ(roc.points[1].tpr, 0.5);
  EXPECT_DOUBLE_EQ(roc.points[1].fpr, 0.0);
  // A tie between a positive and a negative counts one half.
  EXPECT_DOUBLE_EQ(rt::roc_curve({1, 1}, {true, false}).auc, 0.5);
  // Weights act like duplicated samples: weight 3 on the misranked negative.
  EXPECT_DOUBLE_EQ(rt::roc_curve({0.9, 0.8, 0.7}, {false, true, false}, {3, 1, 1}).auc, 0.25);
  // Ties spanning several negatives, and the same via weights: 0 + 1 + 3 * 0.5 out of 5 pairs.
  EXPECT_DOUBLE_EQ(
      rt::roc_curve({0.9, 0.8, 0.7, 0.8, 0.8, 0.8}, {false, true, false, false, false, false}).auc, 0.5);
  EXPECT_DOUBLE_EQ(rt::roc_curve({0.9, 0.8, 0.7, 0.8}, {false, true, false, false}, {1, 1, 1, 3}).auc, 0.5);
  EXPECT_TRUE(std::isnan(rt::roc_curve({1, 2}, {true, true}).auc));
  EXPECT_THROW(rt::roc_curve({1, 2}, {true}), std::invalid_argument);
}
