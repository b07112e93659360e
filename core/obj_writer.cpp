#include <charconv>
#include <cstring>

#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "core/mesh_writers.h"

namespace jt {
namespace {

// Appends shortest round-trip decimal text; OBJ output is rebuilt in a buffer flushed in blocks.
class TextOut {
 public:
  explicit TextOut(std::FILE* f, const std::string& path) : f_(f), path_(path) { buf_.reserve(1 << 20); }
  ~TextOut() = default;
  void str(const char* s) { buf_.append(s); }
  void num(double v) {
    char tmp[32];
    auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    buf_.append(tmp, r.ptr);
  }
  void idx(std::uint64_t v) {
    char tmp[24];
    auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    buf_.append(tmp, r.ptr);
  }
  void maybe_flush() {
    if (buf_.size() > (1u << 20)) flush();
  }
  void flush() {
    if (!buf_.empty() && std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size())
      throw MeshIoError(path_ + ": write failed: " + std::strerror(errno));
    buf_.clear();
  }

 private:
  std::FILE* f_;
  const std::string& path_;
  std::string buf_;
};

}  // namespace

void save_obj(const Mesh& mesh, const std::string& path) {
  write_file_atomically(path, [&](std::FILE* f) {
    TextOut out(f, path);
    out.str("# written by jodtune\n");
    const bool colors = mesh.has_colors();
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      out.str("v ");
      for (int k = 0; k < 3; ++k) out.num(mesh.positions[v][k]), out.str(k < 2 ? " " : "");
      if (colors)
        for (int k = 0; k < 3; ++k) out.str(" "), out.num(mesh.colors[v][k]);
      out.str("\n");
      out.maybe_flush();
    }
    const bool t = mesh.has_texcoords(), n = mesh.has_normals();
    if (t)
      for (const Vec2f& uv : mesh.texcoords)
        out.str("vt "), out.num(uv.x()), out.str(" "), out.num(uv.y()), out.str("\n");
    if (n)
      for (const Vec3f& nv : mesh.normals) {
        out.str("vn ");
        for (int k = 0; k < 3; ++k) out.num(nv[k]), out.str(k < 2 ? " " : "\n");
        out.maybe_flush();
      }
    for (std::size_t fi = 0; fi < mesh.faces.size(); ++fi) {
      out.str("f");
      for (int k = 0; k < 3; ++k) {
        out.str(" ");
        out.idx(mesh.faces[fi][k] + 1ull);
        if (t || n) out.str("/");
        if (t) out.idx(mesh.texcoord_faces[fi][k] + 1ull);
        if (n) out.str("/"), out.idx(mesh.normal_faces[fi][k] + 1ull);
      }
      out.str("\n");
      out.maybe_flush();
    }
    out.flush();
  });
}

}  // namespace jt
