// What a glTF material samples: which textures read which TEXCOORD set, how large they are, and
// how KHR_texture_transform scales them. Specification: glTF 2.0 §3.9 (materials, textureInfo) and
// the KHR_texture_transform, KHR_texture_basisu, EXT_texture_webp and EXT_texture_avif extensions.
#pragma once

#include <cstddef>
#include <vector>

#include "core/gltf_asset.h"

namespace jt {

// Texels across the largest texture that `material` samples through TEXCOORD_`set`: its image's
// longer side times the larger |scale| of the texture's KHR_texture_transform. Every textureInfo
// of the material counts (baseColor, metallicRoughness, normal, occlusion, emissive and those of
// KHR_materials_* extensions). 0 when no texture reads the set.
double texels_for_texcoord(const GltfAsset& asset, std::size_t material, int set);

// The images a texture can show, in the order a viewer that decodes them all picks them (three.js
// GLTFLoader: EXT_texture_avif, then EXT_texture_webp, then the core `source`, then
// KHR_texture_basisu): the first one a renderer can decode is what it draws. Indices are as
// stored, unchecked; an empty list when the texture does not exist.
std::vector<long> texture_image_choices(const nlohmann::json& doc, std::size_t texture);

}  // namespace jt
