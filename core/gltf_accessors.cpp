// Buffer views and accessors, checked before use (glTF 2.0 §3.6; KHR_mesh_quantization widens the
// component types a vertex attribute may have, which the decoding below covers for every type).
#include "core/gltf_accessors.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/component_values.h"
#include "core/mesh_io.h"

namespace jt {

namespace {

template <typename T>
float load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return static_cast<float>(v);
}

}  // namespace

// One component as a float, normalized integers mapped as glTF §3.11 prescribes.
float decode_component(const char* p, int component_type, bool normalized) {
  switch (component_type) {
    case 5120:
      return normalized ? std::max(load<std::int8_t>(p) / 127.0f, -1.0f) : load<std::int8_t>(p);
    case 5121:
      return normalized ? load<std::uint8_t>(p) / 255.0f : load<std::uint8_t>(p);
    case 5122:
      return normalized ? std::max(load<std::int16_t>(p) / 32767.0f, -1.0f) : load<std::int16_t>(p);
    case 5123:
      return normalized ? load<std::uint16_t>(p) / 65535.0f : load<std::uint16_t>(p);
    case 5125:
      return load<std::uint32_t>(p);
    default:
      return load<float>(p);
  }
}

namespace gltf {

using nlohmann::json;

int component_size(int t) {
  switch (t) {
    case 5120:
    case 5121:
      return 1;
    case 5122:
    case 5123:
      return 2;
    case 5125:
    case 5126:
      return 4;
    default:
      return 0;
  }
}

int type_components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

void Document::fail(const std::string& what) const { throw MeshIoError(name + ": glTF: " + what); }

const json& Document::array(const char* key) const {
  static const json empty = json::array();
  if (!doc.contains(key)) return empty;
  if (!doc[key].is_array()) fail(std::string("'") + key + "' is not an array");
  return doc[key];
}

std::size_t Document::index(const json& obj, const char* key, std::size_t count,
                            const std::string& what) const {
  if (!obj.is_object() || !obj.contains(key)) fail(what + " has no '" + key + "'");
  const json& v = obj[key];
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() >= count)
    fail(what + ": " + key + " " + v.dump() + " is not one of the " + std::to_string(count) + " defined");
  return static_cast<std::size_t>(v.get<std::uint64_t>());
}

std::uint64_t Document::uint_or(const json& obj, const char* key, std::uint64_t fallback,
                                const std::string& what) const {
  if (!obj.contains(key)) return fallback;
  if (!obj[key].is_number_unsigned()) fail(what + ": '" + key + "' is not a non-negative integer");
  return obj[key].get<std::uint64_t>();
}

