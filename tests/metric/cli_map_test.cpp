// `jodtune map` writes the chosen local map on TEST's vertices; `jodtune evaluate-local` scores maps
// against per-vertex probabilities with ROC/AUC; both refuse bad input with one stderr line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/mesh_io.h"
#include "core/primitives.h"
#include "metric/local/local_map_named.h"
#include "support/test_support.h"

namespace jt::metric {
namespace {

struct Pair {
  test::TempDir dir;
  Mesh ref, test;
  std::string ref_path, test_path;
  Pair() {
    ref = make_icosphere(1.0, 3);
    test = ref;
    // A bump around +z, so the maps have a region that stands out.
    for (Vec3& p : test.positions) {
      const double z = p.normalized().z();
      if (z > 0.9) p *= 1.0 + 0.4 * (z - 0.9);
    }
    ref_path = dir.file("ref.obj").string();
    test_path = dir.file("test.obj").string();
    save_mesh(ref, ref_path);
    save_mesh(test, test_path);
  }
  std::string write_probabilities(const std::vector<double>& p) const {
    std::ostringstream out;
    out.precision(17);
    for (double x : p) out << x << "\n";
    return dir.write("p.txt", out.str()).string();
  }
};

std::size_t lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

TEST(MapCli, WritesThePlyWithTheMapAsAPropertyAndColours) {
  Pair f;
  const std::string out = f.dir.file("map.ply").string();
  const test::CliResult r =
      test::run_jodtune({"map", f.ref_path, f.test_path, "--attribute", "curvedness", "--difference",
                         "normalized", "--scale", "1", "--out", out, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("attribute"), "curvedness");
  EXPECT_EQ(j.at("vertices").get<std::size_t>(), f.test.num_vertices());
  EXPECT_GT(j.at("max").get<double>(), 0.0);
  std::ifstream in(out, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(bytes.find("property double curvedness"), std::string::npos);
  EXPECT_NE(bytes.find("property uchar red"), std::string::npos);
  const Mesh written = load_mesh(out).mesh;
  EXPECT_EQ(written.num_vertices(), f.test.num_vertices());
  EXPECT_TRUE(written.has_colors());
}

TEST(MapCli, TakesACatalogMetricsMap) {
  Pair f;
  const std::string out = f.dir.file("msdm2.ply").string();
  const test::CliResult r =
      test::run_jodtune({"map", f.ref_path, f.test_path, "--attribute", "msdm2", "--out", out, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(nlohmann::json::parse(r.out).at("max").get<double>(), 0.0);
}

TEST(MapCli, BadArgumentsFailWithOneStderrLine) {
  Pair f;
  const std::string out = f.dir.file("x.ply").string();
  const std::vector<std::vector<std::string>> cases = {
      {"map", f.ref_path, f.test_path, "--attribute", "wiggle", "--out", out},
      {"map", f.ref_path, f.test_path, "--attribute", "normal", "--scale", "3", "--out", out},
      {"map", f.ref_path, f.test_path, "--attribute", "normal", "--difference", "ratio", "--out", out},
      {"map", f.ref_path, f.test_path, "--attribute", "normal"},
      {"map", f.ref_path, f.test_path, "--attribute", "msdm2", "--difference", "normalized", "--out", out},
      {"map", f.ref_path, f.dir.file("missing.obj").string(), "--attribute", "normal", "--out", out},
  };
  for (const auto& args : cases) {
    const test::CliResult r = test::run_jodtune(args);
    EXPECT_EQ(r.exit_code, 1) << args[4];
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  EXPECT_FALSE(std::ifstream(out).good());
}

// Probabilities that are a monotone function of the map itself rank it perfectly.
TEST(EvaluateLocalCli, AMapAgainstItsOwnValuesHasAucOne) {
  Pair f;
  const Mesh ref = load_mesh(f.ref_path).mesh, test = load_mesh(f.test_path).mesh;
  NamedMaps maps(ref, test);
  const std::vector<double> map = maps.map("position", AttributeDifference::simple, 1);
  std::vector<double> sorted = map;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() * 9 / 10, sorted.end());
  const double cut = sorted[sorted.size() * 9 / 10];
  std::vector<double> p(map.size());
  for (std::size_t v = 0; v < map.size(); ++v) p[v] = map[v] > cut ? 0.6 : 0.1;
  const test::CliResult r = test::run_jodtune(
      {"evaluate-local", f.ref_path, f.test_path, "--probabilities", f.write_probabilities(p), "--attribute",
       "position,curvedness,msdm2", "--difference", "simple,normalized", "--scale", "1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& list = j.at("maps");
  ASSERT_EQ(list.size(), 5u);  // position and curvedness twice, msdm2 once (simple only)
  EXPECT_EQ(list[0].at("name"), "position");
  EXPECT_DOUBLE_EQ(list[0].at("auc").get<double>(), 1.0);
  const auto& roc = list[0].at("roc");
  ASSERT_GE(roc.size(), 2u);
  EXPECT_EQ(roc.front().at("fpr").get<double>(), 0.0);
  EXPECT_EQ(roc.back().at("tpr").get<double>(), 1.0);
  for (const auto& m : list) {
    EXPECT_GE(m.at("auc").get<double>(), 0.0);
    EXPECT_LE(m.at("auc").get<double>(), 1.0);
  }
  EXPECT_EQ(list[4].at("name"), "msdm2");
  EXPECT_EQ(list[4].at("difference"), "none");
}

TEST(EvaluateLocalCli, RandomProbabilitiesGiveAucNearHalfAndThresholdMatters) {
  Pair f;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> p(f.test.num_vertices());
  for (double& x : p) x = u(rng);
  const std::string path = f.write_probabilities(p);
  const test::CliResult r = test::run_jodtune({"evaluate-local", f.ref_path, f.test_path, "--probabilities",
                                               path, "--attribute", "mean_curvature", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j.at("maps")[0].at("auc").get<double>(), 0.5, 0.1);
  const auto positives = j.at("positives").get<std::size_t>();
  EXPECT_EQ(positives,
            static_cast<std::size_t>(std::count_if(p.begin(), p.end(), [](double x) { return x >= 0.25; })));
  const test::CliResult r2 =
      test::run_jodtune({"evaluate-local", f.ref_path, f.test_path, "--probabilities", path, "--attribute",
                         "mean_curvature", "--threshold", "0.9", "--json"});
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_LT(nlohmann::json::parse(r2.out).at("positives").get<std::size_t>(), positives);
  const test::CliResult text = test::run_jodtune(
      {"evaluate-local", f.ref_path, f.test_path, "--probabilities", path, "--attribute", "normal,saliency"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("normal (simple, scale 0): AUC "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("saliency (simple, scale 0): AUC "), std::string::npos) << text.out;
}

TEST(EvaluateLocalCli, BadProbabilityFilesFailWithOneStderrLine) {
  Pair f;
  const std::size_t n = f.test.num_vertices();
  const std::string short_file = f.dir.write("short.txt", "0.5\n0.1\n").string();
  std::string text;
  for (std::size_t v = 0; v < n; ++v) text += v == 2 ? "abc\n" : "0.5\n";
  const std::string word_file = f.dir.write("word.txt", text).string();
  std::string range;
  for (std::size_t v = 0; v < n; ++v) range += v == 0 ? "1.5\n" : "0.5\n";
  const std::string range_file = f.dir.write("range.txt", range).string();
  std::string none;
  for (std::size_t v = 0; v < n; ++v) none += "0.1\n";
  const std::string none_file = f.dir.write("none.txt", none).string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {short_file, "2 probabilities for"},
      {word_file, ":3: not a number"},
      {range_file, "outside [0, 1]"},
      {none_file, "no vertex"},
      {f.dir.file("absent.txt").string(), "cannot open"}};
  for (const auto& [file, message] : cases) {
    const test::CliResult r = test::run_jodtune(
        {"evaluate-local", f.ref_path, f.test_path, "--probabilities", file, "--attribute", "normal"});
    EXPECT_EQ(r.exit_code, 1) << file;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  }
  const test::CliResult bad = test::run_jodtune({"evaluate-local", f.ref_path, f.test_path, "--probabilities",
                                                 none_file, "--attribute", "normal,bogus"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("unknown map 'bogus'"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace jt::metric
