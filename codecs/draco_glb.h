// The Draco glTF container shared by the codec functions (internal to codecs/).
#pragma once

#include <draco/mesh/mesh.h>

#include <cstdint>
#include <vector>

#include "codecs/encode_options.h"

namespace jt::codecs {

// The GLB Draco's glTF encoder writes for `dm`. The encoder reads its settings from the mesh, so this
// marks `dm` for compression with `options`.
std::vector<std::uint8_t> draco_glb_bytes(draco::Mesh& dm, const EncodeOptions& options);

}  // namespace jt::codecs
