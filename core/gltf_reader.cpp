// glTF 2.0 (.gltf and .glb), read with nlohmann-json and bounds-checked accessors. Every triangle
// primitive of the default scene is merged, node transforms applied; KHR_draco_mesh_compression
// primitives are decoded with Draco's mesh decoder. (Draco's own glTF importer trusts index values
// and accessor sizes and crashes on malformed files, so it is not used.) glTF splits vertices at
// attribute seams; positions are welded back so the geometry is one surface.
#include <draco/compression/decode.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/draco_convert.h"
#include "core/file_bytes.h"
#include "core/mesh_readers.h"
#include "core/weld.h"

namespace jt {
namespace {

using nlohmann::json;

// Vertex data of one primitive, per glTF vertex, in world space.
struct Primitive {
  std::vector<Vec3> positions;
  std::vector<Vec3f> normals, colors;
  std::vector<Vec2f> texcoords;
  std::vector<std::uint32_t> indices;  // triangle list
};

class GltfParser {
 public:
  GltfParser(const json& doc, std::vector<std::string> buffers, const std::string& name)
      : doc_(doc), buffers_(std::move(buffers)), name_(name) {}

  Mesh parse() {
    if (!doc_.is_object()) fail("top level is not a JSON object");
    const json& asset = member(doc_, "asset");
    if (!asset.is_object() || !asset.contains("version") || !asset["version"].is_string() ||
        asset["version"].get<std::string>().rfind("2.", 0) != 0)
      fail("asset.version must be \"2.x\"");
    for (const json& ext : array_or_empty(doc_, "extensionsRequired"))
      if (!ext.is_string() || ext != "KHR_draco_mesh_compression")
        fail("required extension " + (ext.is_string() ? ext.get<std::string>() : std::string("?")) +
             " is not supported");
    const json& nodes = array_or_empty(doc_, "nodes");
    const json& scenes = array_or_empty(doc_, "scenes");
    if (!scenes.empty()) {
      const std::size_t s = doc_.contains("scene") ? index_of(doc_["scene"], scenes.size(), "scene") : 0;
      for (const json& n : array_or_empty(scenes[s], "nodes"))
        visit(index_of(n, nodes.size(), "scene node"), Eigen::Matrix4d::Identity(), 0);
    } else if (!nodes.empty()) {
      for (std::size_t n = 0; n < nodes.size(); ++n) visit(n, Eigen::Matrix4d::Identity(), 0);
    } else {
      const json& meshes = array_or_empty(doc_, "meshes");
      for (std::size_t m = 0; m < meshes.size(); ++m) add_mesh(m, Eigen::Matrix4d::Identity());
    }
    return merge();
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw MeshIoError(name_ + ": glTF: " + what); }

  const json& member(const json& obj, const char* key) const {
    if (!obj.is_object() || !obj.contains(key)) fail(std::string("missing '") + key + "'");
    return obj[key];
  }
  const json& array_or_empty(const json& obj, const char* key) const {
    static const json empty = json::array();
    if (!obj.is_object() || !obj.contains(key)) return empty;
    if (!obj[key].is_array()) fail(std::string("'") + key + "' is not an array");
    return obj[key];
  }
  std::size_t index_of(const json& v, std::size_t count, const char* what) const {
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() >= count)
      fail(std::string(what) + " index is not one of the " + std::to_string(count) + " defined");
    return static_cast<std::size_t>(v.get<std::uint64_t>());
  }
  std::uint64_t uint_or(const json& obj, const char* key, std::uint64_t fallback) const {
    if (!obj.contains(key)) return fallback;
    if (!obj[key].is_number_unsigned()) fail(std::string("'") + key + "' is not a non-negative integer");
    return obj[key].get<std::uint64_t>();
  }

