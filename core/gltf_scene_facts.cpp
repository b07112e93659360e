#include "core/gltf_scene_facts.h"

namespace jt {

namespace {
std::size_t count_of(const nlohmann::json& doc, const char* key) {
  return doc.contains(key) && doc[key].is_array() ? doc[key].size() : 0;
}
nlohmann::json list_of(const nlohmann::json& doc, const char* key) {
  return doc.contains(key) && doc[key].is_array() ? doc[key] : nlohmann::json::array();
}
}  // namespace

nlohmann::json scene_facts(const GltfAsset& asset) {
  const nlohmann::json& doc = asset.doc;
  nlohmann::json prims = nlohmann::json::array();
  for (const AssetPrimitive& p : asset.primitives) {
    const nlohmann::json& prim = doc["meshes"][p.mesh]["primitives"][p.primitive];
    nlohmann::json attributes = nlohmann::json::array();
    for (const auto& item : prim["attributes"].items()) attributes.push_back(item.key());
    prims.push_back({{"mesh", p.mesh},
                     {"primitive", p.primitive},
                     {"mode", p.mode},
                     {"attributes", attributes},
                     {"material", p.material ? nlohmann::json(*p.material) : nlohmann::json(nullptr)},
                     {"targets", p.morph_targets},
                     {"draco", p.draco},
                     {"tuned", p.tuned},
                     {"reason", p.tuned ? nlohmann::json(nullptr) : nlohmann::json(p.reason)}});
  }
  nlohmann::json images = nlohmann::json::array();
  for (const AssetImage& i : asset.images)
    images.push_back({{"mime", i.mime}, {"width", i.width}, {"height", i.height}, {"bytes", i.bytes.size()}});
  return {{"meshes", count_of(doc, "meshes")},
          {"primitives", prims},
          {"materials", count_of(doc, "materials")},
          {"textures", count_of(doc, "textures")},
          {"images", images},
          {"skins", count_of(doc, "skins")},
          {"animations", count_of(doc, "animations")},
          {"nodes", count_of(doc, "nodes")},
          {"cameras", count_of(doc, "cameras")},
          {"extensions_used", list_of(doc, "extensionsUsed")},
          {"extensions_required", list_of(doc, "extensionsRequired")}};
}

}  // namespace jt
