// The fit, stats and scale subcommands end to end: options, JSON shapes, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "retarget/study/jod_scaling.h"
#include "retarget/study/statistics.h"
#include "support/test_support.h"

using jt::test::run_jodtune;
using jt::test::TempDir;

TEST(RetargetCli, FitRecoversAPowerLawPerGroup) {
  TempDir dir;
  std::ostringstream csv;
  csv.precision(17);
  csv << "mesh,kind,view,metric,jod\n";
  // Two groups with known laws; the far rows follow (9/18)^0.5 of the close ones.
  for (int mesh = 0; mesh < 12; ++mesh)
    for (int k = 1; k <= 5; ++k) {
      const double x = 0.01 * k * (1 + 0.05 * mesh);
      csv << "m" << mesh << ",A,close," << x << "," << -20 * std::pow(x, 1.2) << "\n";
      csv << "m" << mesh << ",B,close," << x << "," << -3 * std::pow(x, 0.6) << "\n";
      csv << "m" << mesh << ",A,far," << x << "," << -20 * std::pow(x, 1.2) * std::sqrt(0.5) << "\n";
      csv << "m" << mesh << ",ref,close,0,0\n";
    }
  const auto path = dir.write("data.csv", csv.str());
  const auto r = run_jodtune({"fit", "--data", path.string(), "--x", "metric", "--y", "jod", "--where",
                              "kind!=ref", "--by", "kind", "--cv-by", "mesh", "--far", "view=far", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["fits"].size(), 2u);
  const auto& a = j["fits"][0];
  EXPECT_EQ(a["type"], "A");
  EXPECT_EQ(a["by"]["kind"], "A");
  EXPECT_NEAR(a["a"].get<double>(), -20, 1e-6);
  EXPECT_NEAR(a["b"].get<double>(), 1.2, 1e-8);
  EXPECT_NEAR(a["c"].get<double>(), 0.5, 1e-8);
  EXPECT_LT(a["far_rmse_fitted"].get<double>(), a["far_rmse_paper"].get<double>());
  EXPECT_NEAR(a["pearson"].get<double>(), 1.0, 1e-12);
  EXPECT_LT(a["cv_rmse"].get<double>(), 1e-6);
  const auto& b = j["fits"][1];
  EXPECT_NEAR(b["b"].get<double>(), 0.6, 1e-8);
  EXPECT_TRUE(b["c"].is_null());  // no far rows for B
  for (const char* field : {"metric", "type", "a", "b", "c", "n", "rmse", "pearson", "cv_rmse",
                            "far_rmse_paper", "far_rmse_fitted"})
    EXPECT_TRUE(a.contains(field)) << field;
}

TEST(RetargetCli, StatsPerGroupWithFit) {
  TempDir dir;
  const auto path = dir.write("s.csv", "g,x,y\nu,1,2\nu,2,4\nu,3,5\nu,4,4\nu,5,5\nv,1,3\nv,2,1\nv,3,2\n");
  const auto r = run_jodtune({"stats", "--data", path.string(), "--x", "x", "--y", "y", "--by", "g",
                              "--where", "g=u", "--fit", "logistic", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["groups"].size(), 1u);
  const auto& g = j["groups"][0];
  EXPECT_EQ(g["by"]["g"], "u");
  EXPECT_EQ(g["n"], 5);
  EXPECT_NEAR(g["pearson"].get<double>(), 6 / std::sqrt(60.0), 1e-12);
  EXPECT_NEAR(g["spearman"].get<double>(), 7 / std::sqrt(90.0), 1e-12);
  EXPECT_NEAR(g["kendall"].get<double>(), 6 / std::sqrt(80.0), 1e-12);
  EXPECT_GE(g["pearson_fitted"].get<double>(), g["pearson"].get<double>() - 1e-9);
}

TEST(RetargetCli, ScaleWritesJodPerCondition) {
  TempDir dir;
  const auto path = dir.write(
      "c.csv", "condition_a,condition_b,a_chosen,b_chosen\nref,q1,30,10\nq1,q2,25,15\nref,q2,38,2\n");
  const auto r = run_jodtune({"scale", "--comparisons", path.string(), "--bootstrap", "200", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["units"], "jod");
  EXPECT_EQ(j["jod"]["ref"]["value"], 0.0);
  const double q1 = j["jod"]["q1"]["value"], q2 = j["jod"]["q2"]["value"];
  EXPECT_LT(q2, q1);
  EXPECT_LT(q1, 0);
  EXPECT_LT(j["jod"]["q2"]["ci_low"].get<double>(), q2);
  EXPECT_GT(j["jod"]["q2"]["ci_high"].get<double>(), q2);
  const auto t = run_jodtune(
      {"scale", "--comparisons", path.string(), "--units", "thurstone", "--reference", "q1", "--json"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto th = nlohmann::json::parse(t.out);
  EXPECT_EQ(th["units"], "thurstone");
  EXPECT_NEAR(th["jod"]["ref"]["value"].get<double>(), -q1 / jt::retarget::jod_per_thurstone_unit(), 1e-6);
}

TEST(RetargetCli, ErrorsAreOneLineNamingTheFile) {
  const auto r = run_jodtune({"stats", "--data", "/nonexistent/j.csv", "--x", "a", "--y", "b"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "jodtune stats: /nonexistent/j.csv: cannot open for reading\n");
  TempDir dir;
  const auto path = dir.write("c.csv", "condition_a,condition_b,a_chosen,b_chosen\na,b,3,x\n");
  const auto s = run_jodtune({"scale", "--comparisons", path.string()});
  EXPECT_EQ(s.exit_code, 1);
  EXPECT_NE(s.err.find("c.csv: data row 1, column 'b_chosen'"), std::string::npos) << s.err;
  const auto f = run_jodtune({"fit", "--data", path.string()});
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_NE(f.err.find("--x"), std::string::npos) << f.err;
}

TEST(RetargetCli, GeometricFitJson) {
  JT_REQUIRE_SHARED();
  const auto r =
      run_jodtune({"fit", "--geometric", (jt::test::shared_dir() / "geometric").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["fits"].size(), 34u);
  bool found = false;
  for (const auto& f : j["fits"])
    if (f["metric"] == "FMPD" && f["type"] == "Simp") {
      found = true;
      EXPECT_NEAR(f["a"].get<double>(), -7.18, 0.01);
      EXPECT_NEAR(f["b"].get<double>(), 1.30, 0.01);
      EXPECT_NEAR(f["rmse"].get<double>(), 0.90, 0.01);
      EXPECT_EQ(f["n"], 800);
    }
  EXPECT_TRUE(found);
}

TEST(RetargetCli, EmitsTheShippedTableSource) {
  JT_REQUIRE_SHARED();
  TempDir dir;
  const auto out = dir.file("fitted_params.cpp");
  const auto r = run_jodtune(
      {"fit", "--geometric", (jt::test::shared_dir() / "geometric").string(), "--emit-cpp", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("CC BY-NC-SA 4.0"), std::string::npos);
  EXPECT_NE(text.find("{\"FMPD\", \"Simp\", -7.1"), std::string::npos);
  std::size_t rows = 0;
  for (std::size_t p = text.find("      {\""); p != std::string::npos; p = text.find("      {\"", p + 1))
    ++rows;
  EXPECT_EQ(rows, 34u);
  EXPECT_FALSE(std::filesystem::exists(out.string() + ".tmp"));
}
