// How the materials of a glTF document use each image, which decides how a smaller or re-encoded
// copy may be made of it: colour textures are sRGB-encoded, normal maps hold unit vectors, the
// others hold linear values per channel, and the alpha channel matters only where something reads
// it. Specification: glTF 2.0 §3.9 (materials, alphaMode) and §5.19-5.24 (textureInfo, normal and
// occlusion textures), and the KHR_materials_* extensions' texture definitions (which channels they
// read, which are sRGB), EXT_texture_webp, EXT_texture_avif, KHR_texture_basisu (image sources).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace jt::codecs {

// How an image is resampled: as sRGB colour (in linear light), as a normal map (vectors,
// renormalized), or as linear data (as stored, each channel on its own).
enum class ImageKind { Color, Normal, Data };

struct ImageUse {
  bool color = false;   // read as sRGB colour (baseColor, emissive, sheenColor, specularColor, ...)
  bool normal = false;  // a tangent-space normal map (normalTexture, clearcoatNormalTexture)
  bool data = false;    // linear values (metallicRoughness, occlusion, transmission, ...)
  bool alpha = false;   // some use reads the alpha channel (baseColor under MASK/BLEND, sheenRoughness, ...)
  // One per use, "<texture role>:material <index>", e.g. "baseColor:material 0", "normal:material 2".
  std::vector<std::string> labels;

  bool used() const { return color || normal || data; }
  // Normal only for an image that is nothing but a normal map; Color for sRGB colour alone;
  // anything mixed, or no use at all, is resampled as linear data (no gamma, no renormalization),
  // which changes the stored values least.
  ImageKind kind() const;
};

// One ImageUse per doc["images"] entry, from every material's textureInfo objects (any member named
// "...Texture", the KHR_materials_* extensions' included) through the texture's `source` and its
// EXT_texture_webp / EXT_texture_avif / KHR_texture_basisu sources. Texture roles not known here are
// taken as linear data whose alpha may be read. Malformed references are skipped (the reader
// refuses them before this runs).
std::vector<ImageUse> image_uses(const nlohmann::json& doc);

}  // namespace jt::codecs
