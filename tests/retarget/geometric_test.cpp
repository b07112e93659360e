// Checks against the Geo-metric CSVs in ../shared: the authors' correlations, the fit the paper
// reports, and that the shipped table is what the documented procedure produces.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "retarget/study/power_fit.h"
#include "retarget/study/table_fit.h"
#include "retarget/study/table_stats.h"
#include "support/test_support.h"

namespace rt = jt::retarget;

namespace {
std::filesystem::path geometric_dir() { return jt::test::shared_dir() / "geometric"; }
}  // namespace

TEST(Geometric, ReproducesTheAuthorsCorrelations) {
  JT_REQUIRE_SHARED();
  const auto data = rt::CsvTable::read(geometric_dir() / "JODPerMesh.csv");
  const auto ref = rt::CsvTable::read(geometric_dir() / "correlation_coefficients.csv");
  // (setting, type, metric) -> our values, over all rows of a condition and type (references included,
  // as the authors computed them).
  std::map<std::string, rt::GroupStats> ours;
  for (const std::string metric : {"METRO", "FMPD", "DAME", "MSDM", "MSDM2", "RMS"}) {
    rt::StatsOptions o;
    o.x = metric;
    o.y = "JOD";
    o.by = {"setting", "dst_type"};
    for (auto& g : rt::table_stats(data, o)) ours[g.key[0].second + "|" + g.key[1].second + "|" + metric] = g;
  }
  const std::set<std::string> singles = {"close_flipped", "close_normal", "far_flipped", "far_normal"};
  const std::set<std::string> types = {"Noise_f0.01", "Noise_f0.06", "Noise_f0.34",
                                       "Noise_f2.00", "Simp",        "Smooth"};
  int checked = 0, undefined = 0;
  for (std::size_t r = 0; r < ref.rows(); ++r) {
    const std::string cond = ref.cell(r, ref.column("Condition")), type = ref.cell(r, ref.column("Dst_type"));
    if (!singles.count(cond) || !types.count(type)) continue;
    const std::string key = cond + "|" + type + "|" + ref.cell(r, ref.column("Metric"));
    ASSERT_TRUE(ours.count(key)) << key;
    const auto& g = ours[key];
    const double p = ref.number(r, ref.column("Pearson"));
    if (std::isnan(p)) {
      // MSDM and DAME cannot run on simplified meshes (-1 everywhere): undefined for both of us.
      EXPECT_TRUE(std::isnan(g.pearson)) << key;
      ++undefined;
      continue;
    }
    EXPECT_NEAR(g.pearson, p, 1e-9) << key;
    EXPECT_NEAR(g.spearman, ref.number(r, ref.column("Spearman")), 1e-4) << key;
    EXPECT_NEAR(g.kendall, ref.number(r, ref.column("Kendall")), 1e-4) << key;
    ++checked;
  }
  EXPECT_EQ(checked, 136);
  EXPECT_EQ(undefined, 8);
}

TEST(Geometric, FmpdOnSimplificationMatchesThePaper) {
  JT_REQUIRE_SHARED();
  const auto fits = rt::fit_geometric(geometric_dir());
  ASSERT_EQ(fits.size(), 34u);
  for (const auto& g : fits) {
    EXPECT_TRUE(g.converged) << g.params.metric << "/" << g.params.type;
    EXPECT_EQ(g.params.n, 800u);
    EXPECT_EQ(g.n_far, 800u);
    if (g.params.metric != "FMPD" || g.params.type != "Simp") continue;
    EXPECT_NEAR(g.params.a, -7.18, 0.01);
    EXPECT_NEAR(g.params.b, 1.30, 0.01);
    EXPECT_NEAR(g.params.rmse, 0.90, 0.01);
    EXPECT_GE(g.cv_rmse, g.params.rmse);  // held-out meshes are predicted no better than fitted ones
    EXPECT_LT(g.cv_rmse, g.params.rmse * 1.05);
  }
}

TEST(Geometric, ShippedTableIsAFreshFit) {
  JT_REQUIRE_SHARED();
  const auto fits = rt::fit_geometric(geometric_dir());
  ASSERT_EQ(fits.size(), rt::fitted_params().size());
  auto close = [](double a, double b) {
    return std::fabs(a - b) <= 0.02 * std::max(std::fabs(a), std::fabs(b));
  };
  for (const auto& g : fits) {
    const auto& fresh = g.params;
    ASSERT_TRUE(rt::has_params(fresh.metric, fresh.type)) << fresh.metric << "/" << fresh.type;
    const auto& shipped = rt::params(fresh.metric, fresh.type);
    const std::string what = fresh.metric + "/" + fresh.type;
    EXPECT_TRUE(close(shipped.a, fresh.a)) << what << " a " << shipped.a << " vs " << fresh.a;
    EXPECT_TRUE(close(shipped.b, fresh.b)) << what;
    EXPECT_TRUE(close(shipped.c, fresh.c)) << what;
    EXPECT_TRUE(close(shipped.rmse, fresh.rmse)) << what;
    EXPECT_TRUE(close(shipped.min_jod, fresh.min_jod)) << what;
    EXPECT_EQ(shipped.x_min, fresh.x_min) << what;
    EXPECT_EQ(shipped.x_max, fresh.x_max) << what;
    EXPECT_EQ(shipped.n, fresh.n) << what;
  }
}

TEST(Geometric, FittedDistanceExponentHelpsFarConditions) {
  JT_REQUIRE_SHARED();
  for (const auto& g : rt::fit_geometric(geometric_dir())) {
    const std::string what = g.params.metric + "/" + g.params.type;
    ASSERT_TRUE(g.has_c) << what;
    // c = 1 is one of the candidates the least-squares c chose from, so it can only be better.
    EXPECT_LE(g.far_rmse_fitted, g.far_rmse_paper + 1e-12) << what;
    if (g.params.type == "Noise_f0.01") {
      // Low-frequency noise is more visible far away (c < 0): the paper's factor halves it instead.
      EXPECT_LT(g.params.c, 0) << what;
      const double gain = 1 - g.far_rmse_fitted / g.far_rmse_paper;
      EXPECT_GT(gain, 0.28) << what;
      EXPECT_LT(gain, 0.40) << what;
    }
  }
}
