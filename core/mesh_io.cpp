// load_mesh / save_mesh: pick the format by extension, confirm it by content, parse, clean.
#include "core/mesh_io.h"

#include <tbb/parallel_invoke.h>

#include <exception>

#include "core/file_bytes.h"
#include "core/mesh_readers.h"
#include "core/mesh_writers.h"

namespace jt {

LoadedMesh parse_mesh(std::string_view bytes, const std::string& format, const std::string& name) {
  LoadedMesh out;
  out.format = format;
  if (bytes.empty()) throw MeshIoError(name + ": file is empty");
  if (format == "obj")
    out.mesh = read_obj(bytes, name, out.clean);
  else if (format == "ply")
    out.mesh = read_ply(bytes, name, out.clean);
  else if (format == "off")
    out.mesh = read_off(bytes, name, out.clean);
  else if (format == "stl")
    out.mesh = read_stl(bytes, name, out.clean);
  else if (format == "drc")
    out.mesh = read_drc(bytes, name, out.clean);
  else if (format == "glb")
    out.mesh = read_glb(bytes, name, out.clean);
  else
    throw MeshIoError(name + ": unsupported format '" + format +
                      "' (expected obj, ply, off, stl, gltf, glb or drc)");
  clean_mesh(out.mesh, name, out.clean);
  return out;
}

LoadedMesh load_mesh(const std::string& path) {
  const std::string ext = lower_extension(path);
  static const char* const kKnown[] = {"obj", "ply", "off", "stl", "glb", "gltf", "drc"};
  bool known = false;
  for (const char* k : kKnown) known = known || ext == k;
  if (!known)
    throw MeshIoError(path + ": unsupported file extension '" + ext +
                      "' (expected .obj, .ply, .off, .stl, .gltf, .glb or .drc)");
  const std::string bytes = read_file_bytes(path);
  if (ext == "gltf") {
    // Text glTF refers to its buffers by path relative to the file, so it is read from the path.
    const std::size_t first = bytes.find_first_not_of(" \t\r\n");
    if (first == std::string::npos || bytes[first] != '{')
      throw MeshIoError(path + ": byte 0: expected a JSON object ('{') for a .gltf file");
    LoadedMesh out;
    out.format = ext;
    out.mesh = read_gltf_file(path, out.clean);
    clean_mesh(out.mesh, path, out.clean);
    return out;
  }
  return parse_mesh(bytes, ext, path);
}

std::pair<LoadedMesh, LoadedMesh> load_mesh_pair(const std::string& first, const std::string& second) {
  // Each side keeps its own error, so which one is reported does not depend on which thread
  // finished first.
  const auto load_into = [](const std::string& path, LoadedMesh& mesh, std::exception_ptr& error) {
    try {
      mesh = load_mesh(path);
    } catch (...) {
      error = std::current_exception();
    }
  };
  std::pair<LoadedMesh, LoadedMesh> out;
  std::exception_ptr first_error, second_error;
  tbb::parallel_invoke([&] { load_into(first, out.first, first_error); },
                       [&] { load_into(second, out.second, second_error); });
  if (first_error) std::rethrow_exception(first_error);
  if (second_error) std::rethrow_exception(second_error);
  return out;
}

void save_mesh(const Mesh& mesh, const std::string& path) {
  const std::string ext = lower_extension(path);
  if (mesh.faces.empty()) throw MeshIoError(path + ": nothing to write: the mesh has no triangles");
  if (ext == "obj")
    save_obj(mesh, path);
  else if (ext == "ply")
    save_ply(mesh, path);
  else if (ext == "glb")
    save_glb(mesh, path);
  else if (ext == "drc")
    save_drc(mesh, path);
  else
    throw MeshIoError(path + ": cannot write extension '" + ext + "' (expected .obj, .ply, .glb or .drc)");
}

}  // namespace jt