  Eigen::Matrix4d local_matrix(const json& node) const {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    auto numbers = [&](const char* key, std::size_t n) {
      const json& a = node[key];
      if (!a.is_array() || a.size() != n)
        fail(std::string("node ") + key + " must have " + std::to_string(n) + " numbers");
      std::vector<double> v(n);
      for (std::size_t i = 0; i < n; ++i) {
        if (!a[i].is_number()) fail(std::string("node ") + key + " is not numeric");
        v[i] = a[i].get<double>();
      }
      return v;
    };
    if (node.contains("matrix")) {
      const auto v = numbers("matrix", 16);
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m(r, c) = v[4 * c + r];  // column-major
      return m;
    }
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    if (node.contains("translation")) {
      const auto v = numbers("translation", 3);
      t.translate(Eigen::Vector3d(v[0], v[1], v[2]));
    }
    if (node.contains("rotation")) {
      const auto v = numbers("rotation", 4);  // x y z w
      Eigen::Quaterniond q(v[3], v[0], v[1], v[2]);
      if (q.norm() == 0.0) fail("node rotation is a zero quaternion");
      t.rotate(q.normalized());
    }
    if (node.contains("scale")) {
      const auto v = numbers("scale", 3);
      t.scale(Eigen::Vector3d(v[0], v[1], v[2]));
    }
    return t.matrix();
  }

  void visit(std::size_t n, const Eigen::Matrix4d& parent, int depth) {
    // Node graphs must be trees; a cycle or absurd depth is malformed.
    if (depth > 64) fail("node hierarchy deeper than 64 (cycle?)");
    const json& node = doc_["nodes"][n];
    if (!node.is_object()) fail("node is not an object");
    const Eigen::Matrix4d world = parent * local_matrix(node);
    if (node.contains("mesh"))
      add_mesh(index_of(node["mesh"], array_or_empty(doc_, "meshes").size(), "mesh"), world);
    for (const json& c : array_or_empty(node, "children"))
      visit(index_of(c, doc_["nodes"].size(), "child node"), world, depth + 1);
  }

  // Bytes of buffer view `v`, checked against its buffer.
  std::string_view view_bytes(std::size_t v, std::size_t* stride) const {
    const json& view = doc_["bufferViews"][v];
    const std::size_t b = index_of(member(view, "buffer"), buffers_.size(), "buffer");
    const std::uint64_t offset = uint_or(view, "byteOffset", 0), length = uint_or(view, "byteLength", 0);
    if (offset > buffers_[b].size() || length > buffers_[b].size() - offset)
      fail("bufferView " + std::to_string(v) + " runs past the end of its buffer");
    if (stride) *stride = static_cast<std::size_t>(uint_or(view, "byteStride", 0));
    return std::string_view(buffers_[b]).substr(offset, length);
  }

