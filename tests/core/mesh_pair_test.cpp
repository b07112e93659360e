// load_mesh_pair reads a REF/TEST pair side by side and reports errors as reading one after the
// other would.
#include <string>

#include "core/mesh_io.h"
#include "core/primitives.h"
#include "support/test_support.h"

namespace {

std::string what_load_mesh_pair_throws(const std::string& first, const std::string& second) {
  try {
    jt::load_mesh_pair(first, second);
  } catch (const jt::MeshIoError& e) {
    return e.what();
  }
  return "nothing thrown";
}

TEST(LoadMeshPair, ReadsBothFilesInOrder) {
  jt::test::TempDir dir;
  jt::save_mesh(jt::make_grid_plane(3, 1.0), dir.file("a.obj").string());
  jt::save_mesh(jt::make_grid_plane(5, 1.0), dir.file("b.ply").string());
  const auto [a, b] = jt::load_mesh_pair(dir.file("a.obj").string(), dir.file("b.ply").string());
  EXPECT_EQ(a.format, "obj");
  EXPECT_EQ(b.format, "ply");
  EXPECT_EQ(a.mesh.num_faces(), jt::make_grid_plane(3, 1.0).num_faces());
  EXPECT_EQ(b.mesh.num_faces(), jt::make_grid_plane(5, 1.0).num_faces());
}

TEST(LoadMeshPair, ReportsTheFileThatFailed) {
  jt::test::TempDir dir;
  jt::save_mesh(jt::make_grid_plane(3, 1.0), dir.file("good.obj").string());
  const std::string good = dir.file("good.obj").string();
  const std::string bad = dir.write("bad.obj", "v 0 0 0\nf 1 2 3\n").string();
  EXPECT_NE(what_load_mesh_pair_throws(good, bad).find("bad.obj"), std::string::npos);
  EXPECT_NE(what_load_mesh_pair_throws(bad, good).find("bad.obj"), std::string::npos);
}

TEST(LoadMeshPair, WhenBothFailTheFirstFilesErrorIsThrownEveryTime) {
  jt::test::TempDir dir;
  const std::string first = dir.write("first.obj", "v 0 0 0\nf 1 2 3\n").string();
  const std::string second = dir.write("second.obj", "v 0 0\n").string();
  for (int run = 0; run < 20; ++run) {
    const std::string what = what_load_mesh_pair_throws(first, second);
    ASSERT_NE(what.find("first.obj"), std::string::npos) << what;
  }
}

}  // namespace
