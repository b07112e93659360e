// Stanford PLY: ascii and binary (either byte order), any scalar type, list properties with any
// count/index types, `face` and `tristrips` elements; other elements and properties are read past.
// Every element count is checked against the bytes left before anything is allocated from it.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/mesh_readers.h"
#include "core/text_scan.h"

namespace jt {
namespace {

using detail::TextCursor;

enum class Scalar { i8, u8, i16, u16, i32, u32, f32, f64 };

int scalar_size(Scalar s) {
  switch (s) {
    case Scalar::i8:
    case Scalar::u8:
      return 1;
    case Scalar::i16:
    case Scalar::u16:
      return 2;
    case Scalar::i32:
    case Scalar::u32:
    case Scalar::f32:
      return 4;
    case Scalar::f64:
      return 8;
  }
  return 1;
}

bool parse_scalar(std::string_view t, Scalar& out) {
  static const std::pair<const char*, Scalar> kNames[] = {
      {"char", Scalar::i8},   {"int8", Scalar::i8},     {"uchar", Scalar::u8},   {"uint8", Scalar::u8},
      {"short", Scalar::i16}, {"int16", Scalar::i16},   {"ushort", Scalar::u16}, {"uint16", Scalar::u16},
      {"int", Scalar::i32},   {"int32", Scalar::i32},   {"uint", Scalar::u32},   {"uint32", Scalar::u32},
      {"float", Scalar::f32}, {"float32", Scalar::f32}, {"double", Scalar::f64}, {"float64", Scalar::f64}};
  for (const auto& [n, s] : kNames)
    if (t == n) return out = s, true;
  return false;
}

// What a vertex property means to the mesh.
enum class Role { none, x, y, z, nx, ny, nz, u, v, red, green, blue, indices };

struct Property {
  std::string name;
  Scalar type = Scalar::f32;
  bool is_list = false;
  Scalar count_type = Scalar::u8;
  Role role = Role::none;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> props;
};

enum class Format { ascii, binary_le, binary_be };

Role vertex_role(const std::string& n) {
  if (n == "x") return Role::x;
  if (n == "y") return Role::y;
  if (n == "z") return Role::z;
  if (n == "nx") return Role::nx;
  if (n == "ny") return Role::ny;
  if (n == "nz") return Role::nz;
  if (n == "s" || n == "u" || n == "texture_u" || n == "texture_s") return Role::u;
  if (n == "t" || n == "v" || n == "texture_v" || n == "texture_t") return Role::v;
  if (n == "red" || n == "r" || n == "diffuse_red") return Role::red;
  if (n == "green" || n == "g" || n == "diffuse_green") return Role::green;
  if (n == "blue" || n == "b" || n == "diffuse_blue") return Role::blue;
  return Role::none;
}

// Scale that maps a colour channel of this type to [0, 1].
double color_scale(Scalar s) {
  switch (s) {
    case Scalar::u8:
      return 1.0 / 255.0;
    case Scalar::u16:
      return 1.0 / 65535.0;
    case Scalar::f32:
    case Scalar::f64:
      return 1.0;
    default:
      return 1.0 / 255.0;
  }
}

// Binary values with bounds checks; errors give the byte offset.
class BinarySource {
 public:
  BinarySource(std::string_view data, std::size_t offset, bool big_endian, const std::string& name)
      : d_(data), p_(offset), big_(big_endian), name_(name) {}

  std::size_t remaining() const { return d_.size() - p_; }
  std::size_t offset() const { return p_; }