  // Accessor `a` as `comps` doubles per element (normalized integers mapped to [0,1] / [-1,1]).
  std::vector<double> read_accessor(std::size_t a, int comps_wanted, std::size_t* count_out) const {
    const json& acc = doc_["accessors"][a];
    if (acc.contains("sparse")) fail("sparse accessors are not supported");
    const std::uint64_t count = uint_or(acc, "count", 0);
    const std::string type = member(acc, "type").is_string() ? acc["type"].get<std::string>() : "";
    const int comps = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 0;
    if (comps == 0) fail("accessor " + std::to_string(a) + " has an unsupported type");
    if (comps < comps_wanted) fail("accessor " + std::to_string(a) + " has too few components");
    const std::uint64_t ct = uint_or(acc, "componentType", 0);
    int size = 0;
    switch (ct) {
      case 5120:
      case 5121:
        size = 1;
        break;
      case 5122:
      case 5123:
        size = 2;
        break;
      case 5125:
      case 5126:
        size = 4;
        break;
      default:
        fail("accessor " + std::to_string(a) + " has an unknown componentType");
    }
    const bool normalized =
        acc.contains("normalized") && acc["normalized"].is_boolean() && acc["normalized"].get<bool>();
    if (!acc.contains("bufferView")) fail("accessor " + std::to_string(a) + " has no bufferView");
    std::size_t stride = 0;
    const std::string_view bytes = view_bytes(
        index_of(acc["bufferView"], array_or_empty(doc_, "bufferViews").size(), "bufferView"), &stride);
    const std::uint64_t elem = static_cast<std::uint64_t>(size) * comps;
    if (stride == 0) stride = elem;
    if (stride < elem) fail("accessor " + std::to_string(a) + ": byteStride smaller than an element");
    const std::uint64_t offset = uint_or(acc, "byteOffset", 0);
    if (count > 0 && (offset > bytes.size() || (count - 1) > (bytes.size() - offset) / stride ||
                      offset + (count - 1) * stride + elem > bytes.size()))
      fail("accessor " + std::to_string(a) + " needs more bytes than its bufferView has");
    std::vector<double> out(count * comps_wanted);
    for (std::uint64_t i = 0; i < count; ++i)
      for (int k = 0; k < comps_wanted; ++k) {
        const char* p = bytes.data() + offset + i * stride + k * size;
        double v = 0;
        switch (ct) {
          case 5120:
            v = normalized ? std::max(load<std::int8_t>(p) / 127.0, -1.0) : load<std::int8_t>(p);
            break;
          case 5121:
            v = normalized ? load<std::uint8_t>(p) / 255.0 : load<std::uint8_t>(p);
            break;
          case 5122:
            v = normalized ? std::max(load<std::int16_t>(p) / 32767.0, -1.0) : load<std::int16_t>(p);
            break;
          case 5123:
            v = normalized ? load<std::uint16_t>(p) / 65535.0 : load<std::uint16_t>(p);
            break;
          case 5125:
            v = load<std::uint32_t>(p);
            break;
          case 5126:
            v = load<float>(p);
            break;
        }
        out[i * comps_wanted + k] = v;
      }
    if (count_out) *count_out = static_cast<std::size_t>(count);
    return out;
  }
  template <typename T>
  static double load(const char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return static_cast<double>(v);
  }

  void add_mesh(std::size_t m, const Eigen::Matrix4d& world) {
    const json& mesh = doc_["meshes"][m];
    for (const json& prim : array_or_empty(mesh, "primitives")) {
      if (!prim.is_object()) fail("primitive is not an object");
      const std::uint64_t mode = uint_or(prim, "mode", 4);
      if (mode < 4 || mode > 6) continue;  // points and lines carry no surface
      Primitive p;
      if (prim.contains("extensions") && prim["extensions"].is_object() &&
          prim["extensions"].contains("KHR_draco_mesh_compression"))
        read_draco(prim["extensions"]["KHR_draco_mesh_compression"], p);
      else
        read_plain(prim, static_cast<int>(mode), p);
      transform(p, world);
      prims_.push_back(std::move(p));
    }
  }