void Document::check_views_and_accessors() const {
  const json& views = array("bufferViews");
  for (std::size_t v = 0; v < views.size(); ++v) {
    const std::string what = "bufferView " + std::to_string(v);
    if (!views[v].is_object()) fail(what + " is not an object");
    const std::size_t b = index(views[v], "buffer", buffers.size(), what);
    const std::uint64_t offset = uint_or(views[v], "byteOffset", 0, what);
    if (!views[v].contains("byteLength")) fail(what + " has no byteLength");
    const std::uint64_t length = uint_or(views[v], "byteLength", 0, what);
    if (offset > buffers[b].size() || length > buffers[b].size() - offset)
      fail(what + " (bytes " + std::to_string(offset) + "+" + std::to_string(length) +
           ") runs past the end of buffer " + std::to_string(b) + " (" + std::to_string(buffers[b].size()) +
           " bytes)");
    const std::uint64_t stride = uint_or(views[v], "byteStride", 0, what);
    if (stride != 0 && (stride < 4 || stride > 252))
      fail(what + ": byteStride " + std::to_string(stride) + " is outside 4..252");
  }
  const json& accessors = array("accessors");
  for (std::size_t a = 0; a < accessors.size(); ++a) {
    const std::string what = "accessor " + std::to_string(a);
    const json& acc = accessors[a];
    if (!acc.is_object()) fail(what + " is not an object");
    const int size = component_size(static_cast<int>(uint_or(acc, "componentType", 0, what)));
    if (size == 0) fail(what + " has an unknown componentType");
    if (!acc.contains("type") || !acc["type"].is_string() ||
        type_components(acc["type"].get<std::string>()) == 0)
      fail(what + " has an unknown type");
    if (!acc.contains("count")) fail(what + " has no count");
    const std::uint64_t count = uint_or(acc, "count", 0, what);
    if (count == 0) fail(what + ": count must be at least 1");
    if (acc.contains("normalized") && !acc["normalized"].is_boolean())
      fail(what + ": 'normalized' is not a boolean");
    if (acc.contains("sparse")) {
      const json& sp = acc["sparse"];
      if (!sp.is_object()) fail(what + ": sparse is not an object");
      const std::uint64_t n = uint_or(sp, "count", 0, what + " sparse");
      if (n == 0 || n > count)
        fail(what + ": sparse count " + std::to_string(n) + " is not in 1.." + std::to_string(count));
      for (const char* part : {"indices", "values"}) {
        if (!sp.contains(part) || !sp[part].is_object()) fail(what + ": sparse has no " + part);
        const std::size_t v = index(sp[part], "bufferView", views.size(), what + " sparse " + part);
        const std::uint64_t off = uint_or(sp[part], "byteOffset", 0, what);
        const std::uint64_t elem =
            std::string(part) == "indices"
                ? std::uint64_t(component_size(int(uint_or(sp[part], "componentType", 0, what))))
                : std::uint64_t(size) * type_components(acc["type"].get<std::string>());
        if (elem == 0) fail(what + ": sparse indices have an unknown componentType");
        const std::size_t len = view_bytes(v).size();
        if (off > len || n > (len - off) / elem)
          fail(what + ": sparse " + part + " need more bytes than bufferView " + std::to_string(v) + " has");
      }
    }
    if (!acc.contains("bufferView")) continue;
    const std::size_t v = index(acc, "bufferView", views.size(), what);
    const std::uint64_t elem = std::uint64_t(size) * type_components(acc["type"].get<std::string>());
    std::uint64_t stride = uint_or(views[v], "byteStride", 0, what);
    if (stride == 0) stride = elem;
    if (stride < elem)
      fail(what + ": byteStride of bufferView " + std::to_string(v) + " is smaller than an element");
    const std::uint64_t offset = uint_or(acc, "byteOffset", 0, what);
    const std::size_t len = view_bytes(v).size();
    if (offset > len || elem > len - offset || (count - 1) > (len - offset - elem) / stride)
      fail(what + ": " + std::to_string(count) + " elements need more bytes than bufferView " +
           std::to_string(v) + " has (" + std::to_string(len) + ")");
  }
}

std::string_view Document::view_bytes(std::size_t v) const {
  const json& view = doc["bufferViews"][v];
  const std::size_t b = view["buffer"].get<std::size_t>();
  return std::string_view(buffers[b])
      .substr(uint_or(view, "byteOffset", 0, "bufferView"), view["byteLength"].get<std::uint64_t>());
}

int Document::components(std::size_t a) const {
  return type_components(doc["accessors"][a]["type"].get<std::string>());
}

bool Document::is_sparse(std::size_t a) const { return doc["accessors"][a].contains("sparse"); }

bool Document::has_data(std::size_t a) const {
  return doc["accessors"][a].contains("bufferView") || is_sparse(a);
}

std::size_t Document::span_bytes(std::size_t a) const {
  const json& acc = doc["accessors"][a];
  if (!acc.contains("bufferView")) return 0;
  const int size = component_size(acc["componentType"].get<int>());
  const std::uint64_t elem = std::uint64_t(size) * components(a);
  std::uint64_t stride =
      uint_or(doc["bufferViews"][acc["bufferView"].get<std::size_t>()], "byteStride", 0, "");
  if (stride == 0) stride = elem;
  return static_cast<std::size_t>((acc["count"].get<std::uint64_t>() - 1) * stride + elem);
}

VertexAttribute Document::shape(std::size_t a, const std::string& semantic) const {
  const json& acc = doc["accessors"][a];
  VertexAttribute out;
  out.semantic = semantic;
  out.components = components(a);
  out.component_type = static_cast<ComponentType>(acc["componentType"].get<int>());
  out.normalized = acc.value("normalized", false);
  return out;
}

