// Loading and saving meshes in every format jodtune accepts.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "core/mesh.h"

namespace jt {

// Every reader and writer failure. what() is one line that names the file and, where it applies,
// the line or byte offset and what was expected: "bunny.ply: byte 1043: expected 3 floats, file ends".
class MeshIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What cleaning did on load. Nothing is dropped silently: callers report these counts.
struct CleanReport {
  std::size_t dropped_unreferenced_vertices = 0;
  std::size_t dropped_degenerate_faces = 0;  // faces whose corners repeat
  std::size_t triangulated_polygons = 0;     // input polygons with more than three corners
};

struct LoadedMesh {
  Mesh mesh;
  CleanReport clean;
  std::string format;  // "obj", "ply", "off", "stl", "gltf", "glb", "drc"
};

// Reads any supported file (chosen by extension, confirmed by content), then cleans it.
// Throws MeshIoError on anything unreadable, malformed or unsupported.
LoadedMesh load_mesh(const std::string& path);
// Two files read side by side (a REF/TEST pair). When both fail, the first file's error is the one
// thrown, as reading them one after the other would report it.
std::pair<LoadedMesh, LoadedMesh> load_mesh_pair(const std::string& first, const std::string& second);
// The same on bytes already in memory; `format` is an extension from LoadedMesh::format and `name`
// labels the messages. (.gltf needs its folder for external buffers: use load_mesh for it.)
LoadedMesh parse_mesh(std::string_view bytes, const std::string& format, const std::string& name);

// Writes by extension (.obj, .ply binary, .glb, .drc). Writes to a temporary name in the same
// folder and renames, so a failure leaves no partial file. Throws MeshIoError.
void save_mesh(const Mesh& mesh, const std::string& path);

}  // namespace jt
