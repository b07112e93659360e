// glTF 2.0 writer that changes only the replaced primitives (see gltf_writer.h). Indices of
// accessors and buffer views are renumbered after compaction, and every place the core
// specification and the known extensions (KHR_draco_mesh_compression, EXT_mesh_gpu_instancing,
// EXT_structural_metadata) refer to them is remapped. EXT_meshopt_compression views keep their
// streams (EXT_meshopt_compression specification): each stream is copied into the one buffer and
// the view it decodes to placed in a second buffer without data, marked as the fallback. An
// extension the writer does not know may refer to them too, so while one is present nothing is
// compacted: every accessor and buffer view keeps its index (the new ones come after), and the
// warning says why the file keeps them. Replaced images (core/gltf_image_replacement.h) get new
// buffer views or files; their old views are dropped like any other unreferenced one.
#include "core/gltf_writer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>

#include "core/file_bytes.h"
#include "core/gltf_document.h"
#include "core/gltf_uri.h"
#include "core/mesh_io.h"
#include "core/meshopt_views.h"

namespace jt {

using nlohmann::json;

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

const char* type_name(int components) {
  switch (components) {
    case 1:
      return "SCALAR";
    case 2:
      return "VEC2";
    case 3:
      return "VEC3";
    default:
      return "VEC4";
  }
}

// Extensions that name no accessor or buffer view (they refer to textures, images, materials,
// nodes, or to attributes by semantic), or whose references this writer remaps.
bool extension_known_to_writer(const std::string& ext) {
  static const char* const kKnown[] = {
      "KHR_draco_mesh_compression", "EXT_meshopt_compression", "EXT_mesh_gpu_instancing",
      "EXT_structural_metadata",    "EXT_mesh_features",       "EXT_instance_features",
      "KHR_mesh_quantization",      "KHR_texture_transform",   "KHR_texture_basisu",
      "EXT_texture_webp",           "EXT_texture_avif",        "KHR_lights_punctual",
      "KHR_materials_variants",     "KHR_xmp_json_ld",         "KHR_animation_pointer"};
  for (const char* k : kKnown)
    if (ext == k) return true;
  return ext.rfind("KHR_materials_", 0) == 0;
}

// Every extension name the document uses, listed or not, in first-seen order.
void collect_extensions(const json& j, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (key == "extensions" && value.is_object())
        for (const auto& item : value.items())
          if (std::find(out.begin(), out.end(), item.key()) == out.end()) out.push_back(item.key());
      collect_extensions(value, out);
    }
  } else if (j.is_array()) {
    for (const json& e : j) collect_extensions(e, out);
  }
}

std::vector<std::string> unknown_extensions(const json& doc) {
  std::vector<std::string> used;
  for (const json& e : doc.value("extensionsUsed", json::array()))
    if (e.is_string()) used.push_back(e.get<std::string>());
  collect_extensions(doc, used);
  std::vector<std::string> unknown;
  for (const std::string& e : used)
    if (!extension_known_to_writer(e) && std::find(unknown.begin(), unknown.end(), e) == unknown.end())
      unknown.push_back(e);
  return unknown;
}

// The buffer views EXT_structural_metadata's property tables read (values, arrayOffsets,
// stringOffsets), each passed to `f` as a mutable or const json reference.
template <typename Json, typename F>
void for_each_metadata_view(Json& doc, F f) {
  if (!doc.contains("extensions") || !doc["extensions"].is_object() ||
      !doc["extensions"].contains("EXT_structural_metadata"))
    return;
  Json& meta = doc["extensions"]["EXT_structural_metadata"];
  if (!meta.is_object() || !meta.contains("propertyTables") || !meta["propertyTables"].is_array()) return;
  for (Json& table : meta["propertyTables"]) {
    if (!table.is_object() || !table.contains("properties") || !table["properties"].is_object()) continue;
    for (auto& item : table["properties"].items()) {
      Json& property = item.value();
      if (!property.is_object()) continue;
      for (const char* key : {"values", "arrayOffsets", "stringOffsets"})
        if (property.contains(key)) f(property[key]);
    }
  }
}

