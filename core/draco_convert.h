// Conversion between jt::Mesh and draco::Mesh, shared by the .drc/.glb readers and the codecs.
#pragma once

#include <draco/mesh/mesh.h>

#include <memory>
#include <string>
#include <string_view>

#include "core/mesh.h"

namespace jt {

// One Draco point per distinct (position, normal, texcoord) index combination of the corners, so
// per-corner attribute seams survive; positions become float32 (what Draco quantizes), colours an
// RGB uint8 normalized attribute. Throws MeshIoError when the mesh is too large for Draco's indices.
std::unique_ptr<draco::Mesh> to_draco_mesh(const Mesh& mesh);

// Welds Draco points back into vertices: one vertex per distinct position value referenced by a
// face, so a seam in the decoded attributes does not split the geometry the metrics compare.
// Normals and texture coordinates become per-corner triples; colour is taken per vertex.
// Throws MeshIoError (labelled with `name`) on a mesh without positions or with bad indices.
Mesh from_draco_mesh(const draco::Mesh& dm, const std::string& name = "draco mesh");

// Decodes a Draco mesh bitstream. Draco's decoder trusts some counts inside the stream (a 258-byte
// file found by fuzzing makes it allocate 256 MB and loop ~2^31 times), so decoding runs in a forked
// child that sends the mesh back through a pipe and is killed after 2 s + 0.5 s per MB of input
// (MeshIoError); a crash inside Draco also ends only the child. Well-formed streams decode far
// faster than the limit. Throws MeshIoError labelled with `name`.
std::unique_ptr<draco::Mesh> decode_draco_mesh(std::string_view bytes, const std::string& name);

}  // namespace jt