VertexAttribute Document::read_attribute(std::size_t a, const std::string& semantic) const {
  VertexAttribute out = shape(a, semantic);
  const std::string what = "accessor " + std::to_string(a) + " (" + semantic + ")";
  if (out.components > 4) fail(what + " is a matrix, not a vertex attribute");
  if (is_sparse(a)) fail(what + " is sparse");
  if (!has_data(a)) fail(what + " has no bufferView");
  const json& acc = doc["accessors"][a];
  const int type = static_cast<int>(out.component_type), size = component_size(type);
  const std::size_t count = acc["count"].get<std::size_t>();
  const std::string_view bytes = view_bytes(acc["bufferView"].get<std::size_t>());
  std::size_t stride =
      uint_or(doc["bufferViews"][acc["bufferView"].get<std::size_t>()], "byteStride", 0, what);
  if (stride == 0) stride = std::size_t(size) * out.components;
  const char* base = bytes.data() + uint_or(acc, "byteOffset", 0, what);
  out.values.resize(count * out.components);
  float* dst = out.values.data();
  for (std::size_t i = 0; i < count; ++i)
    for (int k = 0; k < out.components; ++k)
      *dst++ = decode_component(base + i * stride + k * size, type, out.normalized);
  for (float v : out.values)
    if (!std::isfinite(v)) fail(what + " holds a value that is not finite (NaN or Inf)");
  return out;
}

std::vector<float> Document::read_floats(std::size_t a, const std::string& what) const {
  const json& acc = doc["accessors"][a];
  if (acc["componentType"].get<int>() != 5126)
    fail(what + ": accessor " + std::to_string(a) + " is not float");
  if (is_sparse(a))
    fail(what + ": accessor " + std::to_string(a) + " is sparse, which jodtune does not read here");
  if (!has_data(a)) fail(what + ": accessor " + std::to_string(a) + " has no bufferView");
  const int n = components(a);
  const std::size_t count = acc["count"].get<std::size_t>();
  const std::size_t view = acc["bufferView"].get<std::size_t>();
  std::size_t stride = uint_or(doc["bufferViews"][view], "byteStride", 0, what);
  if (stride == 0) stride = std::size_t(4) * n;
  const char* base = view_bytes(view).data() + uint_or(acc, "byteOffset", 0, what);
  std::vector<float> out(count * n);
  for (std::size_t i = 0; i < count; ++i)
    for (int k = 0; k < n; ++k) {
      const float v = load<float>(base + i * stride + 4 * k);
      if (!std::isfinite(v))
        fail(what + ": accessor " + std::to_string(a) + " holds a value that is not finite");
      out[i * n + k] = v;
    }
  return out;
}

std::vector<std::uint32_t> Document::read_indices(std::size_t a, std::size_t vertices) const {
  const json& acc = doc["accessors"][a];
  const std::string what = "accessor " + std::to_string(a) + " (indices)";
  const int type = acc["componentType"].get<int>();
  if (type != 5121 && type != 5123 && type != 5125) fail(what + " is not an unsigned integer accessor");
  if (components(a) != 1) fail(what + " is not SCALAR");
  if (is_sparse(a)) fail(what + " is sparse");
  if (!has_data(a)) fail(what + " has no bufferView");
  const std::size_t count = acc["count"].get<std::size_t>();
  const std::string_view bytes = view_bytes(acc["bufferView"].get<std::size_t>());
  const char* base = bytes.data() + uint_or(acc, "byteOffset", 0, what);
  const int size = component_size(type);
  std::vector<std::uint32_t> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    const char* p = base + i * size;
    std::uint32_t v = type == 5121   ? std::uint8_t(*p)
                      : type == 5123 ? std::uint32_t(load<std::uint16_t>(p))
                                     : 0;
    if (type == 5125) std::memcpy(&v, p, 4);
    if (v >= vertices)
      fail(what + ": index " + std::to_string(v) + " at position " + std::to_string(i) +
           " is out of range (" + std::to_string(vertices) + " vertices)");
    out[i] = v;
  }
  return out;
}

std::vector<std::uint32_t> triangle_list(std::vector<std::uint32_t> idx, int mode) {
  if (mode == 4) {
    idx.resize(idx.size() / 3 * 3);
    return idx;
  }
  std::vector<std::uint32_t> out;
  if (idx.size() >= 3) out.reserve((idx.size() - 2) * 3);
  for (std::size_t k = 2; k < idx.size(); ++k) {
    if (mode == 5) {
      const bool odd = k % 2 == 1;
      out.insert(out.end(), {idx[odd ? k - 1 : k - 2], idx[odd ? k - 2 : k - 1], idx[k]});
    } else {
      out.insert(out.end(), {idx[0], idx[k - 1], idx[k]});
    }
  }
  return out;
}

}  // namespace gltf
}  // namespace jt
