// Wavefront OBJ: v / vt / vn / f statements; polygons are fan-triangulated, negative indices count
// back from the last element defined so far. Parsing walks the file buffer with std::from_chars, so
// a line costs no allocation.
#include <cstdint>
#include <limits>

#include "core/mesh_readers.h"
#include "core/text_scan.h"

namespace jt {
namespace {

using detail::TextCursor;

struct Corner {
  std::int64_t v = 0, t = -1, n = -1;  // 0-based after resolution; -1 when the token has none
};

// Turns a 1-based (or negative, relative) OBJ index into a 0-based one. Positive indices are checked
// after the whole file is read (forward references occur in the wild); negative ones only make sense
// against what is defined so far.
std::int64_t resolve(TextCursor& in, std::int64_t index, std::size_t defined, const char* what) {
  if (index > 0) return index - 1;
  if (index == 0) in.fail(std::string(what) + " index 0 (OBJ indices start at 1)");
  const std::int64_t r = static_cast<std::int64_t>(defined) + index;
  if (r < 0)
    in.fail(std::string("relative ") + what + " index " + std::to_string(index) +
            " reaches before the first (" + std::to_string(defined) + " defined)");
  return r;
}

// Reads an integer directly after the cursor (no blanks), stopping at '/', blank or newline.
bool read_index(TextCursor& in, std::int64_t& out) {
  const char* s = in.pos();
  if (s < in.end() && *s == '+') ++s;
  auto [ptr, ec] = std::from_chars(s, in.end(), out);
  if (ec != std::errc()) return false;
  in.set_pos(ptr);
  return true;
}

bool at_separator(const TextCursor& in) {
  const char* p = in.pos();
  return p >= in.end() || detail::is_blank(*p) || *p == '\n' || *p == '#';
}

void read_vec(TextCursor& in, double* out, int n, const char* what) {
  for (int i = 0; i < n; ++i)
    if (!in.read_double(out[i])) in.expected(std::string(n == 2 ? "2" : "3") + " numbers for " + what);
}

bool keyword_is(std::string_view k, const char* s) { return k == s; }

bool ignored_statement(std::string_view k) {
  static const char* const kIgnored[] = {"o",     "g",        "s",        "usemtl",     "mtllib",   "l",
                                         "p",     "vp",       "mg",       "lod",        "maplib",   "usemap",
                                         "bevel", "c_interp", "d_interp", "shadow_obj", "trace_obj"};
  for (const char* s : kIgnored)
    if (k == s) return true;
  return false;
}

bool freeform_statement(std::string_view k) {
  static const char* const kFreeform[] = {"cstype", "deg",  "bmat", "step", "curv", "curv2", "surf",
                                          "parm",   "trim", "hole", "scrv", "sp",   "end",   "con"};
  for (const char* s : kFreeform)
    if (k == s) return true;
  return false;
}

}  // namespace

Mesh read_obj(std::string_view bytes, const std::string& name, CleanReport& report) {
  Mesh mesh;
  TextCursor in(bytes, name);
  std::vector<Corner> corners;
  corners.reserve(16);
  std::int64_t max_v = -1, max_t = -1, max_n = -1;  // largest positive references, checked at the end
  std::size_t max_v_line = 0, max_t_line = 0, max_n_line = 0;
  std::size_t faces_with_t = 0, faces_with_n = 0, polygons = 0;
  std::size_t colored_vertices = 0;

  while (!in.at_end()) {
    if (in.at_eol()) {
      in.next_line();
      continue;
    }
    const std::string_view key = in.token();
    if (keyword_is(key, "v")) {
      double p[3];
      read_vec(in, p, 3, "a vertex");
      double extra[4];
      int n_extra = 0;
      while (n_extra < 4 && in.read_double(extra[n_extra])) ++n_extra;
      if (!in.at_eol()) in.expected("end of line after vertex coordinates");
      mesh.positions.emplace_back(p[0], p[1], p[2]);
      // "v x y z r g b" is the common per-vertex colour extension; a lone 4th value is the weight w.
      if (n_extra == 3 || n_extra == 4) {
        mesh.colors.resize(mesh.positions.size(), Vec3f::Zero());
        mesh.colors.back() = Vec3f(float(extra[0]), float(extra[1]), float(extra[2]));
        ++colored_vertices;
      } else if (n_extra == 2) {
        in.fail("vertex with 5 numbers (expected x y z [w] or x y z r g b)");
      }
    } else if (keyword_is(key, "vt")) {
      double t[3] = {0, 0, 0};
      if (!in.read_double(t[0])) in.expected("a texture coordinate");
      if (in.read_double(t[1])) in.read_double(t[2]);
      if (!in.at_eol()) in.expected("end of line after texture coordinates");
      mesh.texcoords.emplace_back(float(t[0]), float(t[1]));
    } else if (keyword_is(key, "vn")) {
      double n[3];
      read_vec(in, n, 3, "a normal");
      if (!in.at_eol()) in.expected("end of line after normal");
      mesh.normals.emplace_back(float(n[0]), float(n[1]), float(n[2]));
    } else if (keyword_is(key, "f")) {
      corners.clear();
      bool all_t = true, all_n = true;
      while (!in.at_eol()) {
        Corner c;
        std::int64_t raw;
        if (!read_index(in, raw)) in.expected("a vertex index");
        c.v = resolve(in, raw, mesh.positions.size(), "vertex");
        if (raw > max_v) max_v = raw, max_v_line = in.line();
        if (in.pos() < in.end() && *in.pos() == '/') {
          in.set_pos(in.pos() + 1);
          if (in.pos() < in.end() && *in.pos() != '/' && !at_separator(in)) {
            if (!read_index(in, raw)) in.expected("a texture coordinate index");
            c.t = resolve(in, raw, mesh.texcoords.size(), "texture coordinate");
            if (raw > max_t) max_t = raw, max_t_line = in.line();
          }
          if (in.pos() < in.end() && *in.pos() == '/') {
            in.set_pos(in.pos() + 1);
            if (!read_index(in, raw)) in.expected("a normal index");
            c.n = resolve(in, raw, mesh.normals.size(), "normal");
            if (raw > max_n) max_n = raw, max_n_line = in.line();
          }
        }
        if (!at_separator(in)) in.expected("a face corner 'v', 'v/vt', 'v//vn' or 'v/vt/vn'");
        all_t = all_t && c.t >= 0;
        all_n = all_n && c.n >= 0;
        corners.push_back(c);
      }
      if (corners.size() < 3)
        in.fail("face with " + std::to_string(corners.size()) + " corners (at least 3 needed)");
      if (corners.size() > 3) ++polygons;
      // A fan from the first corner: n-2 triangles, the attribute triples split the same way.
      for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
        const Corner &a = corners[0], &b = corners[k], &c = corners[k + 1];
        mesh.faces.push_back({std::uint32_t(a.v), std::uint32_t(b.v), std::uint32_t(c.v)});
        // A face without an attribute adds no triple; the attribute is then dropped below, since
        // the triples only line up with the faces when every face has one.
        if (all_t)
          mesh.texcoord_faces.push_back({std::uint32_t(a.t), std::uint32_t(b.t), std::uint32_t(c.t)});
        if (all_n) mesh.normal_faces.push_back({std::uint32_t(a.n), std::uint32_t(b.n), std::uint32_t(c.n)});
        faces_with_t += all_t;
        faces_with_n += all_n;
      }
    } else if (ignored_statement(key)) {
      // Grouping, smoothing, materials, display attributes, lines, points and parameter-space
      // vertices do not change the triangle surface.
    } else if (freeform_statement(key)) {
      in.fail("free-form geometry (" + detail::quote_token(key) + ") is not supported; only polygons are");
    } else {
      in.fail("unknown OBJ statement " + detail::quote_token(key));
    }
    in.next_line();
  }

  auto range_check = [&](std::int64_t max, std::size_t count, std::size_t line, const char* what) {
    if (max > static_cast<std::int64_t>(count))
      throw MeshIoError(name + ": line " + std::to_string(line) + ": " + what + " index " +
                        std::to_string(max) + " out of range (file defines " + std::to_string(count) + ")");
  };
  range_check(max_v, mesh.positions.size(), max_v_line, "vertex");
  if (mesh.positions.size() > std::numeric_limits<std::uint32_t>::max() - 1)
    throw MeshIoError(name + ": more than 2^32-1 vertices");
  if (faces_with_t == mesh.faces.size() && !mesh.faces.empty())
    range_check(max_t, mesh.texcoords.size(), max_t_line, "texture coordinate");
  else
    mesh.texcoords.clear(), mesh.texcoord_faces.clear();
  if (faces_with_n == mesh.faces.size() && !mesh.faces.empty())
    range_check(max_n, mesh.normals.size(), max_n_line, "normal");
  else
    mesh.normals.clear(), mesh.normal_faces.clear();
  if (colored_vertices != mesh.positions.size()) mesh.colors.clear();
  report.triangulated_polygons += polygons;
  return mesh;
}

}  // namespace jt
