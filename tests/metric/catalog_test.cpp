// The metric catalog: lookup by name, the connectivity requirement, and `jodtune metric` over it.
#include "metric/catalog.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "core/mesh_io.h"
#include "core/primitives.h"
#include "lod/simplify.h"
#include "support/test_support.h"

namespace {

TEST(MetricCatalog, NamesAreUniqueAndFound) {
  const auto& catalog = jt::metric::metric_catalog();
  ASSERT_FALSE(catalog.empty());
  for (std::size_t i = 0; i < catalog.size(); ++i) {
    EXPECT_EQ(jt::metric::find_metric(catalog[i].name), &catalog[i]);
    EXPECT_NE(catalog[i].compute, nullptr);
    for (std::size_t k = i + 1; k < catalog.size(); ++k) EXPECT_STRNE(catalog[i].name, catalog[k].name);
  }
  EXPECT_EQ(jt::metric::find_metric("bogus"), nullptr);
  EXPECT_NE(jt::metric::metric_names().find("msdm2"), std::string::npos);
}

TEST(MetricCatalog, ListParsingTakesAllOnceAndRefusesUnknownNamesAndDame) {
  const auto& catalog = jt::metric::metric_catalog();
  EXPECT_EQ(jt::metric::parse_metric_list("all").size(), catalog.size());
  const auto two = jt::metric::parse_metric_list("fmpd,msdm2,fmpd");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_STREQ(two[0]->name, "fmpd");
  EXPECT_STREQ(two[1]->name, "msdm2");
  EXPECT_THROW(jt::metric::parse_metric_list("bogus"), std::invalid_argument);
  EXPECT_THROW(jt::metric::parse_metric_list(","), std::invalid_argument);
  try {
    jt::metric::parse_metric_list("msdm2,dame");
    FAIL() << "dame was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not implemented"), std::string::npos) << e.what();
    // A library error is about the value; naming the flag is the command line's job.
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
}

TEST(MetricCatalog, SameConnectivityNeedsEqualFacesNotEqualPositions) {
  const jt::Mesh a = jt::make_icosphere(1.0, 2);
  jt::Mesh moved = a;
  for (auto& p : moved.positions) p *= 2.0;
  EXPECT_TRUE(jt::metric::same_connectivity(a, moved));
  EXPECT_NO_THROW(jt::metric::require_same_connectivity(a, moved, "rms"));

  jt::Mesh flipped = a;
  std::swap(flipped.faces[0][1], flipped.faces[0][2]);
  EXPECT_FALSE(jt::metric::same_connectivity(a, flipped));
  const jt::Mesh other = jt::make_icosphere(1.0, 3);
  try {
    jt::metric::require_same_connectivity(a, other, "rms");
    FAIL() << "a different mesh was accepted";
  } catch (const jt::metric::NotApplicable& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("rms"), std::string::npos) << what;
    EXPECT_NE(what.find(std::to_string(other.num_vertices())), std::string::npos) << what;
  }
}

TEST(MetricCatalog, EveryMetricGivesZeroOnIdenticalMeshes) {
  const jt::Mesh a = jt::make_torus(1.0, 0.35, 48, 24);
  jt::metric::MetricRequest request;
  request.surface_samples = 20000;
  for (const auto& info : jt::metric::metric_catalog()) {
    const auto score = info.compute(a, a, request);
    EXPECT_NEAR(score.value, 0.0, 1e-9) << info.name;
  }
}

// `jodtune map` names these in its error message (metric/local/local_map_named.cpp): keep them in step.
TEST(MetricCatalog, PerVertexMapsComeFromHausdorffMsdmMsdm2AndFmpd) {
  const jt::Mesh a = jt::make_torus(1.0, 0.35, 32, 16);
  const jt::Mesh b = jt::test::with_uniform_noise(a, 0.002, 5);
  jt::metric::MetricRequest request;
  request.want_map = true;
  request.surface_samples = 5000;
  std::string with_maps;
  for (const auto& info : jt::metric::metric_catalog()) {
    const auto score = info.compute(a, b, request);
    if (score.test_map.empty()) continue;
    EXPECT_EQ(score.test_map.size(), b.num_vertices()) << info.name;
    with_maps += std::string(with_maps.empty() ? "" : ",") + info.name;
  }
  EXPECT_EQ(with_maps, "hausdorff,msdm,msdm2,fmpd");
}

TEST(MetricCatalog, HausdorffAndMrmsShareOneSamplingWithTheSameValues) {
  const jt::Mesh a = jt::make_torus(1.0, 0.35, 32, 16);
  const jt::Mesh b = jt::test::with_uniform_noise(a, 0.01, 9);
  jt::metric::MetricRequest alone;
  alone.surface_samples = 20000;
  const auto* hausdorff = jt::metric::find_metric("hausdorff");
  const auto* mrms = jt::metric::find_metric("mrms");
  const double h = hausdorff->compute(a, b, alone).value, m = mrms->compute(a, b, alone).value;

  for (bool hausdorff_first : {true, false}) {
    jt::metric::SharedPairWork shared;
    jt::metric::MetricRequest request = alone;
    request.shared = &shared;
    const double m1 = hausdorff_first ? 0.0 : mrms->compute(a, b, request).value;
    EXPECT_EQ(hausdorff->compute(a, b, request).value, h);
    ASSERT_TRUE(shared.surface_distance.has_value());
    EXPECT_TRUE(shared.surface_distance_has_max);
    EXPECT_EQ(mrms->compute(a, b, request).value, m);  // read from Hausdorff's sampling
    if (!hausdorff_first) {
      EXPECT_EQ(m1, m);
    }
  }
}

TEST(MetricCatalog, CliAllScoresOrRefusesEveryMetric) {
  jt::test::TempDir dir;
  const jt::Mesh a = jt::make_torus(1.0, 0.35, 48, 24);
  jt::lod::SimplifyOptions half;
  half.ratio = 0.5;
  const jt::Mesh simplified = jt::lod::simplify(a, half).mesh;
  const auto ref = dir.file("ref.obj").string(), test = dir.file("simplified.obj").string();
  jt::save_mesh(a, ref);
  jt::save_mesh(simplified, test);

  const auto run = jt::test::run_jodtune({"metric", ref, test, "--metric", "all", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  for (const auto& info : jt::metric::metric_catalog()) {
    const bool scored = j.at("metrics").contains(info.name);
    const bool refused = j.contains("not_applicable") && j.at("not_applicable").contains(info.name);
    EXPECT_NE(scored, refused) << info.name;
    if (scored) {
      EXPECT_TRUE(j.at("metrics").at(info.name).at("value").is_number()) << info.name;
    }
    // A metric without requirements scores any pair; one that needs the same connectivity refuses this one.
    EXPECT_EQ(refused, std::string(info.requirement) == "same connectivity") << info.name;
  }
}

TEST(MetricCatalog, CliListNamesEveryMetric) {
  const auto run = jt::test::run_jodtune({"metric", "--list"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const auto& info : jt::metric::metric_catalog())
    EXPECT_NE(run.out.find(std::string(info.name) + ":"), std::string::npos) << info.name;
}

}  // namespace
