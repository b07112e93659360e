// OFF and STL readers.
#include <cstring>

#include "core/mesh_io.h"
#include "support/test_support.h"

namespace {

jt::LoadedMesh load_bytes(const std::string& name, const std::string& bytes) {
  jt::test::TempDir dir;
  return jt::load_mesh(dir.write(name, bytes).string());
}

std::string load_error(const std::string& name, const std::string& bytes) {
  try {
    load_bytes(name, bytes);
  } catch (const jt::MeshIoError& e) {
    return e.what();
  }
  return "";
}

TEST(OffReader, PlainAndColoured) {
  const auto m = load_bytes("m.off", "OFF\n# square\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  EXPECT_EQ(m.mesh.num_faces(), 2u);
  EXPECT_EQ(m.clean.triangulated_polygons, 1u);
  EXPECT_FALSE(m.mesh.has_colors());
  const auto c =
      load_bytes("c.off", "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n");
  ASSERT_TRUE(c.mesh.has_colors());
  EXPECT_FLOAT_EQ(c.mesh.colors[0].x(), 1.0f);
  EXPECT_FLOAT_EQ(c.mesh.colors[2].z(), 1.0f);
  // Counts on the header line, face colours after the indices.
  const auto d = load_bytes("d.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 0.5 0.5 0.5\n");
  EXPECT_EQ(d.mesh.num_faces(), 1u);
}

TEST(OffReader, Broken) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"index out of range", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"},
      {"negative index", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"},
      {"missing vertex", "OFF\n3 1 0\n0 0 0\n1 0 0\n3 0 1 2\n"},
      {"huge counts", "OFF\n900000000 900000000 0\n0 0 0\n"},
      {"nan", "OFF\n3 1 0\n0 0 nan\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"no header", "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"trailing junk", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\nextra\n"},
      {"huge corner count", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n"},
      {"zero vertices", "OFF\n0 0 0\n"},
  };
  for (const auto& [what, text] : cases) {
    SCOPED_TRACE(what);
    const std::string err = load_error("m.off", text);
    ASSERT_FALSE(err.empty());
    EXPECT_NE(err.find("m.off"), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
  }
}

std::string binary_stl(const std::vector<std::array<float, 9>>& tris) {
  std::string s(80, ' ');
  const std::uint32_t n = static_cast<std::uint32_t>(tris.size());
  s.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    const float normal[3] = {0, 0, 1};
    s.append(reinterpret_cast<const char*>(normal), 12);
    s.append(reinterpret_cast<const char*>(t.data()), 36);
    s.append(2, '\0');
  }
  return s;
}

TEST(StlReader, BinaryWeldsSharedCorners) {
  const auto m = load_bytes("m.stl", binary_stl({{0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 0, 1, 1, 0, 0, 1, 0}}));
  EXPECT_EQ(m.mesh.num_vertices(), 4u);
  EXPECT_EQ(m.mesh.num_faces(), 2u);
  EXPECT_EQ(m.mesh.faces[1][0], m.mesh.faces[0][0]);
}

TEST(StlReader, BinaryWhoseHeaderStartsWithSolid) {
  std::string s = binary_stl({{0, 0, 0, 1, 0, 0, 1, 1, 0}});
  s.replace(0, 5, "solid");
  EXPECT_EQ(load_bytes("m.stl", s).mesh.num_faces(), 1u);
}

TEST(StlReader, Ascii) {
  const std::string text =
      "solid sq\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 1 1 0\n"
      "  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 1 0\n"
      "   vertex 0 1 0\n  endloop\n endfacet\nendsolid sq\n";
  const auto m = load_bytes("m.stl", text);
  EXPECT_EQ(m.mesh.num_vertices(), 4u);
  EXPECT_EQ(m.mesh.num_faces(), 2u);
}

TEST(StlReader, Broken) {
  const std::string good = binary_stl({{0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 0, 1, 1, 0, 0, 1, 0}});
  std::string lying = good;
  const std::uint32_t big = 1000000;
  std::memcpy(lying.data() + 80, &big, 4);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"truncated", good.substr(0, good.size() - 10)},
      {"count lies", lying},
      {"short", "abc"},
      {"ascii missing vertex",
       "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"
       "endfacet\nendsolid\n"},
      {"ascii nan",
       "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\nvertex 1 0 0\nvertex 0 1 0\n"
       "endloop\nendfacet\nendsolid\n"},
      {"ascii unterminated", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"},
      {"nan binary", binary_stl({{0, 0, 0, 1, 0, 0, 1, std::nanf(""), 0}})},
      {"zero triangles", binary_stl({})},
  };
  for (const auto& [what, bytes] : cases) {
    SCOPED_TRACE(what);
    const std::string err = load_error("m.stl", bytes);
    ASSERT_FALSE(err.empty());
    EXPECT_NE(err.find("m.stl"), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
  }
}

}  // namespace
