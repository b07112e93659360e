// `jodtune encode` end to end: the file it writes and what it prints.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/mesh_io.h"
#include "core/primitives.h"
#include "support/test_support.h"

namespace {

TEST(CliEncode, WritesGlbAndDrcAndReportsWhatItWrote) {
  jt::test::TempDir dir;
  const auto obj = dir.file("torus.obj");
  jt::save_mesh(jt::make_torus(2.0, 0.5, 40, 20), obj.string());
  std::size_t previous = 0;
  for (const int qp : {6, 11, 16}) {
    const auto out = dir.file("t" + std::to_string(qp) + ".glb");
    const auto r = jt::test::run_jodtune(
        {"encode", obj.string(), "--qp", std::to_string(qp), "--out", out.string(), "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["bytes"].get<std::size_t>(), std::filesystem::file_size(out));
    EXPECT_EQ(j["glb_bytes"], j["bytes"]);
    const jt::Mesh back = jt::load_mesh(out.string()).mesh;
    EXPECT_EQ(j["vertices"].get<std::size_t>(), back.num_vertices());
    EXPECT_EQ(j["faces"].get<std::size_t>(), back.num_faces());
    EXPECT_GT(j["bytes"].get<std::size_t>(), previous);
    EXPECT_GT(j["uncompressed_glb_bytes"].get<std::size_t>(), j["bytes"].get<std::size_t>());
    previous = j["bytes"];
  }
  const auto drc = dir.file("t.drc");
  const auto r =
      jt::test::run_jodtune({"encode", obj.string(), "--qp", "11", "--speed", "0", "--out", drc.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("bytes"), std::string::npos);
  EXPECT_EQ(jt::load_mesh(drc.string()).mesh.num_faces(), 1600u);
}

TEST(CliEncode, FailsWithOneLineNamingTheProblem) {
  jt::test::TempDir dir;
  const auto obj = dir.file("s.obj");
  jt::save_mesh(jt::make_icosphere(1.0, 2), obj.string());
  auto r = jt::test::run_jodtune({"encode", obj.string(), "--qp", "31", "--out", dir.file("s.glb").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("qp"), std::string::npos) << r.err;
  r = jt::test::run_jodtune({"encode", obj.string(), "--qp", "11", "--out", dir.file("s.stl").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("s.stl"), std::string::npos) << r.err;
  r = jt::test::run_jodtune(
      {"encode", dir.file("missing.obj").string(), "--qp", "11", "--out", dir.file("m.glb").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("missing.obj"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("m.glb")));
}

}  // namespace
