// The tuner's subcommands end to end: reports, written files reproduced by `jodtune metric`,
// exit codes, LOD folders, RD output and the resumable batch.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/mesh_io.h"
#include "support/test_support.h"
#include "tuner/demo_mesh.h"

namespace jt::tuner {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

fs::path write_demo(const test::TempDir& dir, const std::string& name, int subdivisions) {
  DemoMeshOptions o;
  o.subdivisions = subdivisions;
  const fs::path p = dir.file(name);
  save_mesh(make_demo_mesh(o), p.string());
  return p;
}

std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(TunerCli, ReportNumbersAreReproducedByJodtuneMetric) {
  test::TempDir dir;
  const fs::path mesh = write_demo(dir, "demo.obj", 4);
  const fs::path out = dir.file("chosen.glb"), report = dir.file("report.json");
  const auto r =
      test::run_jodtune({"tune", mesh.string(), "--metric", "msdm2,fmpd", "--out", out.string(), "--report",
                         report.string(), "--csv", dir.file("c.csv").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());  // --quiet
  const nlohmann::json j = read_json(report);
  for (const char* key :
       {"input", "viewing", "threshold", "parameters", "candidates", "chosen", "baselines", "timings"})
    EXPECT_TRUE(j.contains(key)) << key;
  const nlohmann::json& chosen = j["chosen"];
  for (const char* key : {"ratio", "qp", "faces", "vertices", "bytes", "msdm2", "fmpd", "jod_msdm2",
                          "jod_fmpd", "jod", "within_budget"})
    EXPECT_TRUE(chosen.contains(key)) << key;
  EXPECT_TRUE(chosen["within_budget"].get<bool>());
  EXPECT_EQ(lines(slurp(dir.file("c.csv"))), j["candidates"].size() + 1);
  EXPECT_EQ(j["baselines"].size(), 3u);

  // The written file is what the report describes: its size, its counts, its metric values.
  EXPECT_EQ(fs::file_size(out), chosen["bytes"].get<std::size_t>());
  const LoadedMesh written = load_mesh(out.string());
  EXPECT_EQ(written.mesh.num_faces(), chosen["faces"].get<std::size_t>());
  EXPECT_EQ(written.mesh.num_vertices(), chosen["vertices"].get<std::size_t>());
  const auto m =
      test::run_jodtune({"metric", mesh.string(), out.string(), "--metric", "msdm2,fmpd", "--json"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  const nlohmann::json mj = nlohmann::json::parse(m.out);
  const double msdm2 = mj["metrics"]["msdm2"]["symmetric"].get<double>();
  const double fmpd = mj["metrics"]["fmpd"]["value"].get<double>();
  EXPECT_NEAR(msdm2, chosen["msdm2"].get<double>(), 1e-9 + 1e-6 * std::fabs(msdm2));
  EXPECT_NEAR(fmpd, chosen["fmpd"].get<double>(), 1e-9 + 1e-6 * std::fabs(fmpd));
}

TEST(TunerCli, JsonOutputAndNoCandidateExitCode) {
  test::TempDir dir;
  const fs::path mesh = write_demo(dir, "demo.obj", 3);
  const auto ok = test::run_jodtune({"tune", mesh.string(), "--json", "--ratios", "1,0.5", "--qp", "8:12"});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const nlohmann::json j = nlohmann::json::parse(ok.out);  // exactly one object
  EXPECT_LE(j["candidates"].size(), 10u);

  const std::vector<std::string> none = {"tune", mesh.string(), "--threshold", "0",      "--ratios",
                                         "1",    "--qp",        "6:8",         "--quiet"};
  const auto fail = test::run_jodtune(none);
  EXPECT_EQ(fail.exit_code, 2);
  EXPECT_NE(fail.err.find("no candidate"), std::string::npos) << fail.err;
  auto best = none;
  best.push_back("--best-effort");
  best.push_back("--out");
  best.push_back(dir.file("best.drc").string());
  const auto b = test::run_jodtune(best);
  EXPECT_EQ(b.exit_code, 0) << b.err;
  EXPECT_TRUE(fs::exists(dir.file("best.drc")));

  const auto bad = test::run_jodtune({"tune", dir.file("missing.obj").string()});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("missing.obj"), std::string::npos);
  EXPECT_EQ(test::run_jodtune({"tune", mesh.string(), "--qp", "40"}).exit_code, 1);
}

TEST(TunerCli, LodFolderHasTheTable) {
  test::TempDir dir;
  const fs::path mesh = write_demo(dir, "demo.obj", 4);
  const fs::path out = dir.file("lods");
  for (const std::string criterion : {"cumulative", "step"}) {
    const auto r = test::run_jodtune(
        {"lod", mesh.string(), "--out-dir", out.string(), "--criterion", criterion, "--qp", "12"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = read_json(out / "lod.json");
    EXPECT_EQ(j["criterion"], criterion);
    EXPECT_DOUBLE_EQ(j["threshold"].get<double>(), 0.7);
    ASSERT_GE(j["levels"].size(), 4u);
    double previous = 0.0;
    for (const auto& level : j["levels"]) {
      for (const char* key : {"level", "ratio", "faces", "bytes", "file", "swap_distance", "screen_fraction",
                              "unity_transition_height", "unreal_screen_size", "jod_at_swap"})
        EXPECT_TRUE(level.contains(key)) << key;
      const fs::path file = out / level["file"].get<std::string>();
      ASSERT_TRUE(fs::exists(file));
      EXPECT_EQ(fs::file_size(file), level["bytes"].get<std::size_t>());
      const double d = level["swap_distance"].get<double>();
      EXPECT_GE(d, previous);
      previous = d;
    }
    EXPECT_EQ(j["levels"][0]["swap_distance"].get<double>(), 0.0);
    EXPECT_GT(previous, 0.0);
  }
}

TEST(TunerCli, RdWritesCsvAndSvg) {
  test::TempDir dir;
  const fs::path mesh = write_demo(dir, "demo.obj", 3);
  const auto r =
      test::run_jodtune({"rd", mesh.string(), "--ratios", "1,0.5,0.25", "--qp", "8:12", "--csv",
                         dir.file("rd.csv").string(), "--svg", dir.file("rd.svg").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = slurp(dir.file("rd.csv"));
  EXPECT_EQ(lines(csv), 1u + 3u * 5u);
  EXPECT_EQ(csv.rfind("level,ratio,qp,faces,vertices,bytes,bits_per_vertex", 0), 0u);
  const std::string svg = slurp(dir.file("rd.svg"));
  std::size_t curves = 0;
  for (auto at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++curves;
  EXPECT_EQ(curves, 3u);
  EXPECT_NE(svg.find("bits per original vertex"), std::string::npos);
}

TEST(TunerCli, TuneAllIsResumableAndSurvivesABrokenFile) {
  test::TempDir dir;
  const fs::path in = dir.file("in");
  fs::create_directories(in / "sub");
  DemoMeshOptions o;
  o.subdivisions = 3;
  save_mesh(make_demo_mesh(o), (in / "a.obj").string());
  o.seed = 3;
  save_mesh(make_demo_mesh(o), (in / "sub" / "b.ply").string());
  dir.write("in/broken.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  const fs::path out = dir.file("out");
  const std::vector<std::string> args = {"tune-all", in.string(), "--out-dir", out.string(), "--jobs",
                                         "2",        "--qp",      "8:12",      "--ratios",   "1,0.5"};
  const auto first = test::run_jodtune(args);
  EXPECT_EQ(first.exit_code, 1);  // one mesh failed
  EXPECT_NE(first.err.find("broken.obj"), std::string::npos) << first.err;
  EXPECT_TRUE(fs::exists(out / "a.obj.json"));
  EXPECT_TRUE(fs::exists(out / "sub__b.ply.json"));
  std::string summary = slurp(out / "summary.csv");
  EXPECT_EQ(lines(summary), 4u);
  EXPECT_NE(summary.find("failed"), std::string::npos);

  const auto second = test::run_jodtune(args);
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_EQ(std::count(second.out.begin(), second.out.end(), '\n') > 0, true);
  EXPECT_NE(second.out.find("skipped"), std::string::npos);
  EXPECT_EQ(second.out.find("tuned"), std::string::npos);
  summary = slurp(out / "summary.csv");
  EXPECT_EQ(lines(summary), 4u);
  EXPECT_NE(summary.find("a.obj,skipped"), std::string::npos);
}

}  // namespace
}  // namespace jt::tuner