struct Builder {
  const GltfAsset& asset;
  const AssetReplacements& replacements;
  AssetFormat format;
  json out;
  const AnimationReplacements* animations = nullptr;
  ImagePlan images = {};  // where each output image's bytes come from
  std::vector<char> keep_accessor = {}, keep_view = {};
  bool keep_all = false;  // an unknown extension is present: nothing is compacted
  std::vector<std::size_t> accessor_map = {}, view_map = {};
  // Sizing a candidate needs the layout but not a copy of every image: then only bin_size grows.
  bool sizes_only = false;
  std::string bin = {};
  std::size_t bin_size = 0;
  // EXT_meshopt_compression: the streams go into the buffer (bin), the views they decode to into
  // buffer 1, which has no data (the extension is then required, as its specification says).
  std::size_t fallback_size = 0;
  bool quantized = false;  // a written accessor needs KHR_mesh_quantization
  json views = json::array(), accessors = json::array();

  void mark_accessor(const json& v) {
    if (!v.is_number_unsigned()) return;
    const std::size_t a = v.get<std::size_t>();
    if (a >= keep_accessor.size()) return;
    keep_accessor[a] = 1;
    const json& acc = asset.doc["accessors"][a];
    if (acc.contains("bufferView")) mark_view(acc["bufferView"]);
    if (acc.contains("sparse"))
      for (const char* part : {"indices", "values"}) mark_view(acc["sparse"][part]["bufferView"]);
  }
  void mark_view(const json& v) {
    if (v.is_number_unsigned() && v.get<std::size_t>() < keep_view.size())
      keep_view[v.get<std::size_t>()] = 1;
  }
  template <typename F>
  void for_each_primitive(F f) {
    if (!out.contains("meshes")) return;
    std::size_t i = 0;
    for (std::size_t m = 0; m < out["meshes"].size(); ++m)
      for (std::size_t p = 0; p < out["meshes"][m]["primitives"].size(); ++p, ++i)
        f(out["meshes"][m]["primitives"][p], asset.primitives[i], replacements[i]);
  }

  // Which accessors and views are still needed once the replaced primitives have new geometry.
  void mark() {
    keep_accessor.assign(out.value("accessors", json::array()).size(), keep_all ? 1 : 0);
    keep_view.assign(out.value("bufferViews", json::array()).size(), keep_all ? 1 : 0);
    for_each_metadata_view(out, [&](const json& v) { mark_view(v); });
    for_each_primitive([&](json& prim, const AssetPrimitive&, const DracoReplacement* r) {
      if (r) return;
      for (const auto& item : prim["attributes"].items()) mark_accessor(item.value());
      if (prim.contains("indices")) mark_accessor(prim["indices"]);
      if (prim.contains("targets"))
        for (const json& t : prim["targets"])
          if (t.is_object())
            for (const auto& item : t.items()) mark_accessor(item.value());
      if (prim.contains("extensions") && prim["extensions"].contains("KHR_draco_mesh_compression"))
        mark_view(prim["extensions"]["KHR_draco_mesh_compression"]["bufferView"]);
    });
    for (const json& s : out.value("skins", json::array()))
      if (s.contains("inverseBindMatrices")) mark_accessor(s["inverseBindMatrices"]);
    const json& anims = out.value("animations", json::array());
    for (std::size_t a = 0; a < anims.size(); ++a) {
      const json& samplers = anims[a].value("samplers", json::array());
      for (std::size_t i = 0; i < samplers.size(); ++i) {
        if (animations->find(a, i)) continue;  // new accessors replace its old ones
        if (samplers[i].contains("input")) mark_accessor(samplers[i]["input"]);
        if (samplers[i].contains("output")) mark_accessor(samplers[i]["output"]);
      }
    }
    for (const json& n : out.value("nodes", json::array()))
      if (n.contains("extensions") && n["extensions"].contains("EXT_mesh_gpu_instancing")) {
        // Held in a local: a range-for over items() of a temporary would outlive the temporary.
        const json attributes =
            n["extensions"]["EXT_mesh_gpu_instancing"].value("attributes", json::object());
        for (const auto& item : attributes.items()) mark_accessor(item.value());
      }
    // A replaced image's old bytes are no longer needed (its new ones get a view of their own).
    for (std::size_t i = 0; i < asset.images.size() && i < out.value("images", json::array()).size(); ++i)
      if (out["images"][i].contains("bufferView") && !images.bytes_of[i])
        mark_view(out["images"][i]["bufferView"]);
  }