  void read_plain(const json& prim, int mode, Primitive& p) const {
    const json& attrs = member(prim, "attributes");
    const std::size_t n_acc = array_or_empty(doc_, "accessors").size();
    std::size_t nv = 0;
    const auto pos = read_accessor(index_of(member(attrs, "POSITION"), n_acc, "accessor"), 3, &nv);
    p.positions.resize(nv);
    for (std::size_t i = 0; i < nv; ++i) p.positions[i] = Vec3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    auto optional = [&](const char* key, int comps) -> std::vector<double> {
      if (!attrs.contains(key)) return {};
      std::size_t n = 0;
      auto v = read_accessor(index_of(attrs[key], n_acc, "accessor"), comps, &n);
      if (n != nv) fail(std::string(key) + " count differs from POSITION count");
      return v;
    };
    const auto nor = optional("NORMAL", 3), tex = optional("TEXCOORD_0", 2), col = optional("COLOR_0", 3);
    for (std::size_t i = 0; i < nv && !nor.empty(); ++i)
      p.normals.emplace_back(float(nor[3 * i]), float(nor[3 * i + 1]), float(nor[3 * i + 2]));
    for (std::size_t i = 0; i < nv && !tex.empty(); ++i)
      p.texcoords.emplace_back(float(tex[2 * i]), 1.0f - float(tex[2 * i + 1]));  // glTF origin: top left
    for (std::size_t i = 0; i < nv && !col.empty(); ++i)
      p.colors.emplace_back(float(col[3 * i]), float(col[3 * i + 1]), float(col[3 * i + 2]));

    std::vector<std::uint32_t> idx;
    if (prim.contains("indices")) {
      std::size_t ni = 0;
      const auto raw = read_accessor(index_of(prim["indices"], n_acc, "accessor"), 1, &ni);
      idx.resize(ni);
      for (std::size_t i = 0; i < ni; ++i) {
        // Indices must be unsigned integers below the vertex count (a float or signed accessor can
        // hold anything, NaN included).
        if (!(raw[i] >= 0.0) || raw[i] >= static_cast<double>(nv) || raw[i] != std::floor(raw[i]))
          fail("index " + std::to_string(raw[i]) + " at position " + std::to_string(i) + " out of range (" +
               std::to_string(nv) + " vertices)");
        idx[i] = static_cast<std::uint32_t>(raw[i]);
      }
    } else {
      idx.resize(nv);
      for (std::size_t i = 0; i < nv; ++i) idx[i] = static_cast<std::uint32_t>(i);
    }
    // Strips alternate orientation; fans share the first vertex.
    if (mode == 4) {
      idx.resize(idx.size() / 3 * 3);
      p.indices = std::move(idx);
    } else {
      for (std::size_t k = 2; k < idx.size(); ++k) {
        if (mode == 5) {
          const bool odd = k % 2 == 1;
          p.indices.insert(p.indices.end(), {idx[odd ? k - 1 : k - 2], idx[odd ? k - 2 : k - 1], idx[k]});
        } else {
          p.indices.insert(p.indices.end(), {idx[0], idx[k - 1], idx[k]});
        }
      }
    }
  }

  void read_draco(const json& ext, Primitive& p) const {
    if (!ext.is_object()) fail("KHR_draco_mesh_compression is not an object");
    const std::string_view bytes = view_bytes(
        index_of(member(ext, "bufferView"), array_or_empty(doc_, "bufferViews").size(), "bufferView"),
        nullptr);
    const std::unique_ptr<draco::Mesh> dm = decode_draco_mesh(bytes, name_);
    const json& attrs = member(ext, "attributes");
    auto attribute = [&](const char* key, int comps) -> const draco::PointAttribute* {
      if (!attrs.contains(key)) return nullptr;
      if (!attrs[key].is_number_unsigned())
        fail(std::string("Draco attribute id for ") + key + " is not an integer");
      const draco::PointAttribute* a =
          dm->GetAttributeByUniqueId(static_cast<std::uint32_t>(attrs[key].get<std::uint64_t>()));
      if (!a || a->num_components() < comps)
        fail(std::string("Draco primitive lacks its ") + key + " attribute");
      return a;
    };
    const draco::PointAttribute* pos = attribute("POSITION", 3);
    if (!pos) fail("Draco primitive has no POSITION");
    const draco::PointAttribute *nor = attribute("NORMAL", 3), *tex = attribute("TEXCOORD_0", 2),
                                *col = attribute("COLOR_0", 3);
    const std::size_t np = dm->num_points();
    auto value = [&](const draco::PointAttribute* a, std::size_t point, int comps, float* out) {
      const draco::AttributeValueIndex v =
          a->mapped_index(draco::PointIndex(static_cast<std::uint32_t>(point)));
      if (v.value() >= a->size() || !a->ConvertValue<float>(v, static_cast<std::int8_t>(comps), out))
        fail("Draco attribute value out of range");
    };
    for (std::size_t i = 0; i < np; ++i) {
      float v[4] = {0, 0, 0, 0};
      value(pos, i, 3, v);
      p.positions.emplace_back(v[0], v[1], v[2]);
      if (nor) value(nor, i, 3, v), p.normals.emplace_back(v[0], v[1], v[2]);
      if (tex) value(tex, i, 2, v), p.texcoords.emplace_back(v[0], 1.0f - v[1]);
      if (col) value(col, i, 3, v), p.colors.emplace_back(v[0], v[1], v[2]);
    }
    for (std::uint32_t f = 0; f < dm->num_faces(); ++f)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t point = dm->face(draco::FaceIndex(f))[k].value();
        if (point >= np) fail("Draco face refers to a missing point");
        p.indices.push_back(point);
      }
  }

