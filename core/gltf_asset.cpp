// Reading a whole glTF 2.0 asset (glTF 2.0 specification; KHR_draco_mesh_compression for compressed
// primitives, EXT_meshopt_compression for compressed buffer views, decoded as the buffers load). The document
// is checked as a whole first (views, accessors, node graph, skins, images), then every triangle primitive
// that can be written back without loss is decoded.
#include "core/gltf_asset.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/draco_convert.h"
#include "core/draco_primitive.h"
#include "core/file_bytes.h"
#include "core/gltf_accessors.h"
#include "core/gltf_document.h"
#include "core/gltf_skin.h"
#include "core/image_info.h"
#include "core/mesh_io.h"
#include "core/meshopt_views.h"

namespace jt {

using nlohmann::json;

namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// Why an attribute's accessor cannot be carried as the glTF 2.0 specification (§3.7.2.1) and
// KHR_mesh_quantization allow that semantic (empty when it can). Integers wider than 16 bits are
// refused for every semantic: the attribute values travel as floats, exact only up to 2^24.
std::string attribute_shape_problem(const std::string& semantic, int components, int type, bool normalized) {
  const bool is_float = type == 5126,
             small_int = type == 5120 || type == 5121 || type == 5122 || type == 5123;
  const bool unsigned_int = type == 5121 || type == 5123;
  const std::string bad_type = semantic + " has a component type glTF does not allow for it";
  if (type == 5125) return semantic + " uses 32-bit integer components, which jodtune cannot carry exactly";
  if (semantic == "POSITION") return components == 3 ? "" : semantic + " is not VEC3";
  if (semantic == "NORMAL" || semantic == "TANGENT") {
    if (components != (semantic == "NORMAL" ? 3 : 4)) return semantic + " has the wrong number of components";
    return is_float || (small_int && !unsigned_int && normalized) ? "" : bad_type;
  }
  if (starts_with(semantic, "TEXCOORD_")) return components == 2 ? "" : semantic + " is not VEC2";
  if (starts_with(semantic, "COLOR_")) {
    if (components != 3 && components != 4) return semantic + " is not VEC3 or VEC4";
    return is_float || (unsigned_int && normalized) ? "" : bad_type;
  }
  if (starts_with(semantic, "JOINTS_")) {
    if (components != 4) return semantic + " is not VEC4";
    return unsigned_int && !normalized ? "" : semantic + " is not unsigned 8- or 16-bit integers";
  }
  if (starts_with(semantic, "WEIGHTS_")) return components == 4 ? "" : semantic + " is not VEC4";
  return components >= 1 && components <= 4 ? "" : semantic + " is not a vector of 1 to 4 components";
}

// Extensions on a primitive that jodtune knows to leave geometry alone (or decodes itself).
bool known_primitive_extension(const std::string& name) {
  return name == "KHR_draco_mesh_compression" || name == "KHR_materials_variants";
}

class AssetReader {
 public:
  AssetReader(GltfAsset& asset, const UriPolicy& uris)
      : a_(asset), d_{asset.doc, asset.buffers, asset.name}, uris_(uris) {}

  void read(std::string_view bin, bool has_bin) {
    if (!a_.doc.is_object()) d_.fail("top level is not a JSON object");
    check_version_and_extensions();
    load_buffers(bin, has_bin);
    d_.check_views_and_accessors();
    load_images();
    check_textures();
    check_nodes();
    read_nodes();
    a_.animations = read_animations(d_, a_.nodes.size());
    check_skins();
    collect_instances();
    read_primitives();
    check_joint_ranges();
  }

 private:
  void check_version_and_extensions() {
    const json& doc = a_.doc;
    if (!doc.contains("asset") || !doc["asset"].is_object() || !doc["asset"].contains("version") ||
        !doc["asset"]["version"].is_string() ||
        !starts_with(doc["asset"]["version"].get<std::string>(), "2."))
      d_.fail("asset.version must be \"2.x\"");
    for (const char* key : {"extensionsUsed", "extensionsRequired"})
      for (const json& e : d_.array(key))
        if (!e.is_string()) d_.fail(std::string(key) + " holds a value that is not a string");
    for (const json& e : d_.array("extensionsRequired")) {
      const std::string ext = e.get<std::string>();
      if (!is_supported_required_extension(ext)) d_.fail("required extension " + ext + " is not supported");
    }
  }