  void remap_accessor(json& v) const {
    if (v.is_number_unsigned() && v.get<std::size_t>() < accessor_map.size())
      v = accessor_map[v.get<std::size_t>()];
  }
  void remap_view(json& v) const {
    if (v.is_number_unsigned() && v.get<std::size_t>() < view_map.size()) v = view_map[v.get<std::size_t>()];
  }

  // Appends bytes as a new buffer view, keeping `phase` (the old offset mod 4) so that accessors
  // inside it stay aligned as they were.
  std::size_t add_view(std::string_view bytes, std::size_t phase, json view) {
    place_in_buffer(bytes, phase, view);
    views.push_back(std::move(view));
    return views.size() - 1;
  }

  // Appends bytes to the one buffer at an offset congruent to `phase` mod 4 and records where in
  // `at` (buffer 0, byteOffset, byteLength: a view, or a view's EXT_meshopt_compression object).
  void place_in_buffer(std::string_view bytes, std::size_t phase, json& at) {
    while (bin_size % 4 != phase % 4) {
      if (!sizes_only) bin.push_back('\0');
      ++bin_size;
    }
    at["buffer"] = 0;
    at["byteOffset"] = bin_size;
    at["byteLength"] = bytes.size();
    if (at["byteOffset"] == 0) at.erase("byteOffset");
    if (!sizes_only) bin.append(bytes.data(), bytes.size());
    bin_size += bytes.size();
  }

  // Appends a compressed view: its stream to the buffer (4-byte aligned), its decoded bytes'
  // place to the fallback buffer, keeping `phase` there as add_view does. `view` carries the
  // extension object, whose buffer and byteOffset are set here.
  std::size_t add_meshopt_view(std::string_view stream, std::size_t phase, json view) {
    place_in_buffer(stream, 0, view["extensions"]["EXT_meshopt_compression"]);
    while (fallback_size % 4 != phase % 4) ++fallback_size;
    view["buffer"] = 1;
    view["byteOffset"] = fallback_size;
    if (view["byteOffset"] == 0) view.erase("byteOffset");
    fallback_size += view["byteLength"].get<std::size_t>();
    views.push_back(std::move(view));
    return views.size() - 1;
  }

  void copy_kept() {
    view_map.assign(keep_view.size(), kNone);
    for (std::size_t v = 0; v < keep_view.size(); ++v) {
      if (!keep_view[v]) continue;
      const json& old = asset.doc["bufferViews"][v];
      const std::size_t b = old["buffer"].get<std::size_t>(),
                        offset = old.value("byteOffset", std::size_t(0));
      if (gltf::is_meshopt_view(old)) {  // written back as it came in: the same stream
        view_map[v] = add_meshopt_view(gltf::meshopt_stream(old, asset.buffers), offset, old);
        continue;
      }
      const std::string_view bytes =
          std::string_view(asset.buffers[b]).substr(offset, old["byteLength"].get<std::size_t>());
      view_map[v] = add_view(bytes, offset, old);
    }
    accessor_map.assign(keep_accessor.size(), kNone);
    for (std::size_t a = 0; a < keep_accessor.size(); ++a) {
      if (!keep_accessor[a]) continue;
      json acc = asset.doc["accessors"][a];
      if (acc.contains("bufferView")) remap_view(acc["bufferView"]);
      if (acc.contains("sparse"))
        for (const char* part : {"indices", "values"}) remap_view(acc["sparse"][part]["bufferView"]);
      accessors.push_back(std::move(acc));
      accessor_map[a] = accessors.size() - 1;
    }
  }

  std::size_t new_accessor(const VertexAttribute& shape, std::size_t count, bool bounds) {
    json acc = {{"componentType", static_cast<int>(shape.component_type)},
                {"count", count},
                {"type", type_name(shape.components)}};
    if (shape.normalized) acc["normalized"] = true;
    if (bounds) {
      std::vector<float> lo(shape.components, std::numeric_limits<float>::max()),
          hi(shape.components, std::numeric_limits<float>::lowest());
      for (std::size_t i = 0; i < count; ++i)
        for (int k = 0; k < shape.components; ++k) {
          lo[k] = std::min(lo[k], shape.at(i)[k]);
          hi[k] = std::max(hi[k], shape.at(i)[k]);
        }
      acc["min"] = lo;
      acc["max"] = hi;
    }
    accessors.push_back(std::move(acc));
    return accessors.size() - 1;
  }

  std::size_t geometry_bytes = 0;