  double read(Scalar s, const char* what) {
    const int n = scalar_size(s);
    if (remaining() < static_cast<std::size_t>(n))
      throw MeshIoError(name_ + ": byte " + std::to_string(p_) + ": expected " + what + ", file ends");
    unsigned char b[8];
    std::memcpy(b, d_.data() + p_, n);
    p_ += n;
    if (big_) std::reverse(b, b + n);
    switch (s) {
      case Scalar::i8:
        return static_cast<std::int8_t>(b[0]);
      case Scalar::u8:
        return b[0];
      case Scalar::i16:
        return load<std::int16_t>(b);
      case Scalar::u16:
        return load<std::uint16_t>(b);
      case Scalar::i32:
        return load<std::int32_t>(b);
      case Scalar::u32:
        return load<std::uint32_t>(b);
      case Scalar::f32:
        return load<float>(b);
      case Scalar::f64:
        return load<double>(b);
    }
    return 0.0;
  }
  // Integers (counts, indices) read as double are exact up to 2^53, beyond any count we accept.
  std::int64_t read_int(Scalar s, const char* what) {
    const double v = read(s, what);
    if (s == Scalar::f32 || s == Scalar::f64) {
      if (!(v >= -9.0e15 && v <= 9.0e15) || v != static_cast<double>(static_cast<std::int64_t>(v)))
        throw MeshIoError(name_ + ": byte " + std::to_string(p_) + ": " + what + " is not an integer");
    }
    return static_cast<std::int64_t>(v);
  }
  void check_backing(std::uint64_t items, std::uint64_t bytes_each, const std::string& what) const {
    if (bytes_each && items > remaining() / bytes_each)
      throw MeshIoError(name_ + ": byte " + std::to_string(p_) + ": " + what + " needs " +
                        std::to_string(items) + " x " + std::to_string(bytes_each) + " bytes but only " +
                        std::to_string(remaining()) + " remain");
  }

 private:
  template <typename T>
  static double load(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof(T));
    return static_cast<double>(v);
  }
  std::string_view d_;
  std::size_t p_;
  bool big_;
  const std::string& name_;
};

// ASCII values: whitespace-separated numbers; errors give the line.
class AsciiSource {
 public:
  AsciiSource(std::string_view body, std::size_t first_line, const std::string& name)
      : in_(body, name), line_offset_(first_line - 1) {}
  std::size_t remaining() const { return static_cast<std::size_t>(in_.end() - in_.pos()); }
  double read(Scalar, const char* what) {
    in_.skip_space();
    double v;
    if (!in_.read_double(v)) fail_expected(what);
    return v;
  }
  std::int64_t read_int(Scalar s, const char* what) {
    in_.skip_space();
    std::int64_t v;
    if (s != Scalar::f32 && s != Scalar::f64) {
      if (!in_.read_int(v)) fail_expected(what);
      return v;
    }
    double d;
    if (!in_.read_double(d) || !(d >= -9.0e15 && d <= 9.0e15) || d != std::floor(d)) fail_expected(what);
    return static_cast<std::int64_t>(d);
  }
  // Every ASCII value takes at least two bytes (a digit and a separator); a count that needs more
  // than the rest of the file is a lie.
  void check_backing(std::uint64_t items, std::uint64_t values_each, const std::string& what) const {
    const std::uint64_t each = 2 * values_each;
    if (each && items > (remaining() + 1) / each)
      throw MeshIoError(in_.name() + ": line " + std::to_string(line()) + ": " + what + " needs " +
                        std::to_string(items) + " values but only " + std::to_string(remaining()) +
                        " bytes remain");
  }
  void expect_end() {
    in_.skip_space();
    if (!in_.at_end()) fail_expected("end of file after the last element");
  }

 private:
  std::size_t line() const { return in_.line() + line_offset_; }
  [[noreturn]] void fail_expected(const char* what) {
    std::string found = in_.at_end() ? std::string("end of file") : detail::quote_token(in_.token());
    throw MeshIoError(in_.name() + ": line " + std::to_string(line()) + ": expected " + what + ", found " +
                      found);
  }
  TextCursor in_;
  std::size_t line_offset_ = 0;
};

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;
  std::size_t body_line = 1;  // line where the ascii body starts
};