  void load_buffers(std::string_view bin, bool has_bin) {
    const json& buffers = d_.array("buffers");
    for (std::size_t b = 0; b < buffers.size(); ++b) {
      const std::string what = "buffer " + std::to_string(b);
      if (!buffers[b].is_object()) d_.fail(what + " is not an object");
      if (!buffers[b].contains("byteLength")) d_.fail(what + " has no byteLength");
      const std::uint64_t declared = d_.uint_or(buffers[b], "byteLength", 0, what);
      std::string bytes;
      if (!buffers[b].contains("uri") && !(b == 0 && has_bin)) {
        // EXT_meshopt_compression's fallback: a buffer with no data that compressed views decode
        // into; decode_meshopt_views sizes it and refuses any other view in it.
        if (!uses_meshopt()) d_.fail(what + " has no uri and there is no GLB BIN chunk for it");
        dataless_.push_back(1);
        a_.buffers.emplace_back();
        continue;
      }
      dataless_.push_back(0);
      if (!buffers[b].contains("uri")) {
        bytes = std::string(bin);
      } else {
        if (!buffers[b]["uri"].is_string()) d_.fail(what + ": uri is not a string");
        bytes = resolve(buffers[b]["uri"].get<std::string>(), what).bytes;
      }
      // The BIN chunk may be padded by up to 3 bytes; anything shorter than declared is truncated.
      if (declared > bytes.size())
        d_.fail(what + " declares " + std::to_string(declared) + " bytes but has only " +
                std::to_string(bytes.size()) + " (truncated?)");
      bytes.resize(declared);
      a_.buffers.push_back(std::move(bytes));
    }
    gltf::decode_meshopt_views(a_.doc, a_.buffers, dataless_, a_.name);
  }

  bool uses_meshopt() const {
    for (const json& e : d_.array("extensionsUsed"))
      if (e == "EXT_meshopt_compression") return true;
    return false;
  }

  gltf::ResolvedUri resolve(const std::string& uri, const std::string& what) {
    gltf::ResolvedUri r =
        gltf::resolve_uri(uri, a_.folder, a_.name, what, uris_, a_.warnings, &a_.input_bytes);
    if (!r.relative.empty()) a_.external_files.push_back(a_.folder / r.relative);
    return r;
  }

  void load_images() {
    const json& images = d_.array("images");
    const std::size_t n_views = d_.array("bufferViews").size();
    for (std::size_t i = 0; i < images.size(); ++i) {
      const std::string what = "image " + std::to_string(i);
      const json& img = images[i];
      if (!img.is_object()) d_.fail(what + " is not an object");
      AssetImage out;
      std::string declared;
      if (img.contains("mimeType")) {
        if (!img["mimeType"].is_string()) d_.fail(what + ": mimeType is not a string");
        declared = img["mimeType"].get<std::string>();
      }
      if (img.contains("bufferView")) {
        out.bytes = std::string(d_.view_bytes(d_.index(img, "bufferView", n_views, what)));
        if (declared.empty()) d_.fail(what + " is stored in a bufferView but has no mimeType");
      } else if (img.contains("uri") && img["uri"].is_string()) {
        const std::string uri = img["uri"].get<std::string>();
        out.external = !starts_with(uri, "data:");
        gltf::ResolvedUri resolved = resolve(uri, what);
        out.bytes = std::move(resolved.bytes);
        out.relative_path = std::move(resolved.relative);
        if (!out.external && declared.empty()) {
          const std::size_t semi = uri.find_first_of(";,");
          declared = uri.substr(5, semi == std::string::npos ? 0 : semi - 5);
        }
      } else {
        d_.fail(what + " has neither a bufferView nor a uri");
      }
      const ImageInfo info = read_image_info(out.bytes, declared, a_.name + ": " + what);
      if (info.width > kMaxImageSide || info.height > kMaxImageSide)
        d_.fail(what + " claims " + std::to_string(info.width) + " x " + std::to_string(info.height) +
                " pixels; sides beyond " + std::to_string(kMaxImageSide) + " are refused");
      out.mime = info.mime;
      out.width = info.width;
      out.height = info.height;
      a_.images.push_back(std::move(out));
    }
  }

  // Textures name images and samplers that exist (also through the image-format extensions), and
  // every material's texture reference (any "...Texture" object, extensions included) names a texture.
  void check_textures() {
    const json& textures = d_.array("textures");
    const std::size_t n_images = d_.array("images").size(), n_samplers = d_.array("samplers").size();
    for (std::size_t t = 0; t < textures.size(); ++t) {
      const std::string what = "texture " + std::to_string(t);
      if (!textures[t].is_object()) d_.fail(what + " is not an object");
      if (textures[t].contains("source")) d_.index(textures[t], "source", n_images, what);
      if (textures[t].contains("sampler")) d_.index(textures[t], "sampler", n_samplers, what);
      if (textures[t].contains("extensions") && textures[t]["extensions"].is_object())
        for (const auto& [ext, value] : textures[t]["extensions"].items())
          if (value.is_object() && value.contains("source"))
            d_.index(value, "source", n_images, what + " " + ext);
    }
    const json& materials = d_.array("materials");
    for (std::size_t m = 0; m < materials.size(); ++m)
      check_texture_references(materials[m], "material " + std::to_string(m), textures.size(), 0);
  }
  void check_texture_references(const json& j, const std::string& what, std::size_t n_textures,
                                int depth) const {
    if (!j.is_object() || depth > 8) return;  // texture infos sit a few levels down
    for (const auto& [key, value] : j.items()) {
      if (key.size() > 7 && key.compare(key.size() - 7, 7, "Texture") == 0 && value.is_object() &&
          value.contains("index"))
        d_.index(value, "index", n_textures, what + " " + key);
      else
        check_texture_references(value, what, n_textures, depth + 1);
    }
  }