  static void transform(Primitive& p, const Eigen::Matrix4d& world) {
    if (world.isIdentity()) return;
    const Eigen::Matrix3d linear = world.topLeftCorner<3, 3>();
    const Eigen::Vector3d shift = world.topRightCorner<3, 1>();
    for (Vec3& x : p.positions) x = linear * x + shift;
    const Eigen::Matrix3f normal_matrix = linear.inverse().transpose().cast<float>();
    for (Vec3f& n : p.normals) {
      n = normal_matrix * n;
      if (n.norm() > 0) n.normalize();
    }
  }

  // One mesh: attributes kept only if every primitive has them; positions welded.
  Mesh merge() const {
    bool all_n = !prims_.empty(), all_t = all_n, all_c = all_n;
    std::size_t total = 0;
    for (const Primitive& p : prims_) {
      all_n = all_n && !p.normals.empty();
      all_t = all_t && !p.texcoords.empty();
      all_c = all_c && !p.colors.empty();
      total += p.positions.size();
    }
    if (total == 0) fail("no triangle primitives with vertices");
    if (total > UINT32_MAX / 2) fail("too many vertices");
    std::vector<Vec3> points;
    points.reserve(total);
    Mesh mesh;
    std::vector<Tri> corner_faces;  // triangles over the unwelded glTF vertices
    std::vector<Vec3f> per_vertex_colors;
    for (const Primitive& p : prims_) {
      const auto base = static_cast<std::uint32_t>(points.size());
      points.insert(points.end(), p.positions.begin(), p.positions.end());
      if (all_n) mesh.normals.insert(mesh.normals.end(), p.normals.begin(), p.normals.end());
      if (all_t) mesh.texcoords.insert(mesh.texcoords.end(), p.texcoords.begin(), p.texcoords.end());
      if (all_c) per_vertex_colors.insert(per_vertex_colors.end(), p.colors.begin(), p.colors.end());
      for (std::size_t i = 0; i + 2 < p.indices.size(); i += 3)
        corner_faces.push_back({base + p.indices[i], base + p.indices[i + 1], base + p.indices[i + 2]});
    }
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!points[i].allFinite()) fail("vertex " + std::to_string(i) + " is not finite (NaN or Inf)");
    const std::vector<std::uint32_t> weld = weld_exact(points, mesh.positions);
    mesh.faces.resize(corner_faces.size());
    for (std::size_t f = 0; f < corner_faces.size(); ++f)
      for (int k = 0; k < 3; ++k) mesh.faces[f][k] = weld[corner_faces[f][k]];
    if (all_n) mesh.normal_faces = corner_faces;
    if (all_t) mesh.texcoord_faces = corner_faces;
    if (all_c) {
      mesh.colors.assign(mesh.positions.size(), Vec3f::Zero());
      for (std::size_t i = 0; i < points.size(); ++i) mesh.colors[weld[i]] = per_vertex_colors[i];
    }
    return mesh;
  }

  const json& doc_;
  std::vector<std::string> buffers_;
  const std::string& name_;
  std::vector<Primitive> prims_;
};

std::uint32_t le32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

json parse_json(std::string_view text, const std::string& name) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    std::string what = e.what();
    for (char& c : what)
      if (c == '\n' || c == '\r') c = ' ';
    throw MeshIoError(name + ": glTF JSON: " + what);
  }
}

std::string decode_base64(std::string_view s, const std::string& name) {
  std::string out;
  out.reserve(s.size() / 4 * 3);
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : s) {
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+' || c == '-')
      v = 62;
    else if (c == '/' || c == '_')
      v = 63;
    else if (c == '=')
      break;
    else
      throw MeshIoError(name + ": glTF: invalid base64 in a data URI");
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((acc >> bits) & 0xff));
    }
  }
  return out;
}