Header parse_header(std::string_view bytes, const std::string& name) {
  Header h;
  TextCursor in(bytes, name);
  if (in.token() != "ply" || !in.at_eol()) in.fail("not a PLY file (first line must be 'ply')");
  in.next_line();
  bool have_format = false;
  for (;;) {
    if (in.at_end()) in.fail("header ends without 'end_header'");
    const std::string_view key = in.token();
    if (key == "end_header") {
      if (!in.at_eol()) in.expected("end of line after end_header");
      while (!in.at_end() && *in.pos() != '\n') in.set_pos(in.pos() + 1);
      if (in.at_end()) in.fail("header ends without a newline after 'end_header'");
      in.set_pos(in.pos() + 1);
      h.body_offset = static_cast<std::size_t>(in.pos() - bytes.data());
      h.body_line = in.line() + 1;
      break;
    }
    if (key == "format") {
      const std::string_view f = in.token();
      if (f == "ascii")
        h.format = Format::ascii;
      else if (f == "binary_little_endian")
        h.format = Format::binary_le;
      else if (f == "binary_big_endian")
        h.format = Format::binary_be;
      else
        in.fail("unknown PLY format " + detail::quote_token(f));
      have_format = true;
    } else if (key == "element") {
      Element e;
      e.name = std::string(in.token());
      std::int64_t count;
      if (e.name.empty() || !in.read_int(count) || count < 0) in.expected("element name and count");
      e.count = static_cast<std::uint64_t>(count);
      h.elements.push_back(std::move(e));
    } else if (key == "property") {
      if (h.elements.empty()) in.fail("property before any element");
      Property p;
      std::string_view t = in.token();
      if (t == "list") {
        p.is_list = true;
        if (!parse_scalar(in.token(), p.count_type)) in.fail("unknown list count type");
        if (p.count_type == Scalar::f32 || p.count_type == Scalar::f64)
          in.fail("list count type must be an integer");
        t = in.token();
      }
      if (!parse_scalar(t, p.type)) in.fail("unknown property type " + detail::quote_token(t));
      p.name = std::string(in.token());
      if (p.name.empty()) in.expected("a property name");
      h.elements.back().props.push_back(std::move(p));
    } else if (key == "comment" || key == "obj_info" || key.empty()) {
    } else {
      in.fail("unknown header line " + detail::quote_token(key));
    }
    in.next_line();
  }
  if (!have_format) in.fail("header has no 'format' line");
  return h;
}

