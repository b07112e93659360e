// A decoded draco::Mesh as a flat byte string and back, so a child process that decoded an untrusted
// stream (core/draco_readers.cpp) can hand the result to its parent through a pipe. Both ends are
// the same binary on the same machine: native byte order, no versioning. Faces, point count and
// every attribute (type, unique id, components, data type, normalization, values, point mapping)
// survive; metadata and attribute transforms do not, since decoded values are already final.
#pragma once

#include <draco/mesh/mesh.h>

#include <memory>
#include <string>
#include <string_view>

namespace jt {

std::string draco_mesh_to_wire(const draco::Mesh& mesh);

// Throws MeshIoError (labelled with `name`) when the bytes are not a whole wire mesh.
std::unique_ptr<draco::Mesh> draco_mesh_from_wire(std::string_view wire, const std::string& name);

}  // namespace jt
