// Cleaning on load: the metrics and the Draco encoder assume every vertex is used and every
// triangle has three distinct corners, so those are dropped here and counted, never silently.
#include <cmath>
#include <cstdint>

#include "core/mesh_readers.h"

namespace jt {
namespace {

template <typename V>
void check_finite(const std::vector<V>& values, const std::string& name, const char* what) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!values[i].allFinite())
      throw MeshIoError(name + ": " + what + " " + std::to_string(i) + " is not finite (NaN or Inf)");
}

void check_indices(const std::vector<Tri>& faces, std::size_t count, const std::string& name,
                   const char* what) {
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::uint32_t i : faces[f])
      if (i >= count)
        throw MeshIoError(name + ": face " + std::to_string(f) + ": " + what + " index " + std::to_string(i) +
                          " out of range (" + std::to_string(count) + " available)");
}

}  // namespace

void clean_mesh(Mesh& mesh, const std::string& name, CleanReport& report) {
  check_finite(mesh.positions, name, "vertex");
  check_finite(mesh.normals, name, "normal");
  check_finite(mesh.texcoords, name, "texture coordinate");
  check_finite(mesh.colors, name, "colour");
  if (mesh.positions.empty()) throw MeshIoError(name + ": no vertices");
  check_indices(mesh.faces, mesh.positions.size(), name, "vertex");
  // An attribute whose triples do not cover every face cannot be kept consistent; readers only
  // produce complete ones, so a mismatch here is a reader bug, reported as such.
  if (!mesh.normal_faces.empty() && mesh.normal_faces.size() != mesh.faces.size())
    throw MeshIoError(name + ": normal index triples do not match the faces");
  if (!mesh.texcoord_faces.empty() && mesh.texcoord_faces.size() != mesh.faces.size())
    throw MeshIoError(name + ": texture coordinate index triples do not match the faces");
  check_indices(mesh.normal_faces, mesh.normals.size(), name, "normal");
  check_indices(mesh.texcoord_faces, mesh.texcoords.size(), name, "texture coordinate");
  if (!mesh.colors.empty() && mesh.colors.size() != mesh.positions.size())
    throw MeshIoError(name + ": colour count does not match the vertex count");

  // Faces with a repeated corner, compacted together with their attribute triples.
  const bool with_n = !mesh.normal_faces.empty(), with_t = !mesh.texcoord_faces.empty();
  std::size_t kept = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const Tri& t = mesh.faces[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    mesh.faces[kept] = t;
    if (with_n) mesh.normal_faces[kept] = mesh.normal_faces[f];
    if (with_t) mesh.texcoord_faces[kept] = mesh.texcoord_faces[f];
    ++kept;
  }
  report.dropped_degenerate_faces += mesh.faces.size() - kept;
  mesh.faces.resize(kept);
  if (with_n) mesh.normal_faces.resize(kept);
  if (with_t) mesh.texcoord_faces.resize(kept);
  if (mesh.faces.empty()) throw MeshIoError(name + ": no triangles (after dropping degenerate faces)");

  // Unreferenced vertices: new index per used vertex, kept in file order.
  constexpr std::uint32_t kUnused = UINT32_MAX;
  std::vector<std::uint32_t> remap(mesh.positions.size(), kUnused);
  for (const Tri& t : mesh.faces)
    for (std::uint32_t i : t) remap[i] = 0;
  std::uint32_t next = 0;
  for (std::size_t v = 0; v < remap.size(); ++v) {
    if (remap[v] == kUnused) continue;
    remap[v] = next;
    mesh.positions[next] = mesh.positions[v];
    if (!mesh.colors.empty()) mesh.colors[next] = mesh.colors[v];
    ++next;
  }
  report.dropped_unreferenced_vertices += mesh.positions.size() - next;
  if (next != mesh.positions.size()) {
    mesh.positions.resize(next);
    if (!mesh.colors.empty()) mesh.colors.resize(next);
    for (Tri& t : mesh.faces)
      for (std::uint32_t& i : t) i = remap[i];
  }
}

}  // namespace jt
