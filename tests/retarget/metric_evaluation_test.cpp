// The statistics of `jodtune evaluate` and the command end to end on generated meshes.
#include "retarget/study/metric_evaluation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/mesh_io.h"
#include "core/primitives.h"
#include "metric/catalog.h"
#include "retarget/study/metric_evaluation_csv.h"
#include "support/test_support.h"

namespace {

using jt::retarget::correlate;
using jt::retarget::evaluate_metric;
using jt::retarget::EvaluationSample;
using jt::test::run_jodtune;
using jt::test::TempDir;

TEST(MetricEvaluation, MonotoneDataHaveRankCorrelationsOfOne) {
  std::vector<double> x, y;
  for (int i = 0; i < 12; ++i) {
    x.push_back(0.05 * i * i);
    y.push_back(std::log1p(x.back()));  // monotone but far from linear
  }
  const auto c = correlate(x, y);
  EXPECT_EQ(c.n, 12u);
  EXPECT_DOUBLE_EQ(c.spearman, 1.0);
  EXPECT_DOUBLE_EQ(c.kendall, 1.0);
  EXPECT_GT(c.pearson, 0.95);
  // A quality score falling as the metric grows keeps the magnitudes and flips the sign.
  for (double& v : y) v = -v;
  const auto d = correlate(x, y);
  EXPECT_DOUBLE_EQ(d.spearman, -1.0);
  EXPECT_DOUBLE_EQ(d.kendall, -1.0);
  EXPECT_GT(d.pearson, 0.95);  // after the fit the prediction follows the scores either way
}

TEST(MetricEvaluation, PearsonIsTakenAfterThePsychometricFit) {
  // Scores exactly on a cumulative-Gaussian curve: the raw Pearson is well below 1, the fitted one is 1.
  jt::retarget::SigmoidFit curve;
  // Steep enough that the samples reach both plateaus, so the fit's range (that of the scores) is
  // the curve's own.
  curve.a = -6.0;
  curve.b = 4.0;
  curve.lo = 0.0;
  curve.hi = 10.0;
  std::vector<double> x, y;
  for (int i = 0; i <= 20; ++i) {
    x.push_back(0.15 * i);
    y.push_back(curve(x.back()));
  }
  const auto c = correlate(x, y);
  EXPECT_LT(std::abs(jt::retarget::pearson(x, y)), 0.96);
  EXPECT_NEAR(c.pearson, 1.0, 1e-9);
  EXPECT_NEAR(c.fit.a, -6.0, 1e-4);
  EXPECT_NEAR(c.fit.b, 4.0, 1e-4);
}

TEST(MetricEvaluation, GroupsByReferenceObjectInOrderOfAppearance) {
  std::vector<EvaluationSample> samples;
  // "b" is listed first and agrees with its scores; "a" disagrees.
  for (int i = 0; i < 5; ++i) samples.push_back({"b", 1.0 + i, 10.0 + 2 * i});
  for (int i = 0; i < 4; ++i) samples.push_back({"a", 1.0 + i, 5.0 - i});
  samples.push_back({"b", 6.0, 21.0});
  const auto e = evaluate_metric(samples);
  EXPECT_EQ(e.overall.n, 10u);
  ASSERT_EQ(e.per_object.size(), 2u);
  EXPECT_EQ(e.per_object[0].first, "b");
  EXPECT_EQ(e.per_object[0].second.n, 6u);
  EXPECT_DOUBLE_EQ(e.per_object[0].second.kendall, 1.0);
  EXPECT_EQ(e.per_object[1].first, "a");
  EXPECT_EQ(e.per_object[1].second.n, 4u);
  EXPECT_DOUBLE_EQ(e.per_object[1].second.spearman, -1.0);
  // The overall figures mix both objects, so they are neither.
  EXPECT_LT(std::abs(e.overall.kendall), 1.0);
  const auto direct = correlate({1, 2, 3, 4}, {5, 4, 3, 2});
  EXPECT_DOUBLE_EQ(e.per_object[1].second.pearson, direct.pearson);
}

TEST(MetricEvaluation, RejectsNonFiniteSamples) {
  EXPECT_THROW(evaluate_metric({{"a", 1, 1}, {"a", NAN, 2}}), std::invalid_argument);
}

TEST(MetricEvaluationCsv, NamedColumnsInAnyOrderAndLineNumbers) {
  const auto rows = jt::retarget::parse_evaluation_csv(
      "MOS,note,Test,Reference\n\n4.5,x,\"t, 1.obj\",r.obj\r\n 2 ,y,t2.obj, r.obj \n", "s.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].line, 3u);
  EXPECT_EQ(rows[0].test, "t, 1.obj");
  EXPECT_EQ(rows[0].reference, "r.obj");
  EXPECT_DOUBLE_EQ(rows[0].score, 4.5);
  EXPECT_EQ(rows[1].line, 4u);
  EXPECT_DOUBLE_EQ(rows[1].score, 2.0);
  // Without the three names the first three columns are used.
  const auto positional = jt::retarget::parse_evaluation_csv("a,b,c\nr.obj,t.obj,1\n", "p.csv");
  EXPECT_EQ(positional[0].reference, "r.obj");
  EXPECT_DOUBLE_EQ(positional[0].score, 1.0);
}

TEST(MetricEvaluationCsv, ErrorsNameTheFileAndLine) {
  auto message = [](const std::string& text) {
    try {
      jt::retarget::parse_evaluation_csv(text, "s.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("reference,test,score\nr,t,1\nr,t,abc\n"), "s.csv: line 3: score 'abc' is not a number");
  EXPECT_EQ(message("reference,test,score\n\nr,t\n"), "s.csv: line 3: 2 fields, the header has 3");
  EXPECT_EQ(message("reference,test,score\nr,t,inf\n"), "s.csv: line 2: score 'inf' is not finite");
  EXPECT_EQ(message("reference,test,score\n,t,1\n"), "s.csv: line 2: empty reference path");
  EXPECT_EQ(message("reference,test,score\nr,\"t,1\n"), "s.csv: line 2: unterminated quoted field");
  EXPECT_EQ(message("reference,test,score\n"), "s.csv: no data rows after the header");
  EXPECT_EQ(message("a,b\n"),
            "s.csv: line 1: the header has 2 columns; reference, test and score are needed");
}

// Two objects, each with four increasingly noisy copies and made-up scores that fall with the noise,
// plus one simplified copy that same-connectivity metrics must refuse.
class EvaluateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    jt::save_mesh(jt::make_icosphere(1.0, 3), dir.file("sphere.obj").string());
    jt::save_mesh(jt::make_torus(1.0, 0.4, 48, 16), dir.file("torus.ply").string());
    const double amplitudes[4] = {0.001, 0.003, 0.01, 0.03};
    const double sphere_scores[4] = {9.5, 7.0, 4.0, 1.0}, torus_scores[4] = {8.0, 6.5, 5.0, 2.0};
    csv << "reference,test,score\n";
    for (int i = 0; i < 4; ++i) {
      const std::string s = "s" + std::to_string(i) + ".obj", t = "sub/t" + std::to_string(i) + ".ply";
      std::filesystem::create_directories(dir.file("sub"));
      jt::save_mesh(jt::test::with_uniform_noise(jt::make_icosphere(1.0, 3), amplitudes[i], 7 + i),
                    dir.file(s).string());
      jt::save_mesh(jt::test::with_uniform_noise(jt::make_torus(1.0, 0.4, 48, 16), amplitudes[i], 17 + i),
                    dir.file(t).string());
      csv << "sphere.obj," << s << "," << sphere_scores[i] << "\n";
      csv << "torus.ply," << t << "," << torus_scores[i] << "\n";
    }
    jt::save_mesh(jt::make_icosphere(1.0, 2), dir.file("coarse.obj").string());
    csv << "sphere.obj,coarse.obj,3.0\n";
  }
  TempDir dir;
  std::ostringstream csv;
};

TEST_F(EvaluateCli, JsonRoundTripPerObject) {
  const auto path = dir.write("scores.csv", csv.str());
  std::string metrics = "msdm2,fmpd";
  const bool has_rms = jt::metric::find_metric("rms") != nullptr;
  if (has_rms) metrics += ",rms";
  const auto r = run_jodtune({"evaluate", path.string(), "--metric", metrics, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rows"], 9);
  for (const char* name : {"msdm2", "fmpd"}) {
    SCOPED_TRACE(name);
    const auto& m = j["metrics"][name];
    EXPECT_EQ(m["overall"]["n"], 9);
    EXPECT_EQ(m["skipped"], 0);
    ASSERT_TRUE(m["per_object"].contains("sphere"));
    ASSERT_TRUE(m["per_object"].contains("torus"));
    EXPECT_EQ(m["per_object"]["sphere"]["n"], 5);
    const auto& torus = m["per_object"]["torus"];
    EXPECT_EQ(torus["n"], 4);
    // More noise, larger distance, lower made-up score: perfectly anti-monotone on each object.
    EXPECT_DOUBLE_EQ(torus["spearman"].get<double>(), -1.0);
    EXPECT_DOUBLE_EQ(torus["kendall"].get<double>(), -1.0);
    EXPECT_GT(torus["pearson"].get<double>(), 0.9);
    for (const char* field : {"n", "pearson", "spearman", "kendall", "fit"})
      EXPECT_TRUE(m["overall"].contains(field)) << field;
    EXPECT_TRUE(m["overall"]["fit"].contains("a"));
    EXPECT_TRUE(m["overall"]["fit"].contains("b"));
  }
  if (has_rms) {
    const auto& rms = j["metrics"]["rms"];
    EXPECT_EQ(rms["skipped"], 1);
    EXPECT_EQ(rms["overall"]["n"], 8);
    EXPECT_EQ(rms["skipped_reasons"].size(), 1u);
  }
}

TEST_F(EvaluateCli, TextTableListsObjects) {
  const auto path = dir.write("scores.csv", csv.str());
  const auto r = run_jodtune({"evaluate", path.string(), "--metric", "msdm2", "--per-object"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("msdm2      (all)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("msdm2      sphere"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("msdm2      torus"), std::string::npos) << r.out;
}

TEST_F(EvaluateCli, BadCsvExitsOneWithOneLineNamingFileAndLine) {
  const auto bad =
      dir.write("bad.csv", "reference,test,score\nsphere.obj,s0.obj,1\nsphere.obj,s1.obj,high\n");
  auto r = run_jodtune({"evaluate", bad.string(), "--metric", "msdm2"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.csv: line 3: score 'high' is not a number"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  const auto missing =
      dir.write("missing.csv", "reference,test,score\nsphere.obj,s0.obj,1\nsphere.obj,nope.obj,2\n");
  r = run_jodtune({"evaluate", missing.string(), "--metric", "msdm2"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing.csv: line 3: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nope.obj"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  const auto good = dir.write("scores.csv", csv.str());
  r = run_jodtune({"evaluate", good.string(), "--metric", "nosuch"});
  EXPECT_EQ(r.exit_code, 1);
  // The catalog says what is wrong with the value; the command names the flag it came from.
  EXPECT_NE(r.err.find("--metric: unknown metric 'nosuch'"), std::string::npos) << r.err;
  r = run_jodtune({"evaluate", good.string(), "--metric", "dame"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--metric: dame: not implemented"), std::string::npos) << r.err;
}

}  // namespace