  // Plain storage of an attribute in its component type (normalized values rounded as glTF §3.11
  // maps them), rows padded to 4 bytes as vertex attributes must be.
  std::size_t plain_view(const VertexAttribute& a, bool vertex_data) {
    const int type = static_cast<int>(a.component_type);
    const std::size_t size = type == 5120 || type == 5121 ? 1 : type == 5122 || type == 5123 ? 2 : 4;
    const std::size_t row = size * a.components, stride = vertex_data ? (row + 3) / 4 * 4 : row;
    std::string bytes(stride * a.count(), '\0');
    for (std::size_t i = 0; i < a.count(); ++i)
      for (int k = 0; k < a.components; ++k) {
        const float v = a.at(i)[k];
        char* p = &bytes[i * stride + k * size];
        auto put = [&](auto x) { std::memcpy(p, &x, sizeof x); };
        switch (type) {
          case 5120:
            put(static_cast<std::int8_t>(a.normalized ? std::lround(v * 127.0f) : std::lround(v)));
            break;
          case 5121:
            put(static_cast<std::uint8_t>(a.normalized ? std::lround(v * 255.0f) : std::lround(v)));
            break;
          case 5122:
            put(static_cast<std::int16_t>(a.normalized ? std::lround(v * 32767.0f) : std::lround(v)));
            break;
          case 5123:
            put(static_cast<std::uint16_t>(a.normalized ? std::lround(v * 65535.0f) : std::lround(v)));
            break;
          case 5125:
            put(static_cast<std::uint32_t>(std::llround(v)));
            break;
          default:
            put(v);
        }
      }
    json view = json::object();
    if (vertex_data) {
      if (stride != row) view["byteStride"] = stride;
      view["target"] = 34962;
    }
    return add_view(bytes, 0, view);
  }

  void write_plain(json& prim, const PrimitiveGeometry& g) {
    json attributes = json::object();
    for (const VertexAttribute& attr : g.attributes) {
      const std::size_t a = new_accessor(attr, attr.count(), attr.semantic == "POSITION");
      accessors[a]["bufferView"] = plain_view(attr, true);
      attributes[attr.semantic] = a;
    }
    VertexAttribute idx;
    idx.components = 1;
    idx.component_type = g.num_vertices() > 65535 ? ComponentType::Uint32 : ComponentType::Uint16;
    idx.values.assign(g.indices.begin(), g.indices.end());
    const std::size_t a = new_accessor(idx, g.indices.size(), false);
    json view_target = plain_view(idx, false);
    views[view_target.get<std::size_t>()]["target"] = 34963;
    accessors[a]["bufferView"] = view_target;
    set_triangle_list(prim, std::move(attributes), a);
  }

  // The primitive's new attributes and indices as a triangle list, without the Draco stream it
  // may have been read from.
  static void set_triangle_list(json& prim, json attributes, std::size_t indices) {
    prim["attributes"] = std::move(attributes);
    prim["indices"] = indices;
    prim["mode"] = 4;
    if (prim.contains("extensions")) {
      prim["extensions"].erase("KHR_draco_mesh_compression");
      if (prim["extensions"].empty()) prim.erase("extensions");
    }
  }

  // A primitive as EXT_meshopt_compression views (core/meshopt_views.h): one accessor per view,
  // shaped as `g`'s attribute, the indices last.
  // One EXT_meshopt_compression view: its stream, and the decoded view's length (with the stride
  // of vertex data, which glTF requires of attribute views, and the view's target when it has one).
  std::size_t add_compressed_view(const MeshoptView& mv, bool vertex_data) {
    json ext = {{"byteLength", mv.stream.size()},
                {"byteStride", mv.byte_stride},
                {"count", mv.count},
                {"mode", meshopt_mode_name(mv.mode)}};
    if (mv.filter != MeshoptFilter::None) ext["filter"] = meshopt_filter_name(mv.filter);
    json view = {{"byteLength", mv.decoded_bytes()}};
    if (vertex_data) view["byteStride"] = mv.byte_stride;
    if (mv.target) view["target"] = mv.target;
    view["extensions"]["EXT_meshopt_compression"] = ext;
    return add_meshopt_view(
        std::string_view(reinterpret_cast<const char*>(mv.stream.data()), mv.stream.size()), 0, view);
  }