template <typename Source>
void read_body(Source& src, Header& h, Mesh& mesh, const std::string& name, CleanReport& report,
               bool& have_normals, bool& have_texcoords, bool& have_colors) {
  const bool binary = h.format != Format::ascii;
  for (Element& e : h.elements) {
    const bool is_vertex = e.name == "vertex";
    const bool is_face = e.name == "face";
    const bool is_strip = e.name == "tristrips";
    // Smallest size of one element: scalars plus list counts with empty lists.
    std::uint64_t min_each = 0;
    for (Property& p : e.props) {
      min_each += binary ? scalar_size(p.is_list ? p.count_type : p.type) : 1;
      if (is_vertex && !p.is_list) p.role = vertex_role(p.name);
      if ((is_face || is_strip) && p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index"))
        p.role = Role::indices;
    }
    src.check_backing(e.count, min_each, "element '" + e.name + "'");
    if (e.props.empty()) continue;  // nothing to read, however large the count

    if (is_vertex) {
      bool has[13] = {};
      for (const Property& p : e.props) has[static_cast<int>(p.role)] = true;
      if (!has[int(Role::x)] || !has[int(Role::y)] || !has[int(Role::z)])
        throw MeshIoError(name + ": vertex element lacks x, y or z");
      have_normals = has[int(Role::nx)] && has[int(Role::ny)] && has[int(Role::nz)];
      have_texcoords = has[int(Role::u)] && has[int(Role::v)];
      have_colors = has[int(Role::red)] && has[int(Role::green)] && has[int(Role::blue)];
      mesh.positions.resize(e.count);
      if (have_normals) mesh.normals.resize(e.count);
      if (have_texcoords) mesh.texcoords.resize(e.count);
      if (have_colors) mesh.colors.resize(e.count);
    }
    std::vector<std::int64_t> strip;
    for (std::uint64_t i = 0; i < e.count; ++i) {
      double val[13] = {};
      for (const Property& p : e.props) {
        if (!p.is_list) {
          double v = src.read(p.type, "a property value");
          if (p.role == Role::red || p.role == Role::green || p.role == Role::blue) v *= color_scale(p.type);
          val[static_cast<int>(p.role)] = v;
          continue;
        }
        const std::int64_t n = src.read_int(p.count_type, "a list count");
        if (n < 0)
          throw MeshIoError(name + ": element '" + e.name + "' " + std::to_string(i) +
                            ": negative list count");
        src.check_backing(static_cast<std::uint64_t>(n), binary ? scalar_size(p.type) : 1, "a list");
        if (p.role != Role::indices) {
          for (std::int64_t k = 0; k < n; ++k) src.read(p.type, "a list value");
          continue;
        }
        if (is_face) {
          if (n < 3)
            throw MeshIoError(name + ": face " + std::to_string(i) + " has " + std::to_string(n) +
                              " corners (at least 3 needed)");
          std::int64_t first = 0, prev = 0;
          for (std::int64_t k = 0; k < n; ++k) {
            const std::int64_t idx = src.read_int(p.type, "a vertex index");
            if (idx < 0 || idx > static_cast<std::int64_t>(UINT32_MAX - 1))
              throw MeshIoError(name + ": face " + std::to_string(i) + ": vertex index " +
                                std::to_string(idx) + " out of range");
            if (k == 0) first = idx;
            if (k >= 2) mesh.faces.push_back({std::uint32_t(first), std::uint32_t(prev), std::uint32_t(idx)});
            prev = idx;
          }
          if (n > 3) ++report.triangulated_polygons;  // fanned like OBJ
        } else {
          // Strips separated by -1; every second triangle of a strip is flipped to keep orientation.
          strip.clear();
          auto flush = [&]() {
            for (std::size_t k = 0; k + 2 < strip.size(); ++k) {
              const auto a = std::uint32_t(strip[k]), b = std::uint32_t(strip[k + 1]),
                         c = std::uint32_t(strip[k + 2]);
              mesh.faces.push_back(k % 2 == 0 ? Tri{a, b, c} : Tri{b, a, c});
            }
            strip.clear();
          };
          for (std::int64_t k = 0; k < n; ++k) {
            const std::int64_t idx = src.read_int(p.type, "a strip index");
            if (idx == -1) {
              flush();
              continue;
            }
            if (idx < 0 || idx > static_cast<std::int64_t>(UINT32_MAX - 1))
              throw MeshIoError(name + ": tristrips " + std::to_string(i) + ": vertex index " +
                                std::to_string(idx) + " out of range");
            strip.push_back(idx);
          }
          flush();
        }
      }
      if (is_vertex) {
        mesh.positions[i] = Vec3(val[int(Role::x)], val[int(Role::y)], val[int(Role::z)]);
        if (have_normals)
          mesh.normals[i] =
              Vec3f(float(val[int(Role::nx)]), float(val[int(Role::ny)]), float(val[int(Role::nz)]));
        if (have_texcoords) mesh.texcoords[i] = Vec2f(float(val[int(Role::u)]), float(val[int(Role::v)]));
        if (have_colors)
          mesh.colors[i] =
              Vec3f(float(val[int(Role::red)]), float(val[int(Role::green)]), float(val[int(Role::blue)]));
      }
    }
  }
}

}  // namespace

Mesh read_ply(std::string_view bytes, const std::string& name, CleanReport& report) {
  Header h = parse_header(bytes, name);
  std::size_t vertex_elements = 0;
  for (const Element& e : h.elements) vertex_elements += e.name == "vertex";
  if (vertex_elements != 1) throw MeshIoError(name + ": PLY needs exactly one 'vertex' element");
  for (const Element& e : h.elements)
    if (e.name == "vertex" && e.count > UINT32_MAX - 1) throw MeshIoError(name + ": too many vertices");

  Mesh mesh;
  bool have_normals = false, have_texcoords = false, have_colors = false;
  if (h.format == Format::ascii) {
    AsciiSource src(bytes.substr(h.body_offset), h.body_line, name);
    read_body(src, h, mesh, name, report, have_normals, have_texcoords, have_colors);
    src.expect_end();
  } else {
    BinarySource src(bytes, h.body_offset, h.format == Format::binary_be, name);
    read_body(src, h, mesh, name, report, have_normals, have_texcoords, have_colors);
    // Bytes left over mean the header's counts do not describe the file.
    if (src.remaining() != 0)
      throw MeshIoError(name + ": byte " + std::to_string(src.offset()) + ": " +
                        std::to_string(src.remaining()) +
                        " bytes after the last element (header counts do not match the data)");
  }
  // Per-vertex attributes index like the positions.
  if (have_normals) mesh.normal_faces = mesh.faces;
  if (have_texcoords) mesh.texcoord_faces = mesh.faces;
  return mesh;
}

}  // namespace jt