// The bytes of every buffer: the GLB BIN chunk, a data URI, or a file next to the .gltf.
std::vector<std::string> load_buffers(const json& doc, std::string_view bin, bool has_bin,
                                      const std::filesystem::path& folder, const std::string& name) {
  std::vector<std::string> out;
  if (!doc.is_object() || !doc.contains("buffers")) return out;
  if (!doc["buffers"].is_array()) throw MeshIoError(name + ": glTF: 'buffers' is not an array");
  for (const json& b : doc["buffers"]) {
    if (!b.is_object()) throw MeshIoError(name + ": glTF: buffer is not an object");
    std::string bytes;
    if (!b.contains("uri")) {
      if (!has_bin) throw MeshIoError(name + ": glTF: buffer without uri and no GLB BIN chunk");
      bytes = std::string(bin);
    } else {
      if (!b["uri"].is_string()) throw MeshIoError(name + ": glTF: buffer uri is not a string");
      const std::string uri = b["uri"].get<std::string>();
      if (uri.rfind("data:", 0) == 0) {
        const std::size_t comma = uri.find(";base64,");
        if (comma == std::string::npos) throw MeshIoError(name + ": glTF: data URI is not base64");
        bytes = decode_base64(std::string_view(uri).substr(comma + 8), name);
      } else {
        if (folder.empty())
          throw MeshIoError(name + ": glTF: external buffer '" + uri + "' in an in-memory GLB");
        bytes = read_file_bytes((folder / uri).string());
      }
    }
    const std::uint64_t declared = b.contains("byteLength") && b["byteLength"].is_number_unsigned()
                                       ? b["byteLength"].get<std::uint64_t>()
                                       : bytes.size();
    if (declared > bytes.size())
      throw MeshIoError(name + ": glTF: buffer declares " + std::to_string(declared) + " bytes but has " +
                        std::to_string(bytes.size()));
    bytes.resize(declared);
    out.push_back(std::move(bytes));
  }
  return out;
}

}  // namespace

Mesh read_glb(std::string_view bytes, const std::string& name, CleanReport&) {
  if (bytes.size() < 20 || std::memcmp(bytes.data(), "glTF", 4) != 0)
    throw MeshIoError(name + ": byte 0: expected the 'glTF' magic of a binary glTF file");
  if (le32(bytes.data() + 4) != 2) throw MeshIoError(name + ": byte 4: only GLB version 2 is supported");
  const std::uint64_t total = le32(bytes.data() + 8);
  if (total > bytes.size())
    throw MeshIoError(name + ": byte 8: GLB length " + std::to_string(total) + " exceeds the file's " +
                      std::to_string(bytes.size()) + " bytes");
  std::string_view json_text, bin;
  bool has_bin = false, has_json = false;
  for (std::size_t at = 12; at + 8 <= total;) {
    const std::uint64_t len = le32(bytes.data() + at);
    const std::uint32_t type = le32(bytes.data() + at + 4);
    if (len > total - at - 8)
      throw MeshIoError(name + ": byte " + std::to_string(at) + ": GLB chunk runs past the end of the file");
    const std::string_view chunk = bytes.substr(at + 8, len);
    if (type == 0x4E4F534Au && !has_json)
      json_text = chunk, has_json = true;  // "JSON"
    else if (type == 0x004E4942u && !has_bin)
      bin = chunk, has_bin = true;  // "BIN\0"
    at += 8 + ((len + 3) & ~std::uint64_t(3));
  }
  if (!has_json) throw MeshIoError(name + ": byte 12: GLB has no JSON chunk");
  const json doc = parse_json(json_text, name);
  GltfParser parser(doc, load_buffers(doc, bin, has_bin, {}, name), name);
  return parser.parse();
}

Mesh read_gltf_file(const std::string& path, CleanReport&) {
  const std::string text = read_file_bytes(path);
  const json doc = parse_json(text, path);
  std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) folder = ".";
  GltfParser parser(doc, load_buffers(doc, {}, false, folder, path), path);
  return parser.parse();
}

}  // namespace jt
