#include "retarget/study/jod_scaling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "retarget/study/statistics.h"

namespace rt = jt::retarget;

namespace {

std::map<std::string, rt::ScaledCondition> by_name(const rt::Scaling& s) {
  std::map<std::string, rt::ScaledCondition> m;
  for (const auto& c : s.conditions) m[c.name] = c;
  return m;
}

// Nehmé et al., Table 2: preference matrix for LionVase with Phong shading (row preferred over
// column), as the paper prints it, and its Thurstone column.
const std::vector<std::string> kNames = {"Q1", "S1", "Q2", "S2", "Q3", "S3"};
const std::vector<std::vector<double>> kWins = {
    {0, 12, 21, 20, 19, 22},  // Q1
    {10, 0, 12, 22, 17, 22},  // S1
    {1, 10, 0, 18, 15, 21},   // Q2
    {2, 0, 4, 0, 8, 22},      // S2
    {3, 5, 7, 14, 0, 22},     // Q3
    {0, 0, 1, 0, 0, 0},       // S3
};
const std::map<std::string, double> kThurstone = {{"Q1", 0.00},  {"S1", -0.33}, {"Q2", -0.85},
                                                  {"Q3", -1.20}, {"S2", -1.65}, {"S3", -3.45}};

}  // namespace

TEST(JodScaling, ReproducesNehmeTable2) {
  rt::ScaleOptions o;
  o.units = rt::ScaleUnits::Thurstone;
  o.reference = "Q1";
  const auto values = by_name(rt::scale_comparisons(rt::comparisons_from_matrix(kNames, kWins), o));
  for (const auto& [name, expected] : kThurstone) EXPECT_NEAR(values.at(name).value, expected, 0.02) << name;
  // JOD units are the same scale stretched so that 1 unit is 75% preference.
  o.units = rt::ScaleUnits::Jod;
  const auto jod = by_name(rt::scale_comparisons(rt::comparisons_from_matrix(kNames, kWins), o));
  EXPECT_NEAR(rt::jod_per_thurstone_unit(), 1.482602218505602, 1e-12);
  EXPECT_NEAR(jod.at("S3").value, values.at("S3").value * rt::jod_per_thurstone_unit(), 1e-9);
  EXPECT_LT(jod.at("S3").ci_low, jod.at("S3").value);
  EXPECT_GT(jod.at("S3").ci_high, jod.at("S3").value);
  EXPECT_EQ(jod.at("Q1").ci_low, 0.0);
}

TEST(JodScaling, RecoversJodFromExpectedCounts) {
  // Counts at exactly the model's probabilities: the likelihood peaks at the true values.
  const std::vector<std::string> names = {"ref", "a", "b", "c", "d"};
  const std::vector<double> truth = {0.0, -0.4, -1.1, -2.0, -3.2};
  std::vector<rt::Comparison> comps;
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = i + 1; j < names.size(); ++j) {
      const double p = rt::normal_cdf((truth[i] - truth[j]) / rt::jod_per_thurstone_unit());
      comps.push_back({names[i], names[j], 100000 * p, 100000 * (1 - p)});
    }
  const auto s = rt::scale_comparisons(comps);
  EXPECT_EQ(s.reference, "ref");
  for (std::size_t i = 0; i < names.size(); ++i)
    EXPECT_NEAR(s.conditions[i].value, truth[i], 2e-3) << names[i];
}

TEST(JodScaling, RecoversJodFromSimulatedObservers) {
  const std::vector<std::string> names = {"ref", "q8", "q10", "q12", "s1"};
  const std::vector<double> truth = {0.0, -2.5, -1.2, -0.3, -1.8};
  std::mt19937_64 rng(42);
  std::vector<rt::Comparison> comps;
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = i + 1; j < names.size(); ++j) {
      const double p = rt::normal_cdf((truth[i] - truth[j]) / rt::jod_per_thurstone_unit());
      std::binomial_distribution<int> votes(400, p);
      const int a = votes(rng);
      comps.push_back({names[i], names[j], double(a), double(400 - a)});
    }
  rt::ScaleOptions o;
  o.bootstrap = 300;
  const auto s = rt::scale_comparisons(comps, o);
  int covered = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_NEAR(s.conditions[i].value, truth[i], 0.2) << names[i];
    covered += s.conditions[i].ci_low <= truth[i] && truth[i] <= s.conditions[i].ci_high;
    EXPECT_LE(s.conditions[i].ci_low, s.conditions[i].value);
    EXPECT_GE(s.conditions[i].ci_high, s.conditions[i].value);
  }
  EXPECT_GE(covered, 4);
}

TEST(JodScaling, UnanimousPairsStayFinite) {
  const auto s = rt::scale_comparisons({{"a", "b", 30, 0}});
  ASSERT_EQ(s.conditions.size(), 2u);
  EXPECT_TRUE(std::isfinite(s.conditions[1].value));
  EXPECT_LT(s.conditions[1].value, -2.0);
  // The same pair given twice, in both orders, adds up.
  const auto twice = rt::scale_comparisons({{"a", "b", 12, 3}, {"b", "a", 3, 12}});
  const auto once = rt::scale_comparisons({{"a", "b", 24, 6}});
  EXPECT_NEAR(twice.conditions[1].value, once.conditions[1].value, 1e-9);
}

TEST(JodScaling, RejectsUndeterminedProblems) {
  EXPECT_THROW(rt::scale_comparisons({}), std::invalid_argument);
  EXPECT_THROW(rt::scale_comparisons({{"a", "b", 1, 2}, {"c", "d", 2, 1}}), std::invalid_argument);
  rt::ScaleOptions o;
  o.reference = "zz";
  EXPECT_THROW(rt::scale_comparisons({{"a", "b", 1, 2}}, o), std::invalid_argument);
  o.reference.clear();
  o.bootstrap = 10;
  EXPECT_THROW(rt::scale_comparisons({{"a", "b", 1.5, 2}}, o), std::invalid_argument);
}