  void write_meshopt(json& prim, const PrimitiveGeometry& g, const MeshoptPrimitive& m) {
    if (m.views.size() != g.attributes.size() + 1)
      throw std::invalid_argument(
          "serialize_asset: a meshopt replacement needs one view per attribute and one for indices");
    auto view_of = [&](const MeshoptView& mv, bool vertex_data) {
      geometry_bytes += mv.stream.size();
      return add_compressed_view(mv, vertex_data);
    };
    json attributes = json::object();
    for (std::size_t i = 0; i < g.attributes.size(); ++i) {
      const VertexAttribute& attr = g.attributes[i];
      const std::size_t a = new_accessor(attr, attr.count(), attr.semantic == "POSITION");
      accessors[a]["bufferView"] = view_of(m.views[i], true);
      attributes[attr.semantic] = a;
      // Integer normals and tangents are KHR_mesh_quantization's; other semantics' types are core.
      if ((attr.semantic == "NORMAL" || attr.semantic == "TANGENT" || attr.semantic == "POSITION") &&
          attr.component_type != ComponentType::Float)
        quantized = true;
    }
    const MeshoptView& iv = m.views.back();
    VertexAttribute idx;
    idx.components = 1;
    idx.component_type = iv.byte_stride == 2 ? ComponentType::Uint16 : ComponentType::Uint32;
    const std::size_t a = new_accessor(idx, g.indices.size(), false);
    accessors[a]["bufferView"] = view_of(iv, false);
    set_triangle_list(prim, std::move(attributes), a);
  }

  void rewrite_primitives() {
    for_each_primitive([&](json& prim, const AssetPrimitive&, const DracoReplacement* r) {
      if (!r) {
        for (auto& item : prim["attributes"].items()) remap_accessor(item.value());
        if (prim.contains("indices")) remap_accessor(prim["indices"]);
        if (prim.contains("targets"))
          for (json& t : prim["targets"])
            if (t.is_object())
              for (auto& item : t.items()) remap_accessor(item.value());
        if (prim.contains("extensions") && prim["extensions"].contains("KHR_draco_mesh_compression"))
          remap_view(prim["extensions"]["KHR_draco_mesh_compression"]["bufferView"]);
        return;
      }
      const PrimitiveGeometry& g = *r->decoded;
      if (r->meshopt) {
        write_meshopt(prim, g, *r->meshopt);
        return;
      }
      if (r->stream.empty()) {
        write_plain(prim, g);
        return;
      }
      json attributes = json::object(), ids = json::object();
      for (const VertexAttribute& attr : g.attributes)
        attributes[attr.semantic] = new_accessor(attr, attr.count(), attr.semantic == "POSITION");
      for (const auto& [semantic, id] : r->attribute_ids) ids[semantic] = id;
      VertexAttribute index_shape;
      index_shape.components = 1;
      index_shape.component_type = g.num_vertices() > 65535 ? ComponentType::Uint32 : ComponentType::Uint16;
      prim["attributes"] = attributes;
      prim["indices"] = new_accessor(index_shape, g.indices.size(), false);
      prim["mode"] = 4;  // strips and fans were triangulated
      const std::size_t view =
          add_view(std::string_view(reinterpret_cast<const char*>(r->stream.data()), r->stream.size()), 0,
                   json::object());
      geometry_bytes += r->stream.size();
      prim["extensions"]["KHR_draco_mesh_compression"] = {{"bufferView", view}, {"attributes", ids}};
    });
  }

