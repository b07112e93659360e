// Every writer round-trips through the matching reader, and a failed write leaves nothing behind.
#include <cmath>

#include "core/draco_convert.h"
#include "core/mesh_io.h"
#include "core/mesh_writers.h"
#include "core/primitives.h"
#include "support/test_support.h"

namespace {

// A grid with a texture seam (each quad its own texcoords), per-corner normals and colours.
jt::Mesh attributed_mesh() {
  jt::Mesh m = jt::make_grid_plane(4, 2.0);
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    m.positions[v].z() = 0.1 * std::sin(static_cast<double>(v));
    m.colors.emplace_back(float(v % 3) / 2.0f, float(v % 5) / 4.0f, 0.5f);
  }
  m.normals = {jt::Vec3f(0, 0, 1), jt::Vec3f(0, 1, 0)};
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    m.normal_faces.push_back({std::uint32_t(f % 2), std::uint32_t(f % 2), 0});
    const auto t = static_cast<std::uint32_t>(m.texcoords.size());
    m.texcoords.emplace_back(0.1f * float(f % 7), 0.2f);
    m.texcoords.emplace_back(0.3f, 0.1f * float(f % 5));
    m.texcoords.emplace_back(0.9f, 0.8f);
    m.texcoord_faces.push_back({t, t + 1, t + 2});
  }
  return m;
}

