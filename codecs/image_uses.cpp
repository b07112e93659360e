// Image uses from glTF materials (see image_uses.h). Which texture is sRGB and which channels it
// reads: glTF 2.0 §3.9.2-3.9.5, KHR_materials_emissive_strength, _sheen (sheenColorTexture sRGB,
// sheenRoughnessTexture alpha), _specular (specularTexture alpha, specularColorTexture sRGB),
// _clearcoat (clearcoatNormalTexture a normal map), _diffuse_transmission (its colour texture sRGB),
// KHR_materials_pbrSpecularGlossiness (diffuseTexture sRGB with alpha, specularGlossinessTexture
// sRGB colour with glossiness in alpha).
#include "codecs/image_uses.h"

#include <algorithm>

namespace jt::codecs {
namespace {

using nlohmann::json;

enum class Role { Color, Normal, Data };

struct Known {
  const char* key;
  Role role;
  bool alpha;
};

// Roles whose members name a texture; baseColor's and diffuse's alpha depend on alphaMode.
constexpr Known kKnown[] = {
    {"baseColorTexture", Role::Color, false},
    {"emissiveTexture", Role::Color, false},
    {"sheenColorTexture", Role::Color, false},
    {"specularColorTexture", Role::Color, false},
    {"diffuseTransmissionColorTexture", Role::Color, false},
    {"diffuseTexture", Role::Color, false},
    {"specularGlossinessTexture", Role::Color, true},
    {"normalTexture", Role::Normal, false},
    {"clearcoatNormalTexture", Role::Normal, false},
    {"metallicRoughnessTexture", Role::Data, false},
    {"occlusionTexture", Role::Data, false},
    {"clearcoatTexture", Role::Data, false},
    {"clearcoatRoughnessTexture", Role::Data, false},
    {"transmissionTexture", Role::Data, false},
    {"thicknessTexture", Role::Data, false},
    {"iridescenceTexture", Role::Data, false},
    {"iridescenceThicknessTexture", Role::Data, false},
    {"anisotropyTexture", Role::Data, false},
    {"diffuseTransmissionTexture", Role::Data, false},
    {"specularTexture", Role::Data, true},
    {"sheenRoughnessTexture", Role::Data, true},
};

// The images a texture shows or falls back to.
std::vector<std::size_t> texture_images(const json& doc, const json& index, std::size_t n_images) {
  std::vector<std::size_t> out;
  if (!index.is_number_unsigned() || !doc.contains("textures") || !doc["textures"].is_array()) return out;
  const std::size_t t = index.get<std::size_t>();
  if (t >= doc["textures"].size() || !doc["textures"][t].is_object()) return out;
  const json& texture = doc["textures"][t];
  auto add = [&](const json& holder) {
    if (holder.is_object() && holder.contains("source") && holder["source"].is_number_unsigned()) {
      const std::size_t i = holder["source"].get<std::size_t>();
      if (i < n_images && std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
    }
  };
  add(texture);
  if (texture.contains("extensions") && texture["extensions"].is_object())
    for (const char* ext : {"EXT_texture_webp", "EXT_texture_avif", "KHR_texture_basisu"})
      if (texture["extensions"].contains(ext)) add(texture["extensions"][ext]);
  return out;
}

void collect(const json& doc, const json& node, std::size_t material, bool alpha_mode_reads_alpha,
             std::vector<ImageUse>& uses, int depth) {
  if (!node.is_object() || depth > 8) return;
  for (const auto& [key, value] : node.items()) {
    const bool texture_info = key.size() > 7 && key.compare(key.size() - 7, 7, "Texture") == 0 &&
                              value.is_object() && value.contains("index");
    if (!texture_info) {
      collect(doc, value, material, alpha_mode_reads_alpha, uses, depth + 1);
      continue;
    }
    Role role = Role::Data;
    bool alpha = true;  // an unknown role may read any channel
    for (const Known& k : kKnown)
      if (key == k.key) {
        role = k.role;
        alpha = k.alpha;
      }
    if (key == "baseColorTexture" || key == "diffuseTexture") alpha = alpha_mode_reads_alpha;
    const std::string label = key.substr(0, key.size() - 7) + ":material " + std::to_string(material);
    for (std::size_t image : texture_images(doc, value["index"], uses.size())) {
      ImageUse& u = uses[image];
      u.color = u.color || role == Role::Color;
      u.normal = u.normal || role == Role::Normal;
      u.data = u.data || role == Role::Data;
      u.alpha = u.alpha || alpha;
      u.labels.push_back(label);
    }
  }
}

}  // namespace

ImageKind ImageUse::kind() const {
  if (normal && !color && !data) return ImageKind::Normal;
  if (color && !normal && !data) return ImageKind::Color;
  return ImageKind::Data;
}

std::vector<ImageUse> image_uses(const json& doc) {
  const std::size_t n_images = doc.contains("images") && doc["images"].is_array() ? doc["images"].size() : 0;
  std::vector<ImageUse> uses(n_images);
  if (!doc.contains("materials") || !doc["materials"].is_array()) return uses;
  for (std::size_t m = 0; m < doc["materials"].size(); ++m) {
    const json& material = doc["materials"][m];
    if (!material.is_object()) continue;
    // glTF 2.0 §3.9.4: alpha is read under MASK and BLEND; OPAQUE (the default) ignores it.
    const std::string mode = material.contains("alphaMode") && material["alphaMode"].is_string()
                                 ? material["alphaMode"].get<std::string>()
                                 : "OPAQUE";
    collect(doc, material, m, mode == "MASK" || mode == "BLEND", uses, 0);
  }
  return uses;
}

}  // namespace jt::codecs
