// PLY: ascii and both binary byte orders, every scalar type, face lists and tristrips, skipped
// elements and properties, and the broken files a header can describe.
#include <cstring>

#include "core/mesh_io.h"
#include "core/mesh_readers.h"
#include "support/test_support.h"

namespace {

// Appends `v` as the PLY scalar `type` in the given byte order.
void put(std::string& out, const std::string& type, double v, bool big) {
  unsigned char b[8];
  int n = 0;
  auto store = [&](auto x) {
    n = sizeof x;
    std::memcpy(b, &x, n);
  };
  if (type == "char") store(static_cast<std::int8_t>(v));
  if (type == "uchar") store(static_cast<std::uint8_t>(v));
  if (type == "short") store(static_cast<std::int16_t>(v));
  if (type == "ushort") store(static_cast<std::uint16_t>(v));
  if (type == "int") store(static_cast<std::int32_t>(v));
  if (type == "uint") store(static_cast<std::uint32_t>(v));
  if (type == "float") store(static_cast<float>(v));
  if (type == "double") store(v);
  if (big) std::reverse(b, b + n);
  out.append(reinterpret_cast<const char*>(b), n);
}

// A square (two triangles as one quad face) with an extra element and extra properties to skip.
std::string square_ply(const std::string& format, const std::string& coord_type,
                       const std::string& count_type, const std::string& index_type) {
  const bool ascii = format == "ascii", big = format == "binary_big_endian";
  std::string h = "ply\nformat " + format + " 1.0\ncomment test\nobj_info x\n";
  h += "element vertex 4\nproperty " + coord_type + " x\nproperty " + coord_type + " y\nproperty " +
       coord_type + " z\nproperty uchar quality\nproperty list uchar int junk\n";
  h += "element face 1\nproperty list " + count_type + " " + index_type +
       " vertex_indices\nproperty float w\n";
  h += "element camera 2\nproperty float cx\nproperty list uchar float stuff\nend_header\n";
  const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  std::string body;
  for (const auto& v : p) {
    if (ascii) {
      body += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + " 7 2 5 6\n";
    } else {
      for (double c : v) put(body, coord_type, c, big);
      put(body, "uchar", 7, big);
      put(body, "uchar", 2, big);
      put(body, "int", 5, big);
      put(body, "int", 6, big);
    }
  }
  if (ascii) {
    body += "4 0 1 2 3 0.5\n1.5 0\n2.5 2 1 1\n";
  } else {
    put(body, count_type, 4, big);
    for (int i = 0; i < 4; ++i) put(body, index_type, i, big);
    put(body, "float", 0.5, big);
    put(body, "float", 1.5, big);
    put(body, "uchar", 0, big);
    put(body, "float", 2.5, big);
    put(body, "uchar", 2, big);
    put(body, "float", 1, big);
    put(body, "float", 1, big);
  }
  return h + body;
}

jt::LoadedMesh load_bytes(const std::string& bytes) {
  jt::test::TempDir dir;
  return jt::load_mesh(dir.write("m.ply", bytes).string());
}

std::string load_error(const std::string& bytes) {
  try {
    load_bytes(bytes);
  } catch (const jt::MeshIoError& e) {
    return e.what();
  }
  return "";
}

TEST(PlyReader, EveryFormatAndScalarType) {
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"})
    for (const std::string coord : {"float", "double", "short", "int", "uchar", "char", "ushort", "uint"})
      for (const std::string count : {"uchar", "int", "ushort"})
        for (const std::string index : {"int", "uint", "ushort", "uchar", "short"}) {
          SCOPED_TRACE(format + " " + coord + " " + count + " " + index);
          const auto m = load_bytes(square_ply(format, coord, count, index));
          ASSERT_EQ(m.mesh.num_vertices(), 4u);
          ASSERT_EQ(m.mesh.num_faces(), 2u);
          EXPECT_EQ(m.clean.triangulated_polygons, 1u);
          EXPECT_EQ(m.mesh.positions[2], jt::Vec3(1, 1, 0));
          EXPECT_EQ(m.mesh.faces[1], (jt::Tri{0, 2, 3}));
        }
}

TEST(PlyReader, TristripsWithSeparatorsAlternateOrientation) {
  // Strip 0 1 2 3 gives (0,1,2) and (2,1,3); after -1 a second strip 4 5 6.
  std::string h =
      "ply\nformat binary_little_endian 1.0\nelement vertex 7\nproperty float x\nproperty float y\nproperty "
      "float "
      "z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n";
  std::string body;
  for (int i = 0; i < 7; ++i) {
    put(body, "float", i % 2, false);
    put(body, "float", i / 2, false);
    put(body, "float", i >= 4 ? 1 : 0, false);
  }
  const int strip[] = {0, 1, 2, 3, -1, 4, 5, 6};
  put(body, "int", 8, false);
  for (int i : strip) put(body, "int", i, false);
  const auto m = load_bytes(h + body);
  ASSERT_EQ(m.mesh.num_faces(), 3u);
  EXPECT_EQ(m.mesh.faces[0], (jt::Tri{0, 1, 2}));
  EXPECT_EQ(m.mesh.faces[1], (jt::Tri{2, 1, 3}));
  EXPECT_EQ(m.mesh.faces[2], (jt::Tri{4, 5, 6}));
  // Both triangles of the first strip face the same way.
  EXPECT_GT(jt::face_normal(m.mesh, 0).dot(jt::face_normal(m.mesh, 1)), 0.99);
}

TEST(PlyReader, ColoursNormalsTexcoords) {
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "property float nx\nproperty float ny\nproperty float nz\nproperty float s\nproperty float t\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\n"
      "property list uchar int vertex_index\nend_header\n"
      "0 0 0 0 0 1 0 0 255 0 0\n1 0 0 0 0 1 1 0 0 255 0\n0 1 0 0 0 1 0 1 0 0 255\n3 0 1 2\n";
  const auto m = load_bytes(text);
  ASSERT_TRUE(m.mesh.has_colors());
  ASSERT_TRUE(m.mesh.has_normals());
  ASSERT_TRUE(m.mesh.has_texcoords());
  EXPECT_FLOAT_EQ(m.mesh.colors[1].y(), 1.0f);
  EXPECT_FLOAT_EQ(m.mesh.texcoords[2].y(), 1.0f);
  EXPECT_EQ(m.mesh.normal_faces[0], m.mesh.faces[0]);
}

TEST(PlyReader, BrokenFiles) {
  const std::string good = square_ply("binary_little_endian", "float", "uchar", "int");
  const std::string header_end = "end_header\n";
  const std::size_t body_at = good.find(header_end) + header_end.size();
  std::string bad_index = square_ply("ascii", "float", "uchar", "int");
  bad_index.replace(bad_index.find("4 0 1 2 3"), 9, "4 0 1 2 9");
  std::string negative = square_ply("ascii", "float", "uchar", "int");
  negative.replace(negative.find("4 0 1 2 3"), 9, "4 0 1 -2 3");
  std::string nan = square_ply("ascii", "float", "uchar", "int");
  nan.replace(nan.find("1.000000 1.000000"), 8, "nan     ");
  std::string lying = good;
  lying.replace(lying.find("element vertex 4"), 16, "element vertex 5");
  std::string fewer = good;
  fewer.replace(fewer.find("element vertex 4"), 16, "element vertex 3");
  std::string huge = good;
  huge.replace(huge.find("element vertex 4"), 16, "element vertex 4000000000");
  std::string huge_list = good.substr(0, body_at);
  for (int i = 0; i < 4; ++i) {
    for (int k = 0; k < 3; ++k) put(huge_list, "float", 0, false);
    put(huge_list, "uchar", 1, false);
    put(huge_list, "uchar", 0, false);
  }
  huge_list.replace(huge_list.find("list uchar int vertex_indices"), 29, "list uint int vertex_indices");
  put(huge_list, "uint", 3000000000.0, false);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"truncated body", good.substr(0, good.size() - 7)},
      {"truncated header", good.substr(0, 40)},
      {"header only", good.substr(0, body_at)},
      {"index out of range", bad_index},
      {"negative index", negative},
      {"nan coordinate", nan},
      {"header claims more vertices", lying},
      {"header claims fewer vertices", fewer},
      {"huge vertex count", huge},
      {"huge list count", huge_list},
      {"no vertex element", "ply\nformat ascii 1.0\nelement face 0\nend_header\n"},
      {"zero vertices",
       "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty "
       "float z\nend_header\n"},
      {"unknown format", "ply\nformat binary_middle_endian 1.0\nend_header\n"},
      {"unknown type", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n"},
      {"not ply", "plx\nformat ascii 1.0\n"},
      {"garbage", std::string("\x00\x01\x02\x03\xff\xfe\xfd", 7)},
      {"huge element without properties",
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty "
       "float y\nproperty float z\nelement junk 999999999999999\nend_header\n0 0 0\n"},
  };
  for (const auto& [what, bytes] : cases) {
    SCOPED_TRACE(what);
    const std::string err = load_error(bytes);
    ASSERT_FALSE(err.empty());
    EXPECT_NE(err.find("m.ply"), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
  }
}

TEST(PlyReader, TruncatedBinaryNamesByteOffset) {
  const std::string good = square_ply("binary_little_endian", "float", "uchar", "int");
  const std::string err = load_error(good.substr(0, good.size() - 20));
  EXPECT_NE(err.find("byte "), std::string::npos) << err;
}

}  // namespace
