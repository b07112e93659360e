#include "core/gltf_materials.h"

#include <algorithm>
#include <cmath>

namespace jt {

namespace {

using nlohmann::json;

// The largest image a texture can show: its source, or the basisu/webp alternative's.
double texture_side(const GltfAsset& asset, std::size_t texture) {
  if (!asset.doc.contains("textures")) return 0.0;
  const json& textures = asset.doc["textures"];
  if (!textures.is_array() || texture >= textures.size() || !textures[texture].is_object()) return 0.0;
  const json& t = textures[texture];
  double side = 0.0;
  auto consider = [&](const json& holder) {
    if (!holder.is_object() || !holder.contains("source") || !holder["source"].is_number_unsigned()) return;
    const std::size_t image = holder["source"].get<std::size_t>();
    if (image < asset.images.size())
      side = std::max(side, double(std::max(asset.images[image].width, asset.images[image].height)));
  };
  consider(t);
  if (t.contains("extensions") && t["extensions"].is_object())
    for (const auto& item : t["extensions"].items()) consider(item.value());
  return side;
}

// Walks a material's JSON for textureInfo objects: members named "...Texture" holding an index.
void collect(const GltfAsset& asset, const json& node, int set, double& texels) {
  if (node.is_array()) {
    for (const json& v : node) collect(asset, v, set, texels);
    return;
  }
  if (!node.is_object()) return;
  for (const auto& item : node.items()) {
    const std::string& key = item.key();
    const json& v = item.value();
    const bool texture_info = key.size() > 7 && key.compare(key.size() - 7, 7, "Texture") == 0 &&
                              v.is_object() && v.contains("index") && v["index"].is_number_unsigned();
    if (!texture_info) {
      collect(asset, v, set, texels);
      continue;
    }
    int tex_coord =
        v.contains("texCoord") && v["texCoord"].is_number_unsigned() ? v["texCoord"].get<int>() : 0;
    double scale = 1.0;
    if (v.contains("extensions") && v["extensions"].is_object() &&
        v["extensions"].contains("KHR_texture_transform")) {
      const json& tt = v["extensions"]["KHR_texture_transform"];
      if (tt.contains("texCoord") && tt["texCoord"].is_number_unsigned())
        tex_coord = tt["texCoord"].get<int>();
      if (tt.contains("scale") && tt["scale"].is_array() && tt["scale"].size() == 2 &&
          tt["scale"][0].is_number() && tt["scale"][1].is_number())
        scale = std::max(std::fabs(tt["scale"][0].get<double>()), std::fabs(tt["scale"][1].get<double>()));
    }
    if (tex_coord == set)
      texels = std::max(texels, scale * texture_side(asset, v["index"].get<std::size_t>()));
  }
}

}  // namespace

std::vector<long> texture_image_choices(const json& doc, std::size_t texture) {
  std::vector<long> out;
  if (!doc.contains("textures") || !doc["textures"].is_array() || texture >= doc["textures"].size())
    return out;
  const json& t = doc["textures"][texture];
  if (!t.is_object()) return out;
  auto source_of = [&](const json& holder) {
    if (holder.is_object() && holder.contains("source") && holder["source"].is_number_integer())
      out.push_back(holder["source"].get<long>());
  };
  const json* ext = t.contains("extensions") && t["extensions"].is_object() ? &t["extensions"] : nullptr;
  for (const char* name : {"EXT_texture_avif", "EXT_texture_webp"})
    if (ext && ext->contains(name)) source_of((*ext)[name]);
  source_of(t);
  if (ext && ext->contains("KHR_texture_basisu")) source_of((*ext)["KHR_texture_basisu"]);
  return out;
}

double texels_for_texcoord(const GltfAsset& asset, std::size_t material, int set) {
  if (!asset.doc.contains("materials")) return 0.0;
  const json& materials = asset.doc["materials"];
  if (!materials.is_array() || material >= materials.size()) return 0.0;
  double texels = 0.0;
  collect(asset, materials[material], set, texels);
  return texels;
}

}  // namespace jt
