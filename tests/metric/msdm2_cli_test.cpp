// `jodtune metric` end to end on files the test writes, and the map colour ramp.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "core/mesh_io.h"
#include "core/primitives.h"
#include "metric/geometry/distortion_colormap.h"
#include "metric/msdm2/msdm2.h"
#include "support/test_support.h"

namespace {

TEST(Msdm2Cli, JsonHasEveryDirectionAndMapIsWritten) {
  jt::test::TempDir dir;
  const jt::Mesh a = jt::make_torus(1.0, 0.35, 64, 32);
  jt::Mesh b = a;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.004, 0.004);
  for (auto& p : b.positions) p += jt::Vec3(u(rng), u(rng), u(rng));
  const auto ref_path = dir.file("ref.obj").string(), test_path = dir.file("test.obj").string();
  jt::save_mesh(a, ref_path);
  jt::save_mesh(b, test_path);
  const auto map_path = dir.file("map.ply").string();

  const auto run = jt::test::run_jodtune({"metric", ref_path, test_path, "--json", "--map", map_path});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  const auto& m = j.at("metrics").at("msdm2");
  // The library on the files as loaded gives the same numbers.
  const auto expected = jt::metric::msdm2(jt::load_mesh(ref_path).mesh, jt::load_mesh(test_path).mesh);
  EXPECT_NEAR(m.at("symmetric").get<double>(), expected.symmetric, 1e-12);
  EXPECT_NEAR(m.at("test_to_ref").get<double>(), expected.test_to_ref, 1e-12);
  EXPECT_NEAR(m.at("ref_to_test").get<double>(), expected.ref_to_test, 1e-12);
  EXPECT_GT(j.at("seconds").get<double>(), 0.0);

  const jt::Mesh map = jt::load_mesh(map_path).mesh;
  EXPECT_EQ(map.num_vertices(), b.num_vertices());
  EXPECT_TRUE(map.has_colors());
}

TEST(Msdm2Cli, BadInputsFailWithOneLine) {
  jt::test::TempDir dir;
  const auto ref_path = dir.file("ref.obj").string();
  jt::save_mesh(jt::make_icosphere(1.0, 2), ref_path);
  const auto missing = jt::test::run_jodtune({"metric", ref_path, dir.file("missing.obj").string()});
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.err.find("missing.obj"), std::string::npos) << missing.err;
  const auto bogus = jt::test::run_jodtune({"metric", ref_path, ref_path, "--metric", "bogus"});
  EXPECT_NE(bogus.exit_code, 0);
  EXPECT_NE(bogus.err.find("bogus"), std::string::npos) << bogus.err;
}

TEST(DistortionColormap, RampEndsAndNan) {
  using jt::metric::ramp_color;
  EXPECT_EQ(ramp_color(0.0, 0.0, 1.0), jt::Vec3f(0, 0, 1));
  EXPECT_EQ(ramp_color(1.0, 0.0, 1.0), jt::Vec3f(1, 0, 0));
  EXPECT_EQ(ramp_color(7.0, 0.0, 1.0), jt::Vec3f(1, 0, 0));
  EXPECT_EQ(ramp_color(0.5, 0.0, 1.0), jt::Vec3f(0, 1, 0));
  EXPECT_EQ(ramp_color(std::nan(""), 0.0, 1.0), jt::Vec3f(0.5f, 0.5f, 0.5f));
  const auto colors = jt::metric::distortion_colors({0.0, 0.2, 0.4});
  EXPECT_EQ(colors[0], jt::Vec3f(0, 0, 1));
  EXPECT_EQ(colors[2], jt::Vec3f(1, 0, 0));
}

}  // namespace
