// jt::PrimitiveGeometry <-> draco::Mesh with every glTF vertex attribute, shared by the glTF reader
// (KHR_draco_mesh_compression primitives) and the primitive codec (codecs/draco_primitive_codec.h).
#pragma once

#include <draco/mesh/mesh.h>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/primitive_geometry.h"

namespace jt {

// Semantic -> Draco unique attribute id, as KHR_draco_mesh_compression's "attributes" object stores it.
using DracoAttributeIds = std::vector<std::pair<std::string, std::uint32_t>>;

// A Draco mesh holding every attribute of `g`: one Draco point per glTF vertex (identity mapping, no
// deduplication), faces = g.indices. POSITION -> POSITION, NORMAL -> NORMAL, TEXCOORD_n -> TEX_COORD,
// COLOR_n -> COLOR, everything else (TANGENT, JOINTS_n, WEIGHTS_n, _CUSTOM) -> GENERIC, so any
// KHR_draco decoder can read it. Values are stored in the data type of component_type (float32 for
// Float; integers converted back exactly from the decoded floats: normalized uint8 v -> round(v*255),
// normalized int8 -> round(v*127), ... with the normalized flag set). Attribute i gets unique id i
// (POSITION first, in attribute order); `ids` receives them in that order.
// Throws MeshIoError for an inconsistent primitive (attribute counts differ, index out of range,
// an integer value its component type cannot hold).
std::unique_ptr<draco::Mesh> primitive_to_draco(const PrimitiveGeometry& g, DracoAttributeIds& ids);

// The inverse. `templates` gives, per semantic and in the output's order, the component type,
// normalized flag and component count the glTF accessor declares (values empty); each Draco value is
// converted to float as the glTF reader decodes an accessor of that type. The result has one vertex
// per Draco point and one triangle per Draco face. Throws MeshIoError(name + ": ...") when a semantic
// has no id or its id no attribute, an attribute has fewer components than declared or a float where
// an integer is declared, a point has no value, or a face index is out of range.
PrimitiveGeometry primitive_from_draco(const draco::Mesh& dm, const DracoAttributeIds& ids,
                                       const std::vector<VertexAttribute>& templates,
                                       const std::string& name);

}  // namespace jt