  // Nodes form a forest: every index valid, no node with two parents, no cycle.
  void check_nodes() {
    const json& nodes = d_.array("nodes");
    parent_.assign(nodes.size(), kNone);
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      const std::string what = "node " + std::to_string(n);
      if (!nodes[n].is_object()) d_.fail(what + " is not an object");
      if (nodes[n].contains("mesh")) d_.index(nodes[n], "mesh", d_.array("meshes").size(), what);
      if (nodes[n].contains("skin")) d_.index(nodes[n], "skin", d_.array("skins").size(), what);
      if (nodes[n].contains("camera")) d_.index(nodes[n], "camera", d_.array("cameras").size(), what);
      if (!nodes[n].contains("children")) continue;
      if (!nodes[n]["children"].is_array()) d_.fail(what + ": children is not an array");
      for (const json& c : nodes[n]["children"]) {
        if (!c.is_number_unsigned() || c.get<std::uint64_t>() >= nodes.size())
          d_.fail(what + ": child " + c.dump() + " is not one of the " + std::to_string(nodes.size()) +
                  " nodes");
        const std::size_t child = c.get<std::size_t>();
        if (child == n) d_.fail(what + " is its own child (the node graph has a cycle)");
        if (parent_[child] != kNone)
          d_.fail("node " + std::to_string(child) + " has two parents (nodes " +
                  std::to_string(parent_[child]) + " and " + std::to_string(n) +
                  "); glTF nodes must form trees");
        parent_[child] = n;
      }
    }
    // With one parent each, a cycle is a chain of parents that never reaches a root.
    std::vector<char> state(nodes.size(), 0);  // 0 unknown, 1 on the current walk, 2 reaches a root
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      std::vector<std::size_t> walk;
      std::size_t at = n;
      while (at != kNone && state[at] == 0) {
        state[at] = 1;
        walk.push_back(at);
        at = parent_[at];
      }
      if (at != kNone && state[at] == 1)
        d_.fail("the node graph has a cycle through node " + std::to_string(at));
      for (std::size_t w : walk) state[w] = 2;
    }
  }

  void check_skins() {
    const json& skins = d_.array("skins");
    const std::size_t n_nodes = d_.array("nodes").size(), n_acc = d_.array("accessors").size();
    for (std::size_t s = 0; s < skins.size(); ++s) {
      const std::string what = "skin " + std::to_string(s);
      if (!skins[s].is_object() || !skins[s].contains("joints") || !skins[s]["joints"].is_array() ||
          skins[s]["joints"].empty())
        d_.fail(what + " has no joints");
      std::vector<char> seen(n_nodes, 0);
      for (const json& j : skins[s]["joints"]) {
        if (!j.is_number_unsigned() || j.get<std::uint64_t>() >= n_nodes)
          d_.fail(what + ": joint " + j.dump() + " is not a node (there are " + std::to_string(n_nodes) +
                  ")");
        if (seen[j.get<std::size_t>()]++) d_.fail(what + " names node " + j.dump() + " as a joint twice");
      }
      if (skins[s].contains("skeleton")) d_.index(skins[s], "skeleton", n_nodes, what);
      if (skins[s].contains("inverseBindMatrices")) {
        const std::size_t a = d_.index(skins[s], "inverseBindMatrices", n_acc, what);
        const json& acc = a_.doc["accessors"][a];
        if (acc["type"] != "MAT4" || acc["componentType"] != 5126)
          d_.fail(what + ": inverseBindMatrices accessor " + std::to_string(a) + " is not MAT4 float");
        if (acc["count"].get<std::size_t>() < skins[s]["joints"].size())
          d_.fail(what + ": inverseBindMatrices has fewer matrices than the skin has joints");
      }
      AssetSkin skin;
      for (const json& j : skins[s]["joints"]) skin.joints.push_back(j.get<std::size_t>());
      skin.inverse_bind.assign(skin.joints.size(), Eigen::Matrix4d::Identity());
      if (skins[s].contains("inverseBindMatrices")) {
        const std::vector<float> m =
            d_.read_floats(skins[s]["inverseBindMatrices"].get<std::size_t>(), what + " inverseBindMatrices");
        for (std::size_t j = 0; j < skin.joints.size(); ++j)
          for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) skin.inverse_bind[j](r, c) = m[16 * j + 4 * c + r];  // column-major
      }
      a_.skins.push_back(std::move(skin));
    }
  }

  Eigen::Matrix4d local_matrix(std::size_t n) const {
    const json& node = a_.doc["nodes"][n];
    const std::string what = "node " + std::to_string(n);
    auto numbers = [&](const char* key, std::size_t count) {
      const json& arr = node[key];
      if (!arr.is_array() || arr.size() != count)
        d_.fail(what + ": " + key + " must have " + std::to_string(count) + " numbers");
      std::vector<double> v(count);
      for (std::size_t i = 0; i < count; ++i) {
        if (!arr[i].is_number() || !std::isfinite(arr[i].get<double>()))
          d_.fail(what + ": " + key + " is not numeric");
        v[i] = arr[i].get<double>();
      }
      return v;
    };
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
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
      const Eigen::Quaterniond q(v[3], v[0], v[1], v[2]);
      if (q.norm() == 0.0) d_.fail(what + ": rotation is a zero quaternion");
      t.rotate(q.normalized());
    }
    if (node.contains("scale")) {
      const auto v = numbers("scale", 3);
      t.scale(Eigen::Vector3d(v[0], v[1], v[2]));
    }
    return t.matrix();
  }

  // Every node's local transform as stored and its world transform at rest, parents first.
  void read_nodes() {
    const json& nodes = d_.array("nodes");
    a_.nodes.resize(nodes.size());
    std::vector<Eigen::Matrix4d> locals(nodes.size());
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (parent_[n] != kNone) a_.nodes[n].parent = parent_[n];
      a_.nodes[n].local = locals[n] = local_matrix(n);
    }
    const std::vector<Eigen::Matrix4d> worlds = node_world_transforms(a_, locals);
    for (std::size_t n = 0; n < nodes.size(); ++n) a_.nodes[n].world = worlds[n];
  }

  // EXT_mesh_gpu_instancing: the TRS of each instance a node draws (empty when it has none). Its
  // accessors are checked as vertex attributes are: shape, data behind them, one count for all.
  std::vector<Eigen::Matrix4d> gpu_instances(std::size_t n) const {
    const json& node = a_.doc["nodes"][n];
    if (!node.contains("extensions") || !node["extensions"].is_object() ||
        !node["extensions"].contains("EXT_mesh_gpu_instancing"))
      return {};
    const std::string what = "node " + std::to_string(n) + " EXT_mesh_gpu_instancing";
    const json& ext = node["extensions"]["EXT_mesh_gpu_instancing"];
    if (!ext.is_object() || !ext.contains("attributes") || !ext["attributes"].is_object())
      d_.fail(what + " has no attributes");
    const std::size_t n_acc = d_.array("accessors").size();
    std::vector<float> columns[3];  // translation, rotation, scale
    const char* names[3] = {"TRANSLATION", "ROTATION", "SCALE"};
    std::size_t count = 0;
    bool counted = false;
    for (const auto& [semantic, acc] : ext["attributes"].items()) {
      if (!acc.is_number_unsigned() || acc.get<std::uint64_t>() >= n_acc)
        d_.fail(what + ": attribute " + semantic + " names accessor " + acc.dump() +
                ", which is not defined");
      const std::size_t a = acc.get<std::size_t>();
      const std::size_t c = a_.doc["accessors"][a]["count"].get<std::size_t>();
      if (counted && c != count)
        d_.fail(what + ": attribute " + semantic + " has " + std::to_string(c) + " values, another " +
                std::to_string(count));
      count = c;
      counted = true;
      for (int k = 0; k < 3; ++k) {
        if (semantic != names[k]) continue;
        const VertexAttribute shape = d_.shape(a, semantic);
        const int type = static_cast<int>(shape.component_type);
        const bool ok = k == 1 ? shape.components == 4 &&
                                     (type == 5126 || ((type == 5120 || type == 5122) && shape.normalized))
                               : shape.components == 3 && type == 5126;
        if (!ok)
          d_.fail(what + ": " + semantic + " must be " +
                  (k == 1 ? "VEC4 float or normalized byte/short" : "VEC3 float"));
        columns[k] = d_.read_attribute(a, semantic).values;
      }
    }
    if (!counted) d_.fail(what + " has no attributes");
    std::vector<Eigen::Matrix4d> out(count);
    for (std::size_t i = 0; i < count; ++i) {
      Eigen::Affine3d t = Eigen::Affine3d::Identity();
      if (!columns[0].empty())
        t.translate(Eigen::Vector3d(columns[0][3 * i], columns[0][3 * i + 1], columns[0][3 * i + 2]));
      if (!columns[1].empty()) {
        const float* q = &columns[1][4 * i];
        const Eigen::Quaterniond r(q[3], q[0], q[1], q[2]);
        if (r.norm() == 0.0) d_.fail(what + ": ROTATION " + std::to_string(i) + " is a zero quaternion");
        t.rotate(r.normalized());
      }
      if (!columns[2].empty())
        t.scale(Eigen::Vector3d(columns[2][3 * i], columns[2][3 * i + 1], columns[2][3 * i + 2]));
      out[i] = t.matrix();
    }
    return out;
  }

  // The mesh instances under root `r`, depth first in document order (iterative: a deep chain of
  // nodes cannot exhaust the stack).
  void visit(std::size_t r) {
    std::vector<std::size_t> stack = {r};
    while (!stack.empty()) {
      const std::size_t n = stack.back();
      stack.pop_back();
      const json& node = a_.doc["nodes"][n];
      if (node.contains("mesh")) {
        MeshInstance inst;
        inst.node = n;
        inst.mesh = node["mesh"].get<std::size_t>();
        inst.world = a_.nodes[n].world;
        if (node.contains("skin")) {
          inst.skin = node["skin"].get<std::size_t>();
          skin_of_mesh_.push_back({inst.mesh, *inst.skin});
        }
        const std::vector<Eigen::Matrix4d> gpu = gpu_instances(n);
        if (gpu.empty()) a_.instances.push_back(inst);
        for (std::size_t i = 0; i < gpu.size(); ++i) {
          MeshInstance copy = inst;
          copy.gpu_instance = i;
          copy.instance = gpu[i];
          copy.world = inst.world * gpu[i];
          a_.instances.push_back(copy);
        }
      }
      if (node.contains("children"))
        for (auto c = node["children"].rbegin(); c != node["children"].rend(); ++c)
          stack.push_back(c->get<std::size_t>());
    }
  }

  void collect_instances() {
    const json& scenes = d_.array("scenes");
    const json& nodes = d_.array("nodes");
    if (!scenes.empty()) {
      std::size_t s = 0;
      if (a_.doc.contains("scene")) s = d_.index(a_.doc, "scene", scenes.size(), "the document");
      if (!scenes[s].is_object()) d_.fail("scene " + std::to_string(s) + " is not an object");
      if (scenes[s].contains("nodes")) {
        if (!scenes[s]["nodes"].is_array()) d_.fail("scene " + std::to_string(s) + ": nodes is not an array");
        for (const json& r : scenes[s]["nodes"]) {
          if (!r.is_number_unsigned() || r.get<std::uint64_t>() >= nodes.size())
            d_.fail("scene " + std::to_string(s) + ": node " + r.dump() + " is not defined");
          if (parent_[r.get<std::size_t>()] != kNone)
            d_.fail("scene " + std::to_string(s) + ": node " + r.dump() + " is not a root node");
          visit(r.get<std::size_t>());
        }
      }
    } else if (!nodes.empty()) {
      for (std::size_t n = 0; n < nodes.size(); ++n)
        if (parent_[n] == kNone) visit(n);
    } else {
      // A document of bare meshes: each drawn once where it stands.
      for (std::size_t m = 0; m < d_.array("meshes").size(); ++m) {
        MeshInstance inst;
        inst.node = kNone;
        inst.mesh = m;
        a_.instances.push_back(inst);
      }
    }
  }

  void read_primitives() {
    const json& meshes = d_.array("meshes");
    const std::size_t n_acc = d_.array("accessors").size(), n_mat = d_.array("materials").size();
    std::vector<char> drawn(meshes.size(), 0);
    for (const MeshInstance& inst : a_.instances) drawn[inst.mesh] = 1;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      const std::string mwhat = "mesh " + std::to_string(m);
      if (!meshes[m].is_object() || !meshes[m].contains("primitives") ||
          !meshes[m]["primitives"].is_array() || meshes[m]["primitives"].empty())
        d_.fail(mwhat + " has no primitives");
      const json& prims = meshes[m]["primitives"];
      for (std::size_t p = 0; p < prims.size(); ++p) {
        const std::string what = mwhat + " primitive " + std::to_string(p);
        const json& prim = prims[p];
        if (!prim.is_object()) d_.fail(what + " is not an object");
        AssetPrimitive out;
        out.mesh = m;
        out.primitive = p;
        out.mode = static_cast<int>(d_.uint_or(prim, "mode", 4, what));
        if (out.mode > 6)
          d_.fail(what + ": mode " + std::to_string(out.mode) + " is not a glTF primitive mode");
        if (prim.contains("material")) out.material = d_.index(prim, "material", n_mat, what);
        out.variant_materials = variant_materials(prim, n_mat, what);
        if (!prim.contains("attributes") || !prim["attributes"].is_object() ||
            !prim["attributes"].contains("POSITION"))
          d_.fail(what + " has no POSITION attribute");
        for (const auto& [semantic, acc] : prim["attributes"].items()) {
          (void)semantic;
          if (!acc.is_number_unsigned() || acc.get<std::uint64_t>() >= n_acc)
            d_.fail(what + ": attribute " + semantic + " names accessor " + acc.dump() +
                    ", which is not defined");
        }
        if (prim.contains("indices")) d_.index(prim, "indices", n_acc, what);
        if (prim.contains("targets")) {
          if (!prim["targets"].is_array()) d_.fail(what + ": targets is not an array");
          out.morph_targets = prim["targets"].size();
        }
        const json* draco = nullptr;
        std::string unknown_extension;
        if (prim.contains("extensions") && prim["extensions"].is_object())
          for (const auto& [ext, value] : prim["extensions"].items()) {
            if (ext == "KHR_draco_mesh_compression")
              draco = &value;
            else if (!known_primitive_extension(ext) && unknown_extension.empty())
              unknown_extension = ext;
          }
        out.draco = draco != nullptr;
        out.geometry_ranges = geometry_ranges(prim, draco);
        out.geometry_bytes = union_bytes(out.geometry_ranges);
        if (out.mode < 4)
          out.reason = out.mode == 0 ? "point primitive (mode 0)"
                                     : "line primitive (mode " + std::to_string(out.mode) + ")";
        else if (out.morph_targets)
          out.reason =
              "has " + std::to_string(out.morph_targets) + " morph target(s), which Draco cannot carry";
        else if (!unknown_extension.empty())
          out.reason =
              "carries the primitive extension " + unknown_extension + ", which jodtune does not know";
        else if (!drawn[m])
          // Only the default scene is judged (rendered or measured), so a mesh that only other
          // scenes draw is left exactly as read rather than changed unseen.
          out.reason = "not drawn by the default scene; copied as read";
        else
          out.reason = untunable_attribute(prim, draco != nullptr);
        if (out.reason.empty()) {
          out.geometry = draco ? read_draco(*draco, prim, what) : read_plain(prim, out.mode, what);
          if (out.geometry.num_triangles() == 0) out.reason = "has no triangles";
        }
        out.tuned = out.reason.empty();
        if (!out.tuned) out.geometry = {};
        a_.primitives.push_back(std::move(out));
      }
    }
  }

  // KHR_materials_variants: every material the primitive's variant mappings name.
  std::vector<std::size_t> variant_materials(const json& prim, std::size_t n_mat,
                                             const std::string& what) const {
    std::vector<std::size_t> out;
    if (!prim.contains("extensions") || !prim["extensions"].is_object() ||
        !prim["extensions"].contains("KHR_materials_variants"))
      return out;
    const json& ext = prim["extensions"]["KHR_materials_variants"];
    const std::string label = what + " KHR_materials_variants";
    if (!ext.is_object() || !ext.contains("mappings") || !ext["mappings"].is_array())
      d_.fail(label + " has no mappings array");
    for (const json& mapping : ext["mappings"]) {
      const std::size_t material = d_.index(mapping, "material", n_mat, label + " mapping");
      if (std::find(out.begin(), out.end(), material) == out.end()) out.push_back(material);
    }
    return out;
  }

  std::vector<std::array<std::size_t, 3>> geometry_ranges(const json& prim, const json* draco) const {
    std::vector<std::array<std::size_t, 3>> out;
    if (draco) {
      if (!draco->is_object()) d_.fail("KHR_draco_mesh_compression is not an object");
      const std::size_t v =
          d_.index(*draco, "bufferView", d_.array("bufferViews").size(), "KHR_draco_mesh_compression");
      out.push_back({v, 0, d_.view_bytes(v).size()});
      return out;
    }
    auto add = [&](std::size_t a) {
      const json& acc = a_.doc["accessors"][a];
      if (!acc.contains("bufferView")) return;
      // A compressed view is stored whole, as its stream, whichever of its bytes an accessor reads.
      const std::size_t view = acc["bufferView"].get<std::size_t>();
      if (gltf::is_meshopt_view(a_.doc["bufferViews"][view])) {
        out.push_back({view, 0, gltf::meshopt_stream(a_.doc["bufferViews"][view], a_.buffers).size()});
        return;
      }
      const std::size_t begin = acc.value("byteOffset", std::size_t(0));
      out.push_back({acc["bufferView"].get<std::size_t>(), begin, begin + d_.span_bytes(a)});
    };
    for (const auto& item : prim["attributes"].items()) add(item.value().get<std::size_t>());
    if (prim.contains("indices")) add(prim["indices"].get<std::size_t>());
    return out;
  }

  // Why a primitive's attributes cannot be carried (empty when they can). A Draco primitive's data
  // is its stream, so only the accessors' shapes count there.
  std::string untunable_attribute(const json& prim, bool draco) const {
    for (const auto& [semantic, acc] : prim["attributes"].items()) {
      const std::size_t a = acc.get<std::size_t>();
      const VertexAttribute s = d_.shape(a, semantic);
      const std::string shape =
          attribute_shape_problem(semantic, s.components, static_cast<int>(s.component_type), s.normalized);
      if (!shape.empty()) return "attribute " + shape;
      if (draco) continue;
      if (d_.is_sparse(a)) return "attribute " + semantic + " is a sparse accessor";
      if (!d_.has_data(a)) return "attribute " + semantic + " has no data (no bufferView)";
    }
    if (!draco && prim.contains("indices") && !d_.has_data(prim["indices"].get<std::size_t>()))
      return "its indices have no data";
    return "";
  }

  PrimitiveGeometry read_plain(const json& prim, int mode, const std::string& what) const {
    PrimitiveGeometry g;
    const std::size_t pos = prim["attributes"]["POSITION"].get<std::size_t>();
    g.attributes.push_back(d_.read_attribute(pos, "POSITION"));
    if (g.attributes[0].components != 3) d_.fail(what + ": POSITION is not VEC3");
    const std::size_t nv = g.num_vertices();
    for (const auto& [semantic, acc] : prim["attributes"].items()) {
      if (semantic == "POSITION") continue;
      g.attributes.push_back(d_.read_attribute(acc.get<std::size_t>(), semantic));
      if (g.attributes.back().count() != nv)
        d_.fail(what + ": attribute " + semantic + " has " + std::to_string(g.attributes.back().count()) +
                " values for " + std::to_string(nv) + " vertices");
    }
    std::vector<std::uint32_t> idx;
    if (prim.contains("indices")) {
      idx = d_.read_indices(prim["indices"].get<std::size_t>(), nv);
    } else {
      idx.resize(nv);
      for (std::size_t i = 0; i < nv; ++i) idx[i] = static_cast<std::uint32_t>(i);
    }
    g.indices = gltf::triangle_list(std::move(idx), mode);
    return g;
  }

  PrimitiveGeometry read_draco(const json& ext, const json& prim, const std::string& what) const {
    const std::string_view bytes = d_.view_bytes(
        d_.index(ext, "bufferView", d_.array("bufferViews").size(), what + " KHR_draco_mesh_compression"));
    if (!ext.contains("attributes") || !ext["attributes"].is_object())
      d_.fail(what + ": KHR_draco_mesh_compression has no attributes");
    DracoAttributeIds ids;
    std::vector<VertexAttribute> templates;
    for (const auto& [semantic, id] : ext["attributes"].items()) {
      if (!id.is_number_unsigned() || id.get<std::uint64_t>() > 0xffffffffu)
        d_.fail(what + ": Draco attribute id for " + semantic + " is not an integer");
      if (!prim["attributes"].contains(semantic))
        d_.fail(what + ": Draco attribute " + semantic + " has no accessor in the primitive's attributes");
      ids.emplace_back(semantic, static_cast<std::uint32_t>(id.get<std::uint64_t>()));
      templates.push_back(d_.shape(prim["attributes"][semantic].get<std::size_t>(), semantic));
    }
    // POSITION first, as PrimitiveGeometry promises.
    for (std::size_t i = 0; i < ids.size(); ++i)
      if (ids[i].first == "POSITION" && i != 0) {
        std::swap(ids[i], ids[0]);
        std::swap(templates[i], templates[0]);
      }
    if (ids.empty() || ids[0].first != "POSITION") d_.fail(what + ": the Draco stream has no POSITION");
    const std::unique_ptr<draco::Mesh> dm = decode_draco_mesh(bytes, a_.name);
    return primitive_from_draco(*dm, ids, templates, a_.name + ": " + what);
  }

  // A skinned mesh's primitives must carry JOINTS_n / WEIGHTS_n pairs whose values name joints of
  // every skin the mesh is drawn with.
  void check_joint_ranges() const {
    for (const auto& [mesh, skin] : skin_of_mesh_) {
      const std::size_t joints = a_.skins[skin].joints.size();
      for (const AssetPrimitive& p : a_.primitives) {
        if (p.mesh != mesh || !p.tuned) continue;
        const std::string what = "mesh " + std::to_string(mesh) + " primitive " + std::to_string(p.primitive);
        for (const VertexAttribute& attr : p.geometry.attributes) {
          if (!starts_with(attr.semantic, "JOINTS_")) continue;
          for (float v : attr.values)
            if (!(v >= 0.0f) || v >= float(joints))
              d_.fail(what + ": " + attr.semantic + " value " + std::to_string(int(v)) +
                      " is not a joint of skin " + std::to_string(skin) + " (" + std::to_string(joints) +
                      " joints)");
        }
        try {
          const VertexSkinning pairs(p.geometry, std::vector<Eigen::Matrix4d>(joints), what);
        } catch (const MeshIoError& e) {
          d_.fail(std::string(e.what()) + " (skin " + std::to_string(skin) + ")");
        }
      }
    }
  }

  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  GltfAsset& a_;
  gltf::Document d_;
  UriPolicy uris_;
  std::vector<std::size_t> parent_;
  std::vector<char> dataless_;  // per buffer: EXT_meshopt_compression's fallback, no data of its own
  std::vector<std::pair<std::size_t, std::size_t>> skin_of_mesh_;
};