  // A replaced sampler's keys: its times (one accessor per distinct list and storage) and values.
  std::map<std::pair<bool, std::vector<float>>, std::size_t> written_times = {};
  std::size_t animation_bytes = 0;
  void write_sampler(json& s, const SamplerReplacement& r) {
    if (r.times.empty() || r.components < 1 || r.components > 4 ||
        r.values.size() != r.times.size() * std::size_t(r.components) ||
        r.meshopt_input.has_value() != r.meshopt_output.has_value())
      throw std::invalid_argument("serialize_asset: an animation replacement's keys and values disagree");
    const bool meshopt = r.meshopt_input.has_value();
    auto meshopt_view = [&](const MeshoptView& mv) {
      animation_bytes += mv.stream.size();
      return add_compressed_view(mv, false);
    };
    auto float_view = [&](const std::vector<float>& v) {
      animation_bytes += v.size() * 4;
      return add_view(std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * 4), 0,
                      json::object());
    };
    const auto key = std::make_pair(meshopt, r.times);
    auto at = written_times.find(key);
    if (at == written_times.end()) {
      VertexAttribute shape;
      shape.components = 1;
      shape.values = r.times;
      const std::size_t input = new_accessor(shape, r.times.size(), true);
      accessors[input]["bufferView"] = meshopt ? meshopt_view(*r.meshopt_input) : float_view(r.times);
      at = written_times.emplace(key, input).first;
    }
    s["input"] = at->second;
    VertexAttribute shape;
    shape.components = r.components;
    shape.component_type = meshopt ? r.output_type : ComponentType::Float;
    shape.normalized = meshopt && r.output_normalized;
    const std::size_t output = new_accessor(shape, r.times.size(), false);
    accessors[output]["bufferView"] = meshopt ? meshopt_view(*r.meshopt_output) : float_view(r.values);
    s["output"] = output;
  }

  void remap_rest() {
    for_each_metadata_view(out, [&](json& v) { remap_view(v); });
    if (out.contains("skins"))
      for (json& s : out["skins"])
        if (s.contains("inverseBindMatrices")) remap_accessor(s["inverseBindMatrices"]);
    if (out.contains("animations"))
      for (std::size_t a = 0; a < out["animations"].size(); ++a) {
        json& an = out["animations"][a];
        if (!an.contains("samplers")) continue;
        for (std::size_t i = 0; i < an["samplers"].size(); ++i) {
          json& s = an["samplers"][i];
          if (const SamplerReplacement* r = animations->find(a, i)) {
            write_sampler(s, *r);
            continue;
          }
          if (s.contains("input")) remap_accessor(s["input"]);
          if (s.contains("output")) remap_accessor(s["output"]);
        }
      }
    if (out.contains("nodes"))
      for (json& n : out["nodes"])
        if (n.contains("extensions") && n["extensions"].contains("EXT_mesh_gpu_instancing") &&
            n["extensions"]["EXT_mesh_gpu_instancing"].contains("attributes"))
          for (auto& item : n["extensions"]["EXT_mesh_gpu_instancing"]["attributes"].items())
            remap_accessor(item.value());
  }

  // Images: the same bytes. A GLB carries every image in a buffer view; a .gltf keeps data URIs as
  // they were and writes each external file once, inside the output's folder (gltf::output_name),
  // its URI the percent-encoded name. `taken` holds the names already used (the .gltf, the .bin).
  std::vector<std::pair<std::string, std::string>> place_images(std::vector<std::string> taken) {
    std::vector<std::pair<std::string, std::string>> external;
    std::vector<std::pair<std::filesystem::path, std::string>> named;  // source -> written name
    if (!out.contains("images")) return external;
    for (std::size_t i = 0; i < out["images"].size(); ++i) {
      json& img = out["images"][i];
      if (images.bytes_of[i]) {
        place_replaced(i, taken, external);
        continue;
      }
      if (img.contains("bufferView")) {
        remap_view(img["bufferView"]);
        continue;
      }
      if (format == AssetFormat::Glb) {
        img.erase("uri");
        img["mimeType"] = asset.images[i].mime;
        img["bufferView"] = add_view(asset.images[i].bytes, 0, json::object());
      } else if (asset.images[i].external) {
        const std::filesystem::path& source = asset.images[i].relative_path;
        auto at = std::find_if(named.begin(), named.end(), [&](const auto& n) { return n.first == source; });
        if (at == named.end()) {
          named.emplace_back(source, gltf::output_name(source, taken));
          at = named.end() - 1;
          external.emplace_back(at->second, asset.images[i].bytes);
        }
        img["uri"] = gltf::percent_encode_path(at->second);
      }
    }
    return external;
  }

  // A replaced image (or an appended alternative): in a buffer view in a GLB or where the input had
  // one; otherwise a file named after the image it stands for, with its new format's extension.
  void place_replaced(std::size_t i, std::vector<std::string>& taken,
                      std::vector<std::pair<std::string, std::string>>& external) {
    json& img = out["images"][i];
    const ImageReplacement& r = *images.bytes_of[i];
    const std::size_t origin = images.origin[i];
    const bool in_view = format == AssetFormat::Glb || asset.doc["images"][origin].contains("bufferView");
    img.erase("uri");
    img.erase("bufferView");
    img["mimeType"] = r.mime;
    if (in_view) {
      img["bufferView"] = add_view(r.bytes, 0, json::object());
      return;
    }
    // taken[0] is the .gltf's own name, whose stem names images that had no file.
    std::filesystem::path name =
        asset.images[origin].external
            ? asset.images[origin].relative_path
            : std::filesystem::path(std::filesystem::path(taken.front()).stem().string() + "_image" +
                                    std::to_string(origin));
    name.replace_extension(image_file_extension(r.mime));
    const std::string written = gltf::output_name(name, taken);
    external.emplace_back(written, r.bytes);
    img["uri"] = gltf::percent_encode_path(written);
  }

  // KHR_draco_mesh_compression is listed exactly when some primitive of the output uses it, and
  // EXT_meshopt_compression when some buffer view does (required: its fallback buffer has no
  // data). KHR_mesh_quantization is added when a written accessor needs it and otherwise left as
  // the input lists it (its other accessors may need it).
  void set_extensions() {
    bool draco = false;
    for_each_primitive([&](json& prim, const AssetPrimitive&, const DracoReplacement*) {
      draco =
          draco || (prim.contains("extensions") && prim["extensions"].contains("KHR_draco_mesh_compression"));
    });
    list_extension("KHR_draco_mesh_compression", draco, true);
    list_extension("EXT_meshopt_compression", fallback_size > 0, true);
    if (quantized) list_extension("KHR_mesh_quantization", true, false);
  }
  void list_extension(const char* name, bool used, bool remove_unused) {
    for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
      if (!used && !out.contains(key)) continue;
      json& list = out[key];
      if (!list.is_array()) list = json::array();
      const auto at = std::find(list.begin(), list.end(), name);
      if (used && at == list.end()) list.push_back(name);
      if (!used && remove_unused && at != list.end()) list.erase(at);
      if (list.empty()) out.erase(key);
    }
  }
};

