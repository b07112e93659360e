// What a glTF asset holds, for `jodtune info`: meshes and primitives (mode, attributes, material,
// morph targets, Draco), materials, textures, images with their real sizes, skins, animations,
// nodes, cameras and extensions.
#pragma once

#include <nlohmann/json.hpp>

#include "core/gltf_asset.h"

namespace jt {

// {meshes, primitives:[{mesh, primitive, mode, attributes, material, targets, draco, tuned, reason}],
//  materials, textures, images:[{mime, width, height, bytes}], skins, animations, nodes, cameras,
//  extensions_used, extensions_required}
nlohmann::json scene_facts(const GltfAsset& asset);

}  // namespace jt
