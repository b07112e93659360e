// `jodtune metric --metric fmpd` reports the library's value, and its map has one value per vertex.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "core/mesh_io.h"
#include "core/primitives.h"
#include "metric/fmpd/fmpd.h"
#include "support/test_support.h"

namespace jt::metric {
namespace {

struct Files {
  test::TempDir dir;
  Mesh ref, test;
  std::string ref_path, test_path;
};

void write_pair(Files& f) {
  f.ref = make_icosphere(1.0, 3);
  f.test = f.ref;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.003, 0.003);
  for (Vec3& p : f.test.positions) p += Vec3(u(rng), u(rng), u(rng));
  f.ref_path = f.dir.file("ref.obj").string();
  f.test_path = f.dir.file("test.obj").string();
  save_mesh(f.ref, f.ref_path);
  save_mesh(f.test, f.test_path);
}

TEST(FmpdCli, JsonValueMatchesTheLibraryOnTheSavedFiles) {
  Files f;
  write_pair(f);
  const double expected = fmpd(load_mesh(f.ref_path).mesh, load_mesh(f.test_path).mesh).value;
  ASSERT_GT(expected, 0.0);
  const test::CliResult r =
      test::run_jodtune({"metric", f.ref_path, f.test_path, "--metric", "fmpd", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j.at("metrics").at("fmpd").at("value").get<double>(), expected);
  EXPECT_FALSE(j.at("metrics").contains("msdm2"));
}

TEST(FmpdCli, IdenticalFilesScoreZero) {
  Files f;
  write_pair(f);
  const test::CliResult r =
      test::run_jodtune({"metric", f.ref_path, f.ref_path, "--metric", "fmpd", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("metrics").at("fmpd").at("value").get<double>(), 0.0);
}

TEST(FmpdCli, MapIsWrittenForEveryTestVertex) {
  Files f;
  write_pair(f);
  const std::string map = f.dir.file("map.ply").string();
  const test::CliResult r =
      test::run_jodtune({"metric", f.ref_path, f.test_path, "--metric", "fmpd", "--map", map, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Mesh written = load_mesh(map).mesh;
  EXPECT_EQ(written.positions.size(), f.test.positions.size());
  EXPECT_TRUE(written.has_colors());
}

}  // namespace
}  // namespace jt::metric
