// Every shared mesh simplified to a quarter of its triangles (skipped without ../shared).
#include <gtest/gtest.h>

#include <filesystem>

#include "core/mesh_io.h"
#include "core/topology.h"
#include "lod/simplify.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> shared_meshes() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(jt::test::shared_dir() / "meshes"))
    if (entry.path().extension() != ".md") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(SimplifyRealMeshes, QuarterOfEveryMeshWithinOnePercentAndNoNewNonManifoldEdges) {
  JT_REQUIRE_SHARED();
  const auto files = shared_meshes();
  ASSERT_FALSE(files.empty());
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    const jt::Mesh mesh = jt::load_mesh(file.string()).mesh;
    jt::lod::SimplifyOptions opt;
    opt.ratio = 0.25;
    const auto r = jt::lod::simplify(mesh, opt);
    const std::size_t target = jt::lod::target_face_count(mesh.num_faces(), 0.25);
    EXPECT_EQ(r.faces, r.mesh.num_faces());
    if (r.reached_target)
      EXPECT_LE(std::abs(double(r.faces) - double(target)), 0.01 * double(target));
    else
      ADD_FAILURE() << "not reached: " << r.limit_reason;
    const auto before = jt::topology_facts(mesh), after = jt::topology_facts(r.mesh);
    EXPECT_LE(after.non_manifold_edges, before.non_manifold_edges);
    EXPECT_EQ(after.components, before.components);
    if (before.non_manifold_edges == 0) {
      EXPECT_EQ(after.non_manifold_edges, 0u);
    }
    EXPECT_EQ(r.mesh.has_texcoords(), mesh.has_texcoords());
    EXPECT_EQ(r.mesh.has_normals(), mesh.has_normals());
  }
}

}  // namespace