GltfAsset read(GltfAsset asset, std::string_view json_text, std::string_view bin, bool has_bin,
               const UriPolicy& uris = {}) {
  asset.doc = gltf::parse_json_text(json_text, asset.name);
  AssetReader reader(asset, uris);
  reader.read(bin, has_bin);
  return asset;
}

}  // namespace

bool is_supported_required_extension(const std::string& ext) {
  static const char* const kExact[] = {"KHR_draco_mesh_compression", "EXT_meshopt_compression",
                                       "KHR_mesh_quantization",      "KHR_texture_transform",
                                       "KHR_texture_basisu",         "EXT_texture_webp",
                                       "EXT_texture_avif",           "KHR_lights_punctual",
                                       "EXT_mesh_gpu_instancing",    "KHR_materials_variants"};
  for (const char* k : kExact)
    if (ext == k) return true;
  return starts_with(ext, "KHR_materials_");
}

const AssetPrimitive* GltfAsset::find(std::size_t mesh, std::size_t primitive) const {
  for (const AssetPrimitive& p : primitives)
    if (p.mesh == mesh && p.primitive == primitive) return &p;
  return nullptr;
}

std::size_t union_bytes(std::vector<std::array<std::size_t, 3>> ranges) {
  std::sort(ranges.begin(), ranges.end());
  std::size_t total = 0;
  for (std::size_t i = 0; i < ranges.size();) {
    std::size_t view = ranges[i][0], begin = ranges[i][1], end = ranges[i][2];
    for (++i; i < ranges.size() && ranges[i][0] == view && ranges[i][1] <= end; ++i)
      end = std::max(end, ranges[i][2]);
    total += end - begin;
  }
  return total;
}

