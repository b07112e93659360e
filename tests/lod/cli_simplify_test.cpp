// `jodtune simplify` end to end: single levels, chains, and its error messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/mesh_io.h"
#include "core/primitives.h"
#include "support/test_support.h"

namespace {

TEST(CliSimplify, RatioAndFacesWriteTheLevel) {
  jt::test::TempDir dir;
  const auto obj = dir.file("sphere.obj");
  jt::save_mesh(jt::make_icosphere(1.0, 4), obj.string());  // 5120 faces
  const auto out = dir.file("quarter.obj");
  auto r =
      jt::test::run_jodtune({"simplify", obj.string(), "--ratio", "0.25", "--out", out.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["target_faces"], 1280);
  EXPECT_TRUE(j["reached_target"].get<bool>());
  EXPECT_EQ(jt::load_mesh(out.string()).mesh.num_faces(), j["faces"].get<std::size_t>());
  EXPECT_NEAR(j["faces"].get<double>(), 1280.0, 12.8);

  const auto out2 = dir.file("n.glb");
  r = jt::test::run_jodtune({"simplify", obj.string(), "--faces", "1000", "--out", out2.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(double(jt::load_mesh(out2.string()).mesh.num_faces()), 1000.0, 10.0);
}

TEST(CliSimplify, ChainWritesOneFilePerLevel) {
  jt::test::TempDir dir;
  const auto obj = dir.file("torus.obj");
  jt::save_mesh(jt::make_torus(2.0, 0.5, 64, 32), obj.string());  // 4096 faces
  const auto out_dir = dir.file("lods");
  const auto r = jt::test::run_jodtune({"simplify", obj.string(), "--chain", "--ratios", "1,0.5,0.25",
                                        "--out-dir", out_dir.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["levels"].size(), 3u);
  std::size_t previous = 4097;
  for (const auto& level : j["levels"]) {
    const std::string file = level["file"];
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    const std::size_t faces = jt::load_mesh(file).mesh.num_faces();
    EXPECT_EQ(faces, level["faces"].get<std::size_t>());
    EXPECT_LT(faces, previous);
    previous = faces;
  }
}

TEST(CliSimplify, ConflictingOrMissingOptionsFailClearly) {
  jt::test::TempDir dir;
  const auto obj = dir.file("s.obj");
  jt::save_mesh(jt::make_icosphere(1.0, 2), obj.string());
  auto r = jt::test::run_jodtune(
      {"simplify", obj.string(), "--ratio", "0.5", "--faces", "10", "--out", dir.file("a.obj").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("exactly one"), std::string::npos) << r.err;
  r = jt::test::run_jodtune({"simplify", obj.string(), "--chain"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--out-dir"), std::string::npos) << r.err;
  r = jt::test::run_jodtune({"simplify", obj.string(), "--ratio", "2", "--out", dir.file("b.obj").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("ratio"), std::string::npos) << r.err;
}

}  // namespace
