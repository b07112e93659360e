// Every shared mesh encoded at qp 6, 11 and 16 (skipped without ../shared).
#include <gtest/gtest.h>

#include <filesystem>

#include "codecs/draco_codec.h"
#include "core/mesh_io.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;

TEST(DracoRealMeshes, GlbReadsBackAsDecodedAndBytesGrowWithQp) {
  JT_REQUIRE_SHARED();
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(jt::test::shared_dir() / "meshes"))
    if (entry.path().extension() != ".md") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  jt::test::TempDir dir;
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    const jt::Mesh mesh = jt::load_mesh(file.string()).mesh;
    std::vector<jt::codecs::Encoded> sweep;
    for (int qp : {6, 11, 16}) {
      jt::codecs::EncodeOptions o;
      o.qp = qp;
      sweep.push_back(jt::codecs::encode(mesh, o));
      const jt::codecs::Encoded& e = sweep.back();
      const std::size_t i = sweep.size() - 1;
      const fs::path glb = dir.file(file.stem().string() + "_" + std::to_string(e.qp) + ".glb");
      jt::codecs::write_encoded(mesh, o, glb.string());
      EXPECT_EQ(fs::file_size(glb), e.glb_bytes);
      const jt::Mesh back = jt::load_mesh(glb.string()).mesh;
      EXPECT_EQ(back.num_vertices(), e.decoded.num_vertices()) << "qp " << e.qp;
      EXPECT_EQ(back.num_faces(), e.decoded.num_faces()) << "qp " << e.qp;
      EXPECT_EQ(back.has_texcoords(), mesh.has_texcoords());
      if (i > 0) {
        EXPECT_GT(e.drc_bytes, sweep[i - 1].drc_bytes);
        EXPECT_GT(e.glb_bytes, sweep[i - 1].glb_bytes);
      }
    }
    EXPECT_LT(sweep.back().glb_bytes, jt::codecs::uncompressed_glb_size(mesh));
    // At 16 bits no vertex of these meshes merges with another.
    EXPECT_EQ(sweep.back().decoded.num_faces(), mesh.num_faces());
  }
}

}  // namespace