std::size_t GltfAsset::tuned_geometry_bytes() const {
  std::vector<std::array<std::size_t, 3>> all;
  for (const AssetPrimitive& p : primitives)
    if (p.tuned) all.insert(all.end(), p.geometry_ranges.begin(), p.geometry_ranges.end());
  return union_bytes(std::move(all));
}

std::size_t GltfAsset::image_bytes() const {
  std::size_t total = 0;
  for (const AssetImage& i : images) total += i.bytes.size();
  return total;
}

GltfAsset parse_gltf_asset(std::string_view bytes, const std::string& name) {
  GltfAsset asset;
  asset.name = name;
  asset.input_bytes = bytes.size();
  if (bytes.size() >= 4 && bytes.substr(0, 4) == "glTF") {
    asset.binary = true;
    const gltf::Container c = gltf::split_glb(bytes, name);
    return read(std::move(asset), c.json_text, c.bin, c.has_bin);
  }
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos || bytes[first] != '{')
    throw MeshIoError(name +
                      ": byte 0: expected the 'glTF' magic of a GLB or a JSON object ('{') of a .gltf");
  return read(std::move(asset), bytes, {}, false);
}

GltfAsset read_gltf_asset(const std::string& path, const UriPolicy& uris) {
  const std::string ext = lower_extension(path);
  if (ext != "glb" && ext != "gltf") throw MeshIoError(path + ": not a glTF asset (expected .glb or .gltf)");
  const std::string bytes = read_file_bytes(path);
  if (bytes.empty()) throw MeshIoError(path + ": file is empty");
  GltfAsset asset;
  asset.name = path;
  asset.input_bytes = bytes.size();
  if (ext == "glb") {
    asset.binary = true;
    const gltf::Container c = gltf::split_glb(bytes, path);
    return read(std::move(asset), c.json_text, c.bin, c.has_bin);
  }
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || bytes[first] != '{')
    throw MeshIoError(path + ": byte 0: expected a JSON object ('{') for a .gltf file");
  asset.folder = std::filesystem::path(path).parent_path();
  if (asset.folder.empty()) asset.folder = ".";
  return read(std::move(asset), bytes, {}, false, uris);
}

}  // namespace jt