std::string glb_container(const std::string& json_text, const std::string& bin) {
  std::string j = json_text;
  while (j.size() % 4) j.push_back(' ');
  std::string b = bin;
  while (b.size() % 4) b.push_back('\0');
  const std::uint64_t total = 12 + 8 + j.size() + (b.empty() ? 0 : 8 + b.size());
  if (total > 0xffffffffu) throw MeshIoError("GLB would exceed 4 GiB");
  std::string out;
  out.reserve(total);
  auto u32 = [&](std::uint32_t v) {
    char c[4];
    std::memcpy(c, &v, 4);
    out.append(c, 4);
  };
  out.append("glTF", 4);
  u32(2);
  u32(static_cast<std::uint32_t>(total));
  u32(static_cast<std::uint32_t>(j.size()));
  u32(0x4E4F534Au);
  out += j;
  if (!b.empty()) {
    u32(static_cast<std::uint32_t>(b.size()));
    u32(0x004E4942u);
    out += b;
  }
  return out;
}

}  // namespace

std::vector<std::string> writer_warnings(const GltfAsset& asset) {
  const std::vector<std::string> unknown = unknown_extensions(asset.doc);
  if (unknown.empty()) return {};
  std::string list;
  for (const std::string& e : unknown) list += (list.empty() ? "" : ", ") + e;
  return {asset.name +
          ": the written file keeps every accessor and buffer view at its index, unused ones "
          "included, because " +
          list + (unknown.size() > 1 ? " are extensions" : " is an extension") +
          " jodtune does not know, which may refer to them"};
}

AssetFormat asset_format_for(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == "glb") return AssetFormat::Glb;
  if (ext == "gltf") return AssetFormat::Gltf;
  throw MeshIoError(path + ": a glTF asset is written as .glb or .gltf, not '." + ext + "'");
}

std::size_t AssetFiles::total_bytes() const {
  std::size_t total = 0;
  for (const auto& f : files) total += f.second.size();
  return total;
}

