// Every mesh in ../shared/meshes loads with the counts its README table gives.
#include <fstream>
#include <regex>
#include <sstream>

#include "core/mesh_io.h"
#include "support/test_support.h"

namespace {

struct Expected {
  std::string file;
  std::size_t vertices = 0, triangles = 0;
};

std::size_t parse_count(std::string s) {
  std::string digits;
  for (char c : s)
    if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
  return std::stoull(digits);
}

// Rows of the README table: | file | v / f lines | vertices / triangles | ...
std::vector<Expected> read_table(const std::filesystem::path& readme) {
  std::ifstream in(readme);
  std::vector<Expected> rows;
  std::string line;
  const std::regex row(
      R"(^\|\s*([^|\s]+\.(obj|ply|off|stl|glb|gltf|drc))\s*\|[^|]*\|\s*([0-9,]+)\s*/\s*([0-9,]+)\s*\|)");
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, row)) rows.push_back({m[1], parse_count(m[3]), parse_count(m[4])});
  return rows;
}

TEST(SharedMeshes, CountsMatchReadme) {
  JT_REQUIRE_SHARED();
  const auto dir = jt::test::shared_dir() / "meshes";
  const auto rows = read_table(dir / "README.md");
  ASSERT_GE(rows.size(), 10u) << "README table not parsed";
  for (const auto& row : rows) {
    SCOPED_TRACE(row.file);
    jt::LoadedMesh loaded = jt::load_mesh((dir / row.file).string());
    EXPECT_EQ(loaded.mesh.num_vertices(), row.vertices);
    EXPECT_EQ(loaded.mesh.num_faces(), row.triangles);
  }
}

TEST(SharedMeshes, BunnyDropsUnreferencedVertices) {
  JT_REQUIRE_SHARED();
  const auto loaded = jt::load_mesh((jt::test::shared_dir() / "meshes" / "stanford-bunny.obj").string());
  EXPECT_EQ(loaded.clean.dropped_unreferenced_vertices, 1113u);
  EXPECT_EQ(loaded.mesh.num_vertices(), 34834u);
}

TEST(SharedMeshes, SpotHasAttributes) {
  JT_REQUIRE_SHARED();
  const auto loaded = jt::load_mesh((jt::test::shared_dir() / "meshes" / "spot.obj").string());
  EXPECT_TRUE(loaded.mesh.has_texcoords());
  EXPECT_FALSE(loaded.mesh.has_normals()) << "spot.obj as shipped has no vn lines";
}

}  // namespace
