// Image replacement in the glTF JSON (see gltf_image_replacement.h). Specification: glTF 2.0 §3.8
// and §5.29 (texture.source), EXT_texture_webp and EXT_texture_avif ("source" inside the texture's
// extension object; listed in extensionsRequired when no fallback source is given).
#include "core/gltf_image_replacement.h"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace jt {

bool any_replaced(const std::vector<ImageReplacement>& per_image) {
  return std::any_of(per_image.begin(), per_image.end(),
                     [](const ImageReplacement& r) { return !r.bytes.empty(); });
}

ImageReplacements replacement_slots(const std::vector<ImageReplacement>& per_image, bool fallback) {
  ImageReplacements r;
  r.fallback = fallback;
  if (!any_replaced(per_image)) return r;
  for (const ImageReplacement& rep : per_image) r.by_image.push_back(rep.bytes.empty() ? nullptr : &rep);
  return r;
}

using nlohmann::json;

namespace {

constexpr long kNone = -1;

// The three places a texture can name an image: the core source and the two format extensions.
enum Slot { kCore = 0, kWebp = 1, kAvif = 2 };
constexpr const char* kSlotExtension[3] = {nullptr, "EXT_texture_webp", "EXT_texture_avif"};

Slot slot_for(const std::string& mime) {
  if (mime == "image/png" || mime == "image/jpeg") return kCore;
  if (mime == "image/webp") return kWebp;
  if (mime == "image/avif") return kAvif;
  throw std::invalid_argument("image replacement: MIME type '" + mime +
                              "' is not image/png, image/jpeg, image/webp or image/avif");
}

long source_in(const json& holder) {
  return holder.is_object() && holder.contains("source") && holder["source"].is_number_integer() &&
                 holder["source"].get<long>() >= 0
             ? holder["source"].get<long>()
             : kNone;
}

std::array<long, 3> slots_of(const json& texture) {
  std::array<long, 3> s = {source_in(texture), kNone, kNone};
  if (texture.contains("extensions") && texture["extensions"].is_object())
    for (int k : {kWebp, kAvif})
      if (texture["extensions"].contains(kSlotExtension[k]))
        s[k] = source_in(texture["extensions"][kSlotExtension[k]]);
  return s;
}

void store_slots(json& texture, const std::array<long, 3>& s) {
  if (s[kCore] == kNone)
    texture.erase("source");
  else
    texture["source"] = std::size_t(s[kCore]);
  for (int k : {kWebp, kAvif}) {
    if (s[k] != kNone) {
      texture["extensions"][kSlotExtension[k]]["source"] = std::size_t(s[k]);
    } else if (texture.contains("extensions") && texture["extensions"].is_object()) {
      texture["extensions"].erase(kSlotExtension[k]);
      if (texture["extensions"].empty()) texture.erase("extensions");
    }
  }
}

bool listed(const json& doc, const char* key, const char* ext) {
  if (!doc.contains(key) || !doc[key].is_array()) return false;
  return std::find(doc[key].begin(), doc[key].end(), ext) != doc[key].end();
}

void set_listed(json& doc, const char* key, const char* ext, bool on) {
  if (!on && !doc.contains(key)) return;
  json& list = doc[key];
  if (!list.is_array()) list = json::array();
  const auto at = std::find(list.begin(), list.end(), ext);
  if (on && at == list.end()) list.push_back(ext);
  if (!on && at != list.end()) list.erase(at);
  if (list.empty()) doc.erase(key);
}

}  // namespace

const char* image_file_extension(const std::string& mime) {
  if (mime == "image/jpeg") return ".jpg";
  if (mime == "image/webp") return ".webp";
  if (mime == "image/avif") return ".avif";
  return ".png";
}

ImagePlan plan_image_replacements(json& out, const std::vector<AssetImage>& images,
                                  const ImageReplacements& replacements) {
  const std::size_t n = images.size();
  ImagePlan plan;
  plan.bytes_of.assign(n, nullptr);
  plan.origin.resize(n);
  for (std::size_t i = 0; i < n; ++i) plan.origin[i] = i;
  if (replacements.by_image.empty()) return plan;
  if (replacements.by_image.size() != n)
    throw std::invalid_argument("image replacements: one slot per image is needed");
  // Where each replaced image ends up: in its own place, or appended (fallback alternatives).
  std::vector<long> placed(n, kNone);
  for (std::size_t i = 0; i < n; ++i) {
    const ImageReplacement* r = replacements.by_image[i];
    if (!r) continue;
    plan.any = true;
    const Slot slot = slot_for(r->mime);
    const bool original_core = images[i].mime == "image/png" || images[i].mime == "image/jpeg";
    if (replacements.fallback && slot != kCore && original_core) {
      json added = json::object();
      if (out["images"][i].contains("name")) added["name"] = out["images"][i]["name"];
      added["mimeType"] = r->mime;
      out["images"].push_back(std::move(added));
      plan.bytes_of.push_back(r);
      plan.origin.push_back(i);
      placed[i] = long(plan.bytes_of.size() - 1);
    } else {
      plan.bytes_of[i] = r;
      placed[i] = long(i);
    }
  }
  if (!out.contains("textures") || !out["textures"].is_array()) return plan;
  for (json& texture : out["textures"]) {
    if (!texture.is_object()) continue;
    const std::array<long, 3> before = slots_of(texture);
    std::array<long, 3> after = before;
    for (int k : {kCore, kWebp, kAvif}) {
      const long v = before[k];
      if (v == kNone || std::size_t(v) >= n || !replacements.by_image[std::size_t(v)]) continue;
      const Slot target = slot_for(replacements.by_image[std::size_t(v)]->mime);
      const bool appended = placed[std::size_t(v)] != v;
      if (!appended && after[k] == v) after[k] = kNone;  // it moves to the slot of its new format
      after[target] = placed[std::size_t(v)];
    }
    if (after != before) store_slots(texture, after);
  }
  return plan;
}

void list_texture_format_extensions(json& out, const json& input) {
  for (int k : {kWebp, kAvif}) {
    const char* ext = kSlotExtension[k];
    bool used = false, needed = false;
    if (out.contains("textures") && out["textures"].is_array())
      for (const json& texture : out["textures"]) {
        if (!texture.is_object()) continue;
        const std::array<long, 3> s = slots_of(texture);
        if (s[k] == kNone) continue;
        used = true;
        needed = needed || s[kCore] == kNone;
      }
    set_listed(out, "extensionsUsed", ext, used);
    set_listed(out, "extensionsRequired", ext, used && (needed || listed(input, "extensionsRequired", ext)));
  }
}

}  // namespace jt
