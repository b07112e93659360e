// The per-format parsers behind load_mesh(). Each takes the whole file's bytes (so the fuzz targets
// and tests can call them without a file), fills a raw mesh and counts the polygons it split;
// load_mesh() then cleans the result. `name` only labels error messages.
#pragma once

#include <string>
#include <string_view>

#include "core/mesh_io.h"

namespace jt {

Mesh read_obj(std::string_view bytes, const std::string& name, CleanReport& report);
Mesh read_ply(std::string_view bytes, const std::string& name, CleanReport& report);
Mesh read_off(std::string_view bytes, const std::string& name, CleanReport& report);
Mesh read_stl(std::string_view bytes, const std::string& name, CleanReport& report);
// Raw Draco bitstream (.drc), mesh or point cloud with faces.
Mesh read_drc(std::string_view bytes, const std::string& name, CleanReport& report);
// glTF 2.0 binary container (.glb); buffers must be the BIN chunk or data URIs.
Mesh read_glb(std::string_view bytes, const std::string& name, CleanReport& report);
// glTF 2.0 JSON (.gltf) with its buffers resolved relative to the file's folder.
Mesh read_gltf_file(const std::string& path, CleanReport& report);

// Validates a raw mesh (finite coordinates, indices in range) and cleans it: drops faces whose
// corners repeat and vertices no face uses, counting both in `report`. Throws MeshIoError naming
// `name` when the mesh is invalid or has no triangle left.
void clean_mesh(Mesh& mesh, const std::string& name, CleanReport& report);

}  // namespace jt
