#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "core/mesh_writers.h"

namespace jt {

void save_ply(const Mesh& mesh, const std::string& path, const std::vector<PlyVertexProperty>& extra) {
  const std::size_t nv = mesh.positions.size();
  for (const PlyVertexProperty& p : extra) {
    if (p.values.size() != nv)
      throw MeshIoError(path + ": PLY property '" + p.name + "' has " + std::to_string(p.values.size()) +
                        " values for " + std::to_string(nv) + " vertices");
    if (p.name.empty() || p.name.find_first_of(" \t\r\n") != std::string::npos)
      throw MeshIoError(path + ": PLY property name '" + p.name + "' is empty or has spaces");
  }
  const bool colors = mesh.has_colors();
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment written by jodtune\nelement vertex " +
                       std::to_string(nv) + "\nproperty double x\nproperty double y\nproperty double z\n";
  if (colors) header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  for (const PlyVertexProperty& p : extra) header += "property double " + p.name + "\n";
  header += "element face " + std::to_string(mesh.faces.size()) +
            "\nproperty list uchar uint vertex_indices\nend_header\n";

  // Little-endian hosts only (x86/ARM Linux, the platforms jodtune builds on): values are copied as-is.
  const std::size_t vsize = 24 + (colors ? 3 : 0) + 8 * extra.size();
  std::string body;
  body.resize(nv * vsize + mesh.faces.size() * 13);
  char* p = body.data();
  for (std::size_t v = 0; v < nv; ++v) {
    std::memcpy(p, mesh.positions[v].data(), 24);
    p += 24;
    if (colors)
      for (int k = 0; k < 3; ++k)
        *p++ = static_cast<char>(
            static_cast<std::uint8_t>(std::lround(std::clamp(mesh.colors[v][k], 0.0f, 1.0f) * 255.0f)));
    for (const PlyVertexProperty& e : extra) {
      std::memcpy(p, &e.values[v], 8);
      p += 8;
    }
  }
  for (const Tri& t : mesh.faces) {
    *p++ = 3;
    std::memcpy(p, t.data(), 12);
    p += 12;
  }
  write_file_atomically(path, [&](std::FILE* f) {
    if (std::fwrite(header.data(), 1, header.size(), f) != header.size() ||
        std::fwrite(body.data(), 1, body.size(), f) != body.size())
      throw MeshIoError(path + ": write failed: " + std::strerror(errno));
  });
}

}  // namespace jt
