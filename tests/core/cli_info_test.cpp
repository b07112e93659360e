// jodtune info: the JSON facts, and clean failures (one stderr line naming the file, no crash).
#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace {

using jt::test::run_jodtune;

TEST(CliInfo, JsonOnExampleMesh) {
  const std::string example = std::string(JODTUNE_SOURCE_DIR) + "/examples/data/tetra_cube.obj";
  const auto r = run_jodtune({"info", example, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"], 12);
  EXPECT_EQ(j["faces"], 16);
  EXPECT_EQ(j["triangulated_polygons"], 6);
  EXPECT_EQ(j["components"], 2);
  EXPECT_EQ(j["boundary_edges"], 0);
  EXPECT_EQ(j["non_manifold_edges"], 0);
  EXPECT_EQ(j["dropped_unreferenced_vertices"], 0);
  EXPECT_EQ(j["dropped_degenerate_faces"], 0);
  EXPECT_EQ(j["bbox_max"][0], 3.0);
  EXPECT_EQ(j["format"], "obj");
}

TEST(CliInfo, TextMentionsCounts) {
  const std::string example = std::string(JODTUNE_SOURCE_DIR) + "/examples/data/tetra_cube.obj";
  const auto r = run_jodtune({"info", example});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("16"), std::string::npos);
}

TEST(CliInfo, BrokenInputsFailCleanly) {
  jt::test::TempDir dir;
  std::filesystem::create_directory(dir.file("dir.obj"));
  const std::vector<std::pair<std::string, std::string>> files = {
      {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n"},
      {"nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
      {"empty.ply", ""},
      {"garbage.ply", std::string("\x01\x02\x00\x7f\xff", 5)},
      {"trunc.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n\x01\x02"},
      {"lie.off", "OFF\n100000000 1 0\n0 0 0\n"},
      {"garbage.stl", "not an stl"},
      {"garbage.glb", "glTF\x02\x00\x00\x00garbagegarbage"},
      {"garbage.gltf", "{\"asset\": 3"},
      {"garbage.drc", "DRACO\x02\x02\x01\x01garbage"},
      {"text.drc", "hello"},
      {"unknown.xyz", "v 0 0 0\n"},
  };
  std::vector<std::string> paths;
  for (const auto& [name, bytes] : files) paths.push_back(dir.write(name, bytes).string());
  paths.push_back(dir.file("dir.obj").string());
  paths.push_back(dir.file("missing.obj").string());
  for (const std::string& path : paths) {
    SCOPED_TRACE(path);
    const auto r = run_jodtune({"info", path, "--json"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_LT(r.exit_code, 128) << "killed by a signal";
    EXPECT_TRUE(r.out.empty()) << r.out;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
  }
}

// Inputs the fuzzers once crashed on must now be rejected (or read) cleanly.
TEST(CliInfo, FuzzRegressionsDoNotCrash) {
  const auto dir = std::filesystem::path(JODTUNE_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
  std::size_t seen = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(e.path().string());
    const auto r = run_jodtune({"info", e.path().string(), "--json"});
    EXPECT_LT(r.exit_code, 128) << "killed by a signal";
    EXPECT_TRUE(r.exit_code == 0 || r.err.find(e.path().string()) != std::string::npos) << r.err;
    ++seen;
  }
  EXPECT_GE(seen, 2u);
}

TEST(CliInfo, EverySharedMesh) {
  JT_REQUIRE_SHARED();
  const auto r = run_jodtune({"info", (jt::test::shared_dir() / "meshes" / "igea.ply").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"], 134345);
  EXPECT_EQ(j["faces"], 268686);
  for (const auto& e : std::filesystem::directory_iterator(jt::test::shared_dir() / "meshes")) {
    if (e.path().extension() == ".md") continue;
    SCOPED_TRACE(e.path().string());
    const auto each = run_jodtune({"info", e.path().string(), "--json"});
    EXPECT_EQ(each.exit_code, 0) << each.err;
  }
}

}  // namespace