// The corners of each face as positions, a representation independent of vertex numbering.
void expect_same_geometry(const jt::Mesh& a, const jt::Mesh& b, double tol) {
  ASSERT_EQ(a.num_faces(), b.num_faces());
  ASSERT_EQ(a.num_vertices(), b.num_vertices());
  for (std::size_t f = 0; f < a.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      ASSERT_LE((a.positions[a.faces[f][k]] - b.positions[b.faces[f][k]]).norm(), tol) << "face " << f;
}

void expect_same_attributes(const jt::Mesh& a, const jt::Mesh& b, float tol) {
  ASSERT_TRUE(b.has_normals());
  ASSERT_TRUE(b.has_texcoords());
  for (std::size_t f = 0; f < a.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      ASSERT_LE((a.normals[a.normal_faces[f][k]] - b.normals[b.normal_faces[f][k]]).norm(), tol);
      ASSERT_LE((a.texcoords[a.texcoord_faces[f][k]] - b.texcoords[b.texcoord_faces[f][k]]).norm(), tol);
    }
}

TEST(Writers, ObjRoundTripIsExact) {
  jt::test::TempDir dir;
  const jt::Mesh m = attributed_mesh();
  jt::save_mesh(m, dir.file("m.obj").string());
  const jt::LoadedMesh back = jt::load_mesh(dir.file("m.obj").string());
  expect_same_geometry(m, back.mesh, 0.0);
  expect_same_attributes(m, back.mesh, 0.0f);
  ASSERT_TRUE(back.mesh.has_colors());
  EXPECT_EQ(back.mesh.colors[7], m.colors[7]);
}

TEST(Writers, PlyRoundTripWithColoursAndExtraProperty) {
  jt::test::TempDir dir;
  const jt::Mesh m = attributed_mesh();
  std::vector<double> distortion(m.num_vertices());
  for (std::size_t v = 0; v < distortion.size(); ++v) distortion[v] = 0.25 * double(v);
  jt::save_ply(m, dir.file("m.ply").string(), {{"distortion", distortion}});
  const jt::LoadedMesh back = jt::load_mesh(dir.file("m.ply").string());
  expect_same_geometry(m, back.mesh, 0.0);
  ASSERT_TRUE(back.mesh.has_colors());
  for (std::size_t v = 0; v < m.num_vertices(); ++v)
    ASSERT_LE((back.mesh.colors[v] - m.colors[v]).norm(), 1.0f / 255.0f);
  EXPECT_THROW(jt::save_ply(m, dir.file("bad.ply").string(), {{"short", {1.0}}}), jt::MeshIoError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.ply")));
}

TEST(Writers, GlbRoundTripSplitsSeamsButReweldsGeometry) {
  jt::test::TempDir dir;
  const jt::Mesh m = attributed_mesh();
  const std::vector<std::uint8_t> bytes = jt::uncompressed_glb_bytes(m);
  jt::save_mesh(m, dir.file("m.glb").string());
  EXPECT_EQ(std::filesystem::file_size(dir.file("m.glb")), bytes.size());
  const jt::LoadedMesh back = jt::load_mesh(dir.file("m.glb").string());
  EXPECT_EQ(back.format, "glb");
  expect_same_geometry(m, back.mesh, 1e-6);
  expect_same_attributes(m, back.mesh, 1e-6f);
}

TEST(Writers, GlbOfPlainMeshHasNoSplit) {
  const jt::Mesh m = jt::make_icosphere(1.0, 2);
  const auto bytes = jt::uncompressed_glb_bytes(m);
  // Positions (12 B) per vertex and indices (4 B) per corner dominate; the JSON is small.
  const std::size_t payload = m.num_vertices() * 12 + m.num_faces() * 12;
  EXPECT_GE(bytes.size(), payload);
  EXPECT_LE(bytes.size(), payload + 2048);
}

TEST(Writers, DrcRoundTripWithinQuantization) {
  jt::test::TempDir dir;
  const jt::Mesh m = attributed_mesh();
  jt::save_mesh(m, dir.file("m.drc").string());
  const jt::LoadedMesh back = jt::load_mesh(dir.file("m.drc").string());
  EXPECT_EQ(back.format, "drc");
  ASSERT_EQ(back.mesh.num_vertices(), m.num_vertices());
  ASSERT_EQ(back.mesh.num_faces(), m.num_faces());
  // Draco reorders; compare the sets of face-corner positions through bounding box and area.
  const double step = m.bbox().largest_side() / ((1 << 16) - 1);
  EXPECT_NEAR(jt::surface_area(back.mesh), jt::surface_area(m), 1e-3);
  EXPECT_LE((back.mesh.bbox().min - m.bbox().min).norm(), 2 * step);
  EXPECT_TRUE(back.mesh.has_normals());
  EXPECT_TRUE(back.mesh.has_texcoords());
  EXPECT_TRUE(back.mesh.has_colors());
}

TEST(DracoConvert, RoundTripWithoutEncodingIsExactOnFloatGeometry) {
  jt::Mesh m = attributed_mesh();
  for (auto& p : m.positions) p = p.cast<float>().cast<double>();
  const auto dm = jt::to_draco_mesh(m);
  const jt::Mesh back = jt::from_draco_mesh(*dm);
  EXPECT_EQ(back.num_vertices(), m.num_vertices());
  expect_same_geometry(m, back, 0.0);
  expect_same_attributes(m, back, 0.0f);
  ASSERT_TRUE(back.has_colors());
  for (std::size_t v = 0; v < m.num_vertices(); ++v)
    ASSERT_LE((back.colors[v] - m.colors[v]).norm(), 1.0f / 255.0f);
}

TEST(DracoConvert, DuplicatePositionValuesAreWelded) {
  // Two triangles sharing an edge but with the shared corners stored twice.
  jt::Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.faces = {{0, 1, 2}, {3, 5, 4}};
  const jt::Mesh back = jt::from_draco_mesh(*jt::to_draco_mesh(m));
  EXPECT_EQ(back.num_vertices(), 4u);
  EXPECT_EQ(back.faces[0][1], back.faces[1][0]);
}

TEST(Writers, FailedWriteLeavesNoFile) {
  jt::test::TempDir dir;
  const jt::Mesh m = jt::make_icosphere(1.0, 1);
  // The target is an existing directory: the rename fails after the data was written.
  std::filesystem::create_directory(dir.file("taken.obj"));
  for (const std::string name : {"taken.obj"})
    EXPECT_THROW(jt::save_mesh(m, dir.file(name).string()), jt::MeshIoError);
  EXPECT_THROW(jt::save_mesh(m, (dir.path() / "no_such_dir" / "m.ply").string()), jt::MeshIoError);
  EXPECT_THROW(jt::save_mesh(m, dir.file("m.xyz").string()), jt::MeshIoError);
  EXPECT_THROW(jt::save_mesh(jt::Mesh{}, dir.file("empty.glb").string()), jt::MeshIoError);
  std::size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    entries += e.path().filename() != "taken.obj";
  EXPECT_EQ(entries, 0u);
}

TEST(Writers, OverwriteReplacesAtomically) {
  jt::test::TempDir dir;
  const std::string path = dir.file("m.ply").string();
  jt::save_mesh(jt::make_icosphere(1.0, 1), path);
  jt::save_mesh(jt::make_icosphere(1.0, 2), path);
  EXPECT_EQ(jt::load_mesh(path).mesh.num_faces(), 320u);
}

}  // namespace