namespace {

// The document with its replacements laid out: out (JSON), the buffer (or just its size).
Builder build(const GltfAsset& asset, const AssetReplacements& replacements, AssetFormat format,
              bool sizes_only, const std::string& stem, const ImageReplacements& images,
              const AnimationReplacements& animations,
              std::vector<std::pair<std::string, std::string>>& external) {
  if (replacements.size() != asset.primitives.size())
    throw std::invalid_argument("serialize_asset: one replacement slot per primitive is needed");
  Builder b{asset, replacements, format, asset.doc, &animations};
  b.images = plan_image_replacements(b.out, asset.images, images);
  b.sizes_only = sizes_only;
  b.keep_all = !unknown_extensions(asset.doc).empty();
  b.mark();
  b.copy_kept();
  b.rewrite_primitives();
  b.remap_rest();
  external = b.place_images({stem + ".gltf", stem + ".bin"});
  b.set_extensions();
  if (b.images.any) list_texture_format_extensions(b.out, asset.doc);
  b.out.erase("accessors");
  b.out.erase("bufferViews");
  b.out.erase("buffers");
  if (!b.accessors.empty()) b.out["accessors"] = b.accessors;
  if (!b.views.empty()) b.out["bufferViews"] = b.views;
  return b;
}

json buffers_entry(std::size_t bytes, const std::string& uri, std::size_t fallback) {
  json buffer = {{"byteLength", bytes}};
  if (!uri.empty()) buffer["uri"] = uri;
  json out = json::array({buffer});
  if (fallback)
    out.push_back(
        {{"byteLength", fallback}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
  return out;
}

std::size_t padded4(std::size_t n) { return (n + 3) / 4 * 4; }

}  // namespace

AssetFiles serialize_asset(const GltfAsset& asset, const AssetReplacements& replacements, AssetFormat format,
                           const std::string& stem, const ImageReplacements& images,
                           const AnimationReplacements& animations) {
  std::vector<std::pair<std::string, std::string>> external;
  Builder b = build(asset, replacements, format, false, stem, images, animations, external);
  AssetFiles files;
  files.geometry_bytes = b.geometry_bytes;
  files.animation_bytes = b.animation_bytes;
  if (format == AssetFormat::Glb) {
    if (b.bin_size) b.out["buffers"] = buffers_entry(b.bin_size, "", b.fallback_size);
    files.files.emplace_back(stem + ".glb", glb_container(b.out.dump(), b.bin));
  } else {
    const std::string bin_name = stem + ".bin";
    if (b.bin_size)
      b.out["buffers"] = buffers_entry(b.bin_size, gltf::percent_encode_path(bin_name), b.fallback_size);
    files.files.emplace_back(stem + ".gltf", b.out.dump(1) + "\n");
    if (b.bin_size) files.files.emplace_back(bin_name, std::move(b.bin));
    for (const auto& e : external) files.files.push_back(e);
  }
  return files;
}

std::size_t serialized_size(const GltfAsset& asset, const AssetReplacements& replacements, AssetFormat format,
                            const std::string& stem, const ImageReplacements& images,
                            const AnimationReplacements& animations) {
  std::vector<std::pair<std::string, std::string>> external;
  Builder b = build(asset, replacements, format, true, stem, images, animations, external);
  if (format == AssetFormat::Glb) {
    if (b.bin_size) b.out["buffers"] = buffers_entry(b.bin_size, "", b.fallback_size);
    return 12 + 8 + padded4(b.out.dump().size()) + (b.bin_size ? 8 + padded4(b.bin_size) : 0);
  }
  if (b.bin_size)
    b.out["buffers"] = buffers_entry(b.bin_size, gltf::percent_encode_path(stem + ".bin"), b.fallback_size);
  std::size_t total = b.out.dump(1).size() + 1 + b.bin_size;
  for (const auto& e : external) total += e.second.size();
  return total;
}

std::size_t write_asset(const GltfAsset& asset, const AssetReplacements& replacements,
                        const std::string& path, const ImageReplacements& images,
                        const AnimationReplacements& animations) {
  const std::filesystem::path target(path);
  const AssetFiles files = serialize_asset(asset, replacements, asset_format_for(path),
                                           target.stem().string(), images, animations);
  const std::filesystem::path folder = target.parent_path();
  std::vector<std::filesystem::path> written;
  try {
    // Companion files first and the .gltf/.glb last, so a reader never finds a document whose
    // resources are missing.
    for (std::size_t i = files.files.size(); i-- > 0;) {
      const std::filesystem::path p = i == 0 ? target : folder / files.files[i].first;
      if (i > 0 && !p.parent_path().empty()) std::filesystem::create_directories(p.parent_path());
      const bool existed = std::filesystem::exists(p);
      write_file_atomically(p.string(), files.files[i].second);
      // A file that was there before (an image shared with the input's folder) is never removed.
      if (!existed) written.push_back(p);
    }
  } catch (...) {
    std::error_code ignored;
    for (const auto& p : written) std::filesystem::remove(p, ignored);
    throw;
  }
  return files.total_bytes();
}

}  // namespace jt
