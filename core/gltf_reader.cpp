// glTF 2.0 (.gltf and .glb) as one mesh for load_mesh(): the asset is read whole (core/gltf_asset.h)
// and the world-space triangles of its tuned primitives are merged, node transforms applied.
#include "core/gltf_asset.h"
#include "core/mesh_readers.h"

namespace jt {

Mesh read_glb(std::string_view bytes, const std::string& name, CleanReport&) {
  return asset_world_mesh(parse_gltf_asset(bytes, name));
}

Mesh read_gltf_file(const std::string& path, CleanReport&) { return asset_world_mesh(read_gltf_asset(path)); }

}  // namespace jt
