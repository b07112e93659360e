// STL, binary or ASCII. STL stores each triangle's corners separately, so equal positions are
// welded (sort-based, exact equality) into shared vertices.
#include <cstring>

#include "core/mesh_readers.h"
#include "core/text_scan.h"
#include "core/weld.h"

namespace jt {
namespace {

// Corner positions, three per triangle, become unique vertices plus faces.
Mesh weld(std::vector<Vec3>& corners, const std::string& name) {
  const std::size_t n = corners.size();
  // NaN would break the sort's ordering, so it is rejected before welding.
  for (std::size_t c = 0; c < n; ++c)
    if (!corners[c].allFinite())
      throw MeshIoError(name + ": triangle " + std::to_string(c / 3) +
                        " has a non-finite coordinate (NaN or Inf)");
  Mesh mesh;
  const std::vector<std::uint32_t> vertex = weld_exact(corners, mesh.positions);
  mesh.faces.resize(n / 3);
  for (std::size_t c = 0; c < n; ++c) mesh.faces[c / 3][c % 3] = vertex[c];
  return mesh;
}

Mesh read_binary(std::string_view bytes, std::uint32_t count, const std::string& name) {
  std::vector<Vec3> corners(static_cast<std::size_t>(count) * 3);
  for (std::size_t t = 0; t < count; ++t) {
    const char* rec = bytes.data() + 84 + 50 * t + 12;  // skip the facet normal
    float v[9];
    std::memcpy(v, rec, sizeof v);
    for (int k = 0; k < 3; ++k) corners[3 * t + k] = Vec3(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
  }
  return weld(corners, name);
}

void expect_word(detail::TextCursor& in, const char* word) {
  in.skip_space();
  const char* at = in.pos();
  if (in.token() != word) {
    in.set_pos(at);
    in.expected(std::string("'") + word + "'");
  }
}

Mesh read_ascii(std::string_view bytes, const std::string& name) {
  detail::TextCursor in(bytes, name);
  std::vector<Vec3> corners;
  std::size_t solids = 0;
  for (;;) {
    in.skip_space();
    if (in.at_end()) break;
    expect_word(in, "solid");
    ++solids;
    in.next_line();  // the solid's name
    for (;;) {
      in.skip_space();
      const char* at = in.pos();
      const std::string_view word = in.token();
      if (word == "endsolid") {
        in.next_line();
        break;
      }
      if (word != "facet") {
        in.set_pos(at);
        in.expected("'facet' or 'endsolid'");
      }
      expect_word(in, "normal");
      double ignored;
      for (int k = 0; k < 3; ++k)
        if (!in.read_double(ignored)) in.expected("3 normal components");
      expect_word(in, "outer");
      expect_word(in, "loop");
      for (int c = 0; c < 3; ++c) {
        expect_word(in, "vertex");
        double p[3];
        for (double& x : p)
          if (!in.read_double(x)) in.expected("3 vertex coordinates");
        corners.emplace_back(p[0], p[1], p[2]);
      }
      expect_word(in, "endloop");
      expect_word(in, "endfacet");
      if (corners.size() / 3 > UINT32_MAX / 4) in.fail("too many triangles");
    }
  }
  if (solids == 0) throw MeshIoError(name + ": no 'solid' in ASCII STL");
  return weld(corners, name);
}

}  // namespace

Mesh read_stl(std::string_view bytes, const std::string& name, CleanReport&) {
  if (bytes.size() >= 84) {
    std::uint32_t count;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (84 + 50 * static_cast<std::uint64_t>(count) == bytes.size()) return read_binary(bytes, count, name);
  }
  std::size_t first = 0;
  while (first < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[first]))) ++first;
  if (bytes.substr(first, 5) == "solid") {
    // "solid" also opens many binary headers; only a NUL-free file is taken as text.
    if (bytes.find('\0') == std::string_view::npos) return read_ascii(bytes, name);
  }
  if (bytes.size() < 84)
    throw MeshIoError(name + ": byte 0: too short for binary STL (84-byte header) and not ASCII");
  std::uint32_t count;
  std::memcpy(&count, bytes.data() + 80, 4);
  throw MeshIoError(name + ": byte 80: binary STL header says " + std::to_string(count) + " triangles (" +
                    std::to_string(84 + 50 * static_cast<std::uint64_t>(count)) +
                    " bytes) but the file has " + std::to_string(bytes.size()) + " bytes");
}

}  // namespace jt
