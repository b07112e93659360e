// Writers of small glTF 2.0 test assets (Khronos glTF 2.0 specification: accessors 3.6, buffers and
// bufferViews 3.6.1, GLB 4.4, skins 3.7.3, morph targets 3.7.2.2, animations 3.11; KHR_texture_transform
// extension specification). The aim is files the Khronos glTF validator reports 0 errors on: every
// accessor fits its bufferView, POSITION (and morph-target POSITION) accessors carry exact min/max,
// normals and quaternions are unit length, skin weights sum to 1, and each vertex attribute has its
// own bufferView so none needs a byteStride.
#include "support/gltf_test_assets.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <tuple>

#include "core/crc32.h"
#include "core/file_bytes.h"
#include "support/meshopt_test_assets.h"
#include "support/png_writer.h"

namespace jt::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedByte = 5121;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// One glTF document and its single binary buffer, filled as the asset is described.
class Builder {
 public:
  Builder() { doc_["asset"] = {{"version", "2.0"}, {"generator", "jodtune test assets"}}; }
  json& doc() { return doc_; }

  // Appends `n` bytes as a new bufferView; `target` 0 leaves it out (images, animation and skin data
  // are not GPU vertex or index buffers).
  int view(const void* data, std::size_t n, int target) {
    while (bin_.size() % 4)
      bin_ += '\0';  // accessors need offsets that are multiples of their component size
    json v = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", n}};
    if (target) v["target"] = target;
    bin_.append(static_cast<const char*>(data), n);
    return push("bufferViews", std::move(v));
  }

  // A float accessor of `components`-wide elements. With `bounds`, min and max are the float values
  // themselves, so they equal what a validator computes from the data exactly.
  int floats(const std::vector<float>& v, int components, const char* type, int target, bool bounds) {
    const std::size_t count = v.size() / static_cast<std::size_t>(components);
    json a = {{"bufferView", view(v.data(), v.size() * sizeof(float), target)},
              {"componentType", kFloat},
              {"count", count},
              {"type", type}};
    if (bounds) {
      json lo = json::array(), hi = json::array();
      for (int c = 0; c < components; ++c) {
        float mn = std::numeric_limits<float>::infinity(), mx = -mn;
        for (std::size_t i = 0; i < count; ++i) {
          mn = std::min(mn, v[i * components + c]);
          mx = std::max(mx, v[i * components + c]);
        }
        lo.push_back(static_cast<double>(mn));
        hi.push_back(static_cast<double>(mx));
      }
      a["min"] = lo;
      a["max"] = hi;
    }
    return push("accessors", std::move(a));
  }

  int indices(const std::vector<std::uint16_t>& v) {
    return push("accessors", {{"bufferView", view(v.data(), v.size() * 2, kElementArrayBuffer)},
                              {"componentType", kUnsignedShort},
                              {"count", v.size()},
                              {"type", "SCALAR"}});
  }

  int joints(const std::vector<std::uint8_t>& v) {
    return push("accessors", {{"bufferView", view(v.data(), v.size(), kArrayBuffer)},
                              {"componentType", kUnsignedByte},
                              {"count", v.size() / 4},
                              {"type", "VEC4"}});
  }

  int push(const char* key, json value) {
    json& array = doc_[key];
    if (array.is_null()) array = json::array();
    array.push_back(std::move(value));
    return static_cast<int>(array.size() - 1);
  }

  // The buffer padded to 4 bytes: what a GLB BIN chunk holds and buffers[0].byteLength says.
  const std::string& finished_bin() {
    while (bin_.size() % 4) bin_ += '\0';
    return bin_;
  }

 private:
  json doc_;
  std::string bin_;
};

void put_le32(std::string& s, std::uint32_t v) {
  for (int shift = 0; shift < 32; shift += 8) s += static_cast<char>((v >> shift) & 0xFF);
}

// GLB (glTF 2.0 section 4.4): 12-byte header, JSON chunk padded with spaces, BIN chunk padded
// with zeros; the buffer without a uri is the BIN chunk.
GltfAsset write_glb(Builder& b, const fs::path& path) {
  const std::string& bin = b.finished_bin();
  b.doc()["buffers"] = json::array({{{"byteLength", bin.size()}}});
  std::string text = b.doc().dump();
  while (text.size() % 4) text += ' ';
  std::string out = "glTF";
  put_le32(out, 2);
  put_le32(out, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  put_le32(out, static_cast<std::uint32_t>(text.size()));
  out += "JSON";
  out += text;
  put_le32(out, static_cast<std::uint32_t>(bin.size()));
  out += std::string("BIN\0", 4);
  out += bin;
  fs::create_directories(path.parent_path());
  jt::write_file_atomically(path.string(), out);
  return {path, {path}};
}

struct GridData {
  std::vector<float> positions, normals, texcoords;
  std::vector<std::uint16_t> indices;
};

// A grid of nx x ny cells of size `cell`, see the header for its layout.
GridData make_grid(int nx, int ny, float cell) {
  if (nx < 1 || ny < 1 || (nx + 1) * (ny + 1) > 65535)
    throw std::invalid_argument("grid size must be at least 1 and fit uint16 indices");
  GridData g;
  const float width = nx * cell, height = ny * cell;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const float x = i * cell, y = j * cell;
      g.positions.insert(g.positions.end(), {x, y, 0.0f});
      g.normals.insert(g.normals.end(), {0.0f, 0.0f, 1.0f});
      g.texcoords.insert(g.texcoords.end(), {x / width, 1.0f - y / height});
    }
  const auto at = [nx](int i, int j) { return static_cast<std::uint16_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      g.indices.insert(g.indices.end(),
                       {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
  return g;
}

// A primitive of `g` (POSITION, NORMAL, optionally TEXCOORD_0, indices).
json grid_primitive(Builder& b, const GridData& g, bool texcoords) {
  json attributes = {{"POSITION", b.floats(g.positions, 3, "VEC3", kArrayBuffer, true)},
                     {"NORMAL", b.floats(g.normals, 3, "VEC3", kArrayBuffer, false)}};
  if (texcoords) attributes["TEXCOORD_0"] = b.floats(g.texcoords, 2, "VEC2", kArrayBuffer, false);
  return {{"attributes", attributes}, {"indices", b.indices(g.indices)}, {"mode", 4}};
}

enum class ImageStorage { kBufferView, kUri, kDataUri };

// The checker texture and a material sampling it; returns the material's baseColorTexture object
// so callers can add extensions to it.
json& add_checker_material(Builder& b, ImageStorage storage, const std::string& uri,
                           const std::string& png = checker_png()) {
  json image = {{"name", "checker"}, {"mimeType", "image/png"}};
  if (storage == ImageStorage::kBufferView)
    image["bufferView"] = b.view(png.data(), png.size(), 0);
  else if (storage == ImageStorage::kUri)
    image["uri"] = uri;
  else
    image["uri"] = "data:image/png;base64," + base64(png);
  const int source = b.push("images", image);
  // Linear filtering with mipmaps and repeat wrapping: the defaults a renderer would pick anyway,
  // spelled out so sampler handling is exercised.
  const int sampler =
      b.push("samplers", {{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}});
  const int texture = b.push("textures", {{"sampler", sampler}, {"source", source}});
  const int material = b.push("materials", {{"name", "checker"},
                                            {"pbrMetallicRoughness",
                                             {{"baseColorTexture", {{"index", texture}, {"texCoord", 0}}},
                                              {"metallicFactor", 0.0},
                                              {"roughnessFactor", 1.0}}}});
  return b.doc()["materials"][material]["pbrMetallicRoughness"]["baseColorTexture"];
}

// textured_grid's document without its buffer: shared by the .glb, external and data-URI variants.
void describe_textured_grid(Builder& b, int n, ImageStorage storage, const std::string& image_uri,
                            const std::string& png = checker_png()) {
  if (n < 1 || n > 254) throw std::invalid_argument("textured_grid: n must be in [1, 254]");
  add_checker_material(b, storage, image_uri, png);
  const GridData g = make_grid(n, n, 1.0f / n);
  json primitive = grid_primitive(b, g, true);
  primitive["material"] = 0;
  b.push("meshes", {{"name", "grid"}, {"primitives", {primitive}}});
  b.push("nodes", {{"name", "grid"}, {"mesh", 0}});
  b.doc()["scenes"] = json::array({{{"name", "scene"}, {"nodes", {0}}}});
  b.doc()["scene"] = 0;
}

// Unit cube centred on the origin, four vertices per face so each face has its own normal.
GridData make_box() {
  GridData box;
  // For each face: normal, then two in-plane axes whose cross product is the normal, so the
  // corners below wind counter-clockwise seen from outside.
  const float faces[6][9] = {{1, 0, 0, 0, 1, 0, 0, 0, 1}, {-1, 0, 0, 0, 0, 1, 0, 1, 0},
                             {0, 1, 0, 0, 0, 1, 1, 0, 0}, {0, -1, 0, 1, 0, 0, 0, 0, 1},
                             {0, 0, 1, 1, 0, 0, 0, 1, 0}, {0, 0, -1, 0, 1, 0, 1, 0, 0}};
  const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (int f = 0; f < 6; ++f) {
    const float* n = faces[f];
    const float* u = faces[f] + 3;
    const float* v = faces[f] + 6;
    const auto base = static_cast<std::uint16_t>(box.positions.size() / 3);
    for (const auto& c : corners) {
      for (int k = 0; k < 3; ++k) box.positions.push_back(0.5f * (n[k] + c[0] * u[k] + c[1] * v[k]));
      box.normals.insert(box.normals.end(), n, n + 3);
    }
    box.indices.insert(box.indices.end(),
                       {base, static_cast<std::uint16_t>(base + 1), static_cast<std::uint16_t>(base + 2),
                        base, static_cast<std::uint16_t>(base + 2), static_cast<std::uint16_t>(base + 3)});
  }
  return box;
}

// A texture of `png` (sampler 0 when there is one, made on first use): returns the texture index.
int add_texture(Builder& b, const std::string& png, const char* name) {
  const int source =
      b.push("images",
             {{"name", name}, {"mimeType", "image/png"}, {"bufferView", b.view(png.data(), png.size(), 0)}});
  if (!b.doc().contains("samplers"))
    b.push("samplers", {{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}});
  return b.push("textures", {{"sampler", 0}, {"source", source}});
}

json rough_dielectric(const char* name, const std::array<double, 4>& base) {
  return {{"name", name},
          {"pbrMetallicRoughness",
           {{"baseColorFactor", {base[0], base[1], base[2], base[3]}},
            {"metallicFactor", 0.0},
            {"roughnessFactor", 1.0}}}};
}

// The "front" grid of the material assets with `material`; `extra` adds attributes to it.
void add_front(Builder& b, const json& material, json extra = json::object()) {
  const int mat = b.push("materials", material);
  json primitive = grid_primitive(b, make_grid(4, 4, 0.25f), true);
  for (auto& [k, v] : extra.items()) primitive["attributes"][k] = v;
  primitive["material"] = mat;
  const int mesh = b.push("meshes", {{"name", "front"}, {"primitives", {primitive}}});
  b.push("nodes", {{"name", "front"}, {"mesh", mesh}});
}

// The "behind" box with `material`, at `translation`.
void add_behind(Builder& b, const json& material, const std::array<double, 3>& translation) {
  const int mat = b.push("materials", material);
  json box = grid_primitive(b, make_box(), false);
  box["material"] = mat;
  const int mesh = b.push("meshes", {{"name", "behind"}, {"primitives", {box}}});
  b.push("nodes", {{"name", "behind"},
                   {"mesh", mesh},
                   {"translation", {translation[0], translation[1], translation[2]}},
                   {"scale", {0.6, 0.6, 0.6}}});
}

GltfAsset finish_material_asset(Builder& b, const fs::path& path) {
  json roots = json::array();
  for (std::size_t n = 0; n < b.doc()["nodes"].size(); ++n) roots.push_back(n);
  b.doc()["scenes"] = json::array({{{"name", "scene"}, {"nodes", roots}}});
  b.doc()["scene"] = 0;
  return write_glb(b, path);
}

}  // namespace

std::string checker_png() { return encode_png(64, 64, 3, checkerboard_rgb(64, 64, 8, kCheckerA, kCheckerB)); }

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 0x3F] : '=';
  }
  return out;
}

GltfAsset textured_grid(const fs::path& dir, int n) {
  Builder b;
  describe_textured_grid(b, n, ImageStorage::kBufferView, "");
  return write_glb(b, dir / "textured_grid.glb");
}

GltfAsset textured_grid_with_png(const fs::path& dir, int n, const std::string& png) {
  Builder b;
  describe_textured_grid(b, n, ImageStorage::kBufferView, "", png);
  return write_glb(b, dir / "textured_grid.glb");
}

GltfAsset textured_quad(const fs::path& dir) {
  Builder b;
  describe_textured_grid(b, 1, ImageStorage::kBufferView, "");
  return write_glb(b, dir / "textured_quad.glb");
}

GltfAsset two_mesh_scene(const fs::path& dir) {
  Builder b;
  json& doc = b.doc();
  doc["asset"]["extras"] = {{"test_asset", "two_mesh_scene"}};
  doc["extensionsUsed"] = {"EXT_jodtune_test_unknown"};
  json tagged = {{"name", "tagged"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.6, 0.2, 1.0}}}}};
  tagged["extensions"]["EXT_jodtune_test_unknown"] = {
      {"note", "a vendor extension no reader knows; readers must keep or ignore it"}};
  b.push("materials", tagged);
  b.push("materials",
         {{"name", "plain"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.3, 0.3, 0.3, 1.0}}}}});

  json grid = grid_primitive(b, make_grid(4, 4, 0.25f), false);
  grid["material"] = 0;
  b.push("meshes", {{"name", "grid"}, {"primitives", {grid}}});
  json box = grid_primitive(b, make_box(), false);
  box["material"] = 1;
  b.push("meshes", {{"name", "box"}, {"primitives", {box}}});

  b.push("cameras",
         {{"name", "camera"},
          {"type", "perspective"},
          {"perspective", {{"yfov", 0.8}, {"aspectRatio", 1.5}, {"znear", 0.1}, {"zfar", 100.0}}}});
  const double half = 15.0 * M_PI / 180.0;  // half of the 30-degree turn
  b.push("nodes", {{"name", "root"},
                   {"children", {1, 2}},
                   {"translation", {1.0, 2.0, 3.0}},
                   {"rotation", {0.0, std::sin(half), 0.0, std::cos(half)}},
                   {"scale", {2.0, 2.0, 2.0}},
                   {"extras", {{"role", "root"}, {"index", 7}}}});
  b.push("nodes", {{"name", "grid_node"},
                   {"mesh", 0},
                   {"matrix", {0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, -1, 1}}});
  b.push("nodes", {{"name", "box_node"}, {"mesh", 1}, {"translation", {2.0, 0.0, 0.0}}});
  b.push("nodes", {{"name", "camera_node"}, {"camera", 0}, {"translation", {0.0, 0.0, 5.0}}});
  doc["scenes"] = json::array({{{"name", "scene"}, {"nodes", {0, 3}}}});
  doc["scene"] = 0;
  return write_glb(b, dir / "two_mesh_scene.glb");
}

GltfAsset skinned_strip(const fs::path& dir) {
  Builder b;
  const GridData g = make_grid(2, 8, 0.25f);
  // Weights: a vertex at height y lies between the joints at floor(y) and ceil(y); y is a multiple
  // of 0.25, so the weights are exact binary fractions and each row sums to exactly 1.
  std::vector<std::uint8_t> joints;
  std::vector<float> weights;
  for (std::size_t v = 0; v < g.positions.size() / 3; ++v) {
    const float y = g.positions[3 * v + 1];
    const int lower = std::min(static_cast<int>(std::floor(y)), 1);
    const float t = y - static_cast<float>(lower);  // in [0, 1]
    std::uint8_t slot_joint[4] = {0, 0, 0, 0};
    float slot_weight[4] = {0, 0, 0, 0};
    int used = 0;
    // Zero-weight slots keep joint 0: a validator warns about a non-zero joint with weight 0.
    if (1.0f - t > 0.0f) {
      slot_joint[used] = static_cast<std::uint8_t>(lower);
      slot_weight[used++] = 1.0f - t;
    }
    if (t > 0.0f) {
      slot_joint[used] = static_cast<std::uint8_t>(lower + 1);
      slot_weight[used++] = t;
    }
    joints.insert(joints.end(), slot_joint, slot_joint + 4);
    weights.insert(weights.end(), slot_weight, slot_weight + 4);
  }
  json primitive = grid_primitive(b, g, false);
  primitive["attributes"]["JOINTS_0"] = b.joints(joints);
  primitive["attributes"]["WEIGHTS_0"] = b.floats(weights, 4, "VEC4", kArrayBuffer, false);
  b.push("meshes", {{"name", "strip"}, {"primitives", {primitive}}});

  // Inverse bind matrices (column-major): joint k sits at (0, k, 0) in the bind pose.
  std::vector<float> ibm;
  for (int k = 0; k < 3; ++k)
    ibm.insert(ibm.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -static_cast<float>(k), 0, 1});
  const int ibm_accessor = b.floats(ibm, 16, "MAT4", 0, false);
  b.push("skins",
         {{"name", "skin"}, {"joints", {1, 2, 3}}, {"inverseBindMatrices", ibm_accessor}, {"skeleton", 1}});

  // The skinned mesh node is a root without its own transform: glTF ignores a skinned node's
  // transform, and validators warn when one is there.
  b.push("nodes", {{"name", "strip"}, {"mesh", 0}, {"skin", 0}});
  b.push("nodes", {{"name", "joint0"}, {"children", {2}}});
  b.push("nodes", {{"name", "joint1"}, {"translation", {0.0, 1.0, 0.0}}, {"children", {3}}});
  b.push("nodes", {{"name", "joint2"}, {"translation", {0.0, 1.0, 0.0}}});

  const std::vector<float> times = {0.0f, 0.5f, 1.0f};
  const float s = static_cast<float>(std::sin(M_PI / 8)), c = static_cast<float>(std::cos(M_PI / 8));
  const std::vector<float> rotations = {0, 0, 0, 1, 0, 0, s, c, 0, 0, 0, 1};
  // Animation inputs must declare min and max; they bound the clip's duration.
  const int input = b.floats(times, 1, "SCALAR", 0, true);
  const int output = b.floats(rotations, 4, "VEC4", 0, false);
  b.push("animations", {{"name", "bend"},
                        {"samplers", {{{"input", input}, {"output", output}, {"interpolation", "LINEAR"}}}},
                        {"channels", {{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}}}}});
  b.doc()["scenes"] = json::array({{{"name", "scene"}, {"nodes", {0, 1}}}});
  b.doc()["scene"] = 0;
  return write_glb(b, dir / "skinned_strip.glb");
}

GltfAsset morph_primitive(const fs::path& dir) {
  Builder b;
  const int n = 4;
  const GridData g = make_grid(n, n, 1.0f / n);
  std::vector<float> displacement;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool interior = i > 0 && i < n && j > 0 && j < n;
      displacement.insert(displacement.end(), {0.0f, 0.0f, interior ? 0.25f : 0.0f});
    }
  json primitive = grid_primitive(b, g, false);
  // Morph-target POSITION accessors need min/max like the base POSITION.
  primitive["targets"] = {{{"POSITION", b.floats(displacement, 3, "VEC3", kArrayBuffer, true)}}};
  b.push("meshes", {{"name", "morph_grid"},
                    {"primitives", {primitive}},
                    {"weights", {0.5}},
                    {"extras", {{"targetNames", {"bump"}}}}});
  b.push("nodes", {{"name", "morph_grid"}, {"mesh", 0}});
  b.doc()["scenes"] = json::array({{{"name", "scene"}, {"nodes", {0}}}});
  b.doc()["scene"] = 0;
  return write_glb(b, dir / "morph_primitive.glb");
}

GltfAsset texture_transform_material(const fs::path& dir) {
  Builder b;
  describe_textured_grid(b, 4, ImageStorage::kBufferView, "");
  json& info = b.doc()["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"];
  info["extensions"] = {
      {"KHR_texture_transform", {{"offset", {0.25, 0.5}}, {"rotation", 0.3}, {"scale", {2.0, 2.0}}}}};
  // Required: without the transform the texture would be sampled in the wrong place, so a reader
  // that does not know the extension must refuse the file rather than show it wrongly.
  b.doc()["extensionsUsed"] = {"KHR_texture_transform"};
  b.doc()["extensionsRequired"] = {"KHR_texture_transform"};
  return write_glb(b, dir / "texture_transform.glb");
}

GltfAsset grazing_checker(const fs::path& dir) {
  Builder b;
  describe_textured_grid(b, 4, ImageStorage::kBufferView, "");
  json& info = b.doc()["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"];
  info["extensions"] = {{"KHR_texture_transform", {{"scale", {16.0, 16.0}}}}};
  b.doc()["extensionsUsed"] = {"KHR_texture_transform"};
  b.doc()["extensionsRequired"] = {"KHR_texture_transform"};
  return write_glb(b, dir / "grazing_checker.glb");
}

GltfAsset emissive_material(const fs::path& dir) {
  Builder b;
  json glow = rough_dielectric("glow_textured", {0.2, 0.2, 0.2, 1});
  glow["emissiveFactor"] = {0.6, 0.5, 0.4};
  glow["emissiveTexture"] = {{"index", add_texture(b, checker_png(), "checker")}};
  glow["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", 1.5}};
  b.doc()["extensionsUsed"] = {"KHR_materials_emissive_strength"};
  add_front(b, glow);
  json white = rough_dielectric("glow_white", {0.5, 0.5, 0.5, 1});
  white["emissiveFactor"] = {1.0, 1.0, 1.0};
  add_behind(b, white, {1.1, 0.8, -0.6});
  return finish_material_asset(b, dir / "emissive.glb");
}

GltfAsset occlusion_material(const fs::path& dir) {
  Builder b;
  json occluded = rough_dielectric("occluded", {0.9, 0.9, 0.9, 1});
  occluded["occlusionTexture"] = {
      {"index", add_texture(b, checker_png(), "checker")}, {"texCoord", 1}, {"strength", 0.8}};
  occluded["occlusionTexture"]["extensions"]["KHR_texture_transform"] = {{"offset", {0.125, 0.0}},
                                                                         {"scale", {0.5, 0.5}}};
  b.doc()["extensionsUsed"] = {"KHR_texture_transform"};
  std::vector<float> uv1 = make_grid(4, 4, 0.25f).texcoords;
  for (float& t : uv1) t *= 2.0f;
  add_front(b, occluded, {{"TEXCOORD_1", b.floats(uv1, 2, "VEC2", kArrayBuffer, false)}});
  return finish_material_asset(b, dir / "occlusion.glb");
}

GltfAsset alpha_mask_material(const fs::path& dir) {
  Builder b;
  std::vector<std::uint8_t> rgb = checkerboard_rgb(64, 64, 8, kCheckerA, kCheckerB), rgba;
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    const bool b_square = rgb[i] == kCheckerB[0] && rgb[i + 1] == kCheckerB[1] && rgb[i + 2] == kCheckerB[2];
    rgba.insert(rgba.end(), {rgb[i], rgb[i + 1], rgb[i + 2], std::uint8_t(b_square ? 80 : 255)});
  }
  json cutout = rough_dielectric("cutout", {1, 1, 1, 0.9});
  cutout["pbrMetallicRoughness"]["baseColorTexture"] = {
      {"index", add_texture(b, encode_png(64, 64, 4, rgba), "holes")}};
  cutout["alphaMode"] = "MASK";
  cutout["alphaCutoff"] = 0.4;
  cutout["doubleSided"] = true;
  add_front(b, cutout);
  add_behind(b, rough_dielectric("behind", {0.8, 0.4, 0.1, 1}), {0.5, 0.5, -0.6});
  return finish_material_asset(b, dir / "alpha_mask.glb");
}

GltfAsset alpha_blend_material(const fs::path& dir) {
  Builder b;
  json glass = rough_dielectric("glass", {0.2, 0.6, 1, 0.5});
  glass["alphaMode"] = "BLEND";
  std::vector<float> colors;
  for (int v = 0; v < 25; ++v) colors.insert(colors.end(), {1.0f, 1.0f, 1.0f, 0.8f});
  add_front(b, glass, {{"COLOR_0", b.floats(colors, 4, "VEC4", kArrayBuffer, false)}});
  add_behind(b, rough_dielectric("behind", {0.8, 0.4, 0.1, 1}), {0.5, 0.5, -0.6});
  return finish_material_asset(b, dir / "alpha_blend.glb");
}

GltfAsset external_gltf(const fs::path& dir) {
  Builder b;
  describe_textured_grid(b, 4, ImageStorage::kUri, "texture.png");
  const std::string& bin = b.finished_bin();
  b.doc()["buffers"] = json::array({{{"uri", "asset.bin"}, {"byteLength", bin.size()}}});
  const fs::path gltf = dir / "asset.gltf", bin_path = dir / "asset.bin", png = dir / "texture.png";
  fs::create_directories(dir);
  jt::write_file_atomically(bin_path.string(), bin);
  jt::write_file_atomically(png.string(), checker_png());
  jt::write_file_atomically(gltf.string(), b.doc().dump(2));
  return {gltf, {gltf, bin_path, png}};
}

GltfAsset data_uri_gltf(const fs::path& dir) {
  Builder b;
  describe_textured_grid(b, 4, ImageStorage::kDataUri, "");
  const std::string& bin = b.finished_bin();
  b.doc()["buffers"] = json::array(
      {{{"uri", "data:application/octet-stream;base64," + base64(bin)}, {"byteLength", bin.size()}}});
  const fs::path gltf = dir / "data_uri.gltf";
  fs::create_directories(dir);
  jt::write_file_atomically(gltf.string(), b.doc().dump(2));
  return {gltf, {gltf}};
}

GltfAsset external_gltf_at(const fs::path& dir, const std::string& gltf, const std::string& bin,
                           const std::string& bin_uri, const std::string& png, const std::string& png_uri) {
  Builder b;
  describe_textured_grid(b, 4, ImageStorage::kUri, png_uri);
  const std::string& bytes = b.finished_bin();
  b.doc()["buffers"] = json::array({{{"uri", bin_uri}, {"byteLength", bytes.size()}}});
  const fs::path gltf_path = dir / gltf, bin_path = dir / bin, png_path = dir / png;
  for (const fs::path& p : {gltf_path, bin_path, png_path}) fs::create_directories(p.parent_path());
  jt::write_file_atomically(bin_path.string(), bytes);
  jt::write_file_atomically(png_path.string(), checker_png());
  jt::write_file_atomically(gltf_path.string(), b.doc().dump(2));
  return {gltf_path, {gltf_path, bin_path, png_path}};
}

GltfAsset structural_metadata_grid(const fs::path& dir) {
  Builder b;
  b.push("meshes", {{"name", "grid"}, {"primitives", {grid_primitive(b, make_grid(4, 4, 0.25f), false)}}});
  const GridData tile = make_grid(1, 1, 1.0f);
  json featured = grid_primitive(b, tile, false);
  featured["attributes"]["_FEATURE_ID_0"] = b.floats({0, 0, 1, 1}, 1, "SCALAR", kArrayBuffer, false);
  featured["extensions"]["EXT_mesh_features"] = {
      {"featureIds", json::array({{{"featureCount", 2}, {"attribute", 0}, {"propertyTable", 0}}})}};
  b.push("meshes", {{"name", "tiles"}, {"primitives", {featured}}});
  const int values = b.view(kMetadataHeights, sizeof kMetadataHeights, 0);
  b.doc()["extensions"]["EXT_structural_metadata"] = {
      {"schema",
       {{"id", "tiles"},
        {"classes",
         {{"tile", {{"properties", {{"height", {{"type", "SCALAR"}, {"componentType", "FLOAT32"}}}}}}}}}}},
      {"propertyTables",
       json::array({{{"class", "tile"}, {"count", 2}, {"properties", {{"height", {{"values", values}}}}}}})}};
  b.doc()["extensionsUsed"] = {"EXT_structural_metadata", "EXT_mesh_features"};
  b.push("nodes", {{"name", "grid"}, {"mesh", 0}});
  b.push("nodes", {{"name", "tiles"}, {"mesh", 1}, {"translation", {2, 0, 0}}});
  b.doc()["scenes"] = json::array({{{"nodes", {0, 1}}}});
  b.doc()["scene"] = 0;
  return write_glb(b, dir / "structural_metadata.glb");
}

GltfAsset unknown_extension_refs(const fs::path& dir) {
  Builder b;
  b.push("meshes", {{"name", "grid"}, {"primitives", {grid_primitive(b, make_grid(4, 4, 0.25f), false)}}});
  const int accessor = b.floats(
      std::vector<float>(std::begin(kUnknownRefValues), std::end(kUnknownRefValues)), 3, "VEC3", 0, false);
  const int view = b.doc()["accessors"][accessor]["bufferView"].get<int>();
  b.doc()["extensions"]["EXT_jodtune_test_refs"] = {{"accessor", accessor}, {"bufferView", view}};
  b.doc()["extensionsUsed"] = {"EXT_jodtune_test_refs"};
  b.push("nodes", {{"name", "grid"}, {"mesh", 0}});
  b.doc()["scenes"] = json::array({{{"nodes", {0}}}});
  b.doc()["scene"] = 0;
  return write_glb(b, dir / "unknown_extension_refs.glb");
}

// A GLB of JSON text and a BIN chunk, as write_glb lays it out.
std::string glb_of_text(std::string text, std::string bin) {
  while (bin.size() % 4) bin += '\0';
  while (text.size() % 4) text += ' ';
  std::string out = "glTF";
  put_le32(out, 2);
  put_le32(out, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  put_le32(out, static_cast<std::uint32_t>(text.size()));
  out += "JSON" + text;
  put_le32(out, static_cast<std::uint32_t>(bin.size()));
  out += std::string("BIN\0", 4) + bin;
  return out;
}

namespace {

// The same of `doc`, whose buffers entry becomes the BIN chunk (declaring `declared` bytes, or the
// chunk's own size).
std::string glb_of(json doc, std::string bin, std::size_t declared = 0) {
  while (bin.size() % 4) bin += '\0';
  doc["buffers"] = json::array({{{"byteLength", declared ? declared : bin.size()}}});
  return glb_of_text(doc.dump(), bin);
}

// A PNG whose IHDR claims width x height RGB pixels, with one small IDAT: a decompression bomb's
// header without the bomb.
std::string png_claiming(std::uint32_t width, std::uint32_t height) {
  auto be32 = [](std::string& s, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((v >> shift) & 0xFF);
  };
  auto chunk = [&](std::string& png, const char* type, const std::string& data) {
    be32(png, static_cast<std::uint32_t>(data.size()));
    const std::string body = std::string(type, 4) + data;
    png += body;
    be32(png, jt::crc32(body));
  };
  std::string png = "\x89PNG\r\n\x1a\n", ihdr;
  be32(ihdr, width);
  be32(ihdr, height);
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB, deflate, no filter, no interlace
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", std::string("\x78\x9c\x63\x00\x00\x00\x01\x00\x01", 9));
  chunk(png, "IEND", "");
  return png;
}

struct GridParts {
  json doc;
  std::string bin;
};

// textured_grid(4) with the image in a bufferView: image 0 -> view 0, accessors 0-3 (POSITION,
// NORMAL, TEXCOORD_0, indices) -> views 1-4.
GridParts grid_parts() {
  Builder b;
  describe_textured_grid(b, 4, ImageStorage::kBufferView, "");
  return {b.doc(), b.finished_bin()};
}

// The same with the buffer as a data URI and the image at `image_uri`, as .gltf text.
std::string gltf_text_with_image(const std::string& image_uri) {
  Builder b;
  describe_textured_grid(b, 4, ImageStorage::kUri, image_uri);
  const std::string& bin = b.finished_bin();
  b.doc()["buffers"] = json::array(
      {{{"uri", "data:application/octet-stream;base64," + base64(bin)}, {"byteLength", bin.size()}}});
  return b.doc().dump();
}

std::string nested(const std::string& open, const std::string& close, std::size_t depth,
                   const std::string& inner) {
  std::string out;
  out.reserve(depth * (open.size() + close.size()) + inner.size());
  for (std::size_t i = 0; i < depth; ++i) out += open;
  out += inner;
  for (std::size_t i = 0; i < depth; ++i) out += close;
  return out;
}

}  // namespace

namespace {

// A tube of radius 0.25 around the y axis, y in [0, 2], `rings` x `segments` quads, outward normals;
// the seam column is doubled as exporters do. Skinned like skinned_strip: a vertex at height y is
// weighted between joints floor(y) and ceil(y).
struct SkinnedTubeData {
  GridData g;
  std::vector<std::uint8_t> joints;
  std::vector<float> weights;
};

SkinnedTubeData make_skinned_tube(int rings, int segments) {
  SkinnedTubeData t;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segments; ++j) {
      const double phi = 2 * M_PI * j / segments, y = 2.0 * i / rings;
      const float c = float(std::cos(phi)), s = float(std::sin(phi));
      t.g.positions.insert(t.g.positions.end(), {0.25f * c, float(y), 0.25f * s});
      t.g.normals.insert(t.g.normals.end(), {c, 0.0f, s});
      const int lower = std::min(static_cast<int>(std::floor(y)), 1);
      const float w = float(y - lower);
      t.joints.insert(t.joints.end(), {std::uint8_t(lower), std::uint8_t(w > 0 ? lower + 1 : 0), 0, 0});
      t.weights.insert(t.weights.end(), {1.0f - w, w, 0.0f, 0.0f});
    }
  const auto at = [segments](int i, int j) { return static_cast<std::uint16_t>(i * (segments + 1) + j); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j)  // counter-clockwise seen from outside
      t.g.indices.insert(t.g.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                             at(i + 1, j + 1), at(i, j + 1)});
  return t;
}

}  // namespace

std::vector<HostileFile> hostile_files(const fs::path& dir) {
  fs::create_directories(dir);
  std::vector<HostileFile> out;
  auto add = [&](const std::string& name, const std::string& ext, const std::string& bytes,
                 std::vector<std::string> extra = {}) {
    const fs::path path = dir / (name + "." + ext);
    fs::create_directories(path.parent_path());
    jt::write_file_atomically(path.string(), bytes);
    out.push_back({name, path, std::move(extra)});
  };
  auto glb = [&](const std::string& name, const std::function<void(json&, std::string&)>& edit) {
    GridParts g = grid_parts();
    edit(g.doc, g.bin);
    add(name, "glb", glb_of(g.doc, g.bin));
  };
  const GridParts base = grid_parts();
  const std::string good = glb_of(base.doc, base.bin);

  // Containers that end early or lie about their lengths.
  add("empty", "glb", "");
  add("truncated-header", "glb", good.substr(0, 10));
  add("truncated-half", "glb", good.substr(0, good.size() / 2));
  add("truncated-last-byte", "glb", good.substr(0, good.size() - 1));
  std::string lying = good;
  lying[8] = lying[9] = lying[10] = '\xff';  // total length far past the file
  add("glb-length-lies", "glb", lying);
  lying = good;
  lying[12] = lying[13] = lying[14] = '\xff';  // JSON chunk length
  lying[15] = '\x7f';
  add("chunk-length-lies", "glb", lying);
  add("buffer-length-lies", "glb", glb_of(base.doc, base.bin, base.bin.size() * 1000));
  glb("view-past-buffer", [](json& doc, std::string&) { doc["bufferViews"][1]["byteOffset"] = 1ull << 40; });
  glb("view-length-lies", [](json& doc, std::string&) { doc["bufferViews"][1]["byteLength"] = 1ull << 33; });

  // Counts no buffer can back.
  glb("accessor-count-huge",
      [](json& doc, std::string&) { doc["accessors"][0]["count"] = 1000000000000ull; });
  glb("index-count-huge", [](json& doc, std::string&) { doc["accessors"][3]["count"] = 1ull << 31; });
  glb("accessor-offset-huge",
      [](json& doc, std::string&) { doc["accessors"][1]["byteOffset"] = 1ull << 62; });
  glb("stride-huge", [](json& doc, std::string&) { doc["bufferViews"][1]["byteStride"] = 1 << 30; });

  // References to nothing.
  glb("attribute-to-nothing",
      [](json& doc, std::string&) { doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 99; });
  glb("indices-to-nothing",
      [](json& doc, std::string&) { doc["meshes"][0]["primitives"][0]["indices"] = -1; });
  glb("material-to-nothing",
      [](json& doc, std::string&) { doc["meshes"][0]["primitives"][0]["material"] = 7; });
  glb("texture-to-nothing", [](json& doc, std::string&) { doc["textures"][0]["source"] = 42; });
  glb("image-view-to-nothing", [](json& doc, std::string&) { doc["images"][0]["bufferView"] = 1000; });
  glb("accessor-view-to-nothing", [](json& doc, std::string&) { doc["accessors"][0]["bufferView"] = 55; });
  glb("view-buffer-to-nothing", [](json& doc, std::string&) { doc["bufferViews"][1]["buffer"] = 3; });
  glb("node-mesh-to-nothing", [](json& doc, std::string&) { doc["nodes"][0]["mesh"] = 9; });
  glb("scene-node-to-nothing", [](json& doc, std::string&) { doc["scenes"][0]["nodes"] = {5}; });
  glb("default-scene-to-nothing", [](json& doc, std::string&) { doc["scene"] = 3; });
  glb("skin-joint-to-nothing", [](json& doc, std::string&) {
    doc["skins"] = json::array({{{"joints", {99}}}});
    doc["nodes"][0]["skin"] = 0;
  });

  // Node graphs that are not forests.
  glb("node-own-child", [](json& doc, std::string&) { doc["nodes"][0]["children"] = {0}; });
  glb("node-cycle", [](json& doc, std::string&) {
    doc["nodes"][0]["children"] = {1};
    doc["nodes"].push_back({{"name", "back"}, {"children", {0}}});
  });
  glb("node-two-parents", [](json& doc, std::string&) {
    doc["nodes"].push_back({{"children", {0}}});
    doc["nodes"].push_back({{"children", {0}}});
    doc["scenes"][0]["nodes"] = {1, 2};
  });

  // Vertex indices past the vertices (25 of them).
  glb("index-out-of-range", [](json& doc, std::string& bin) {
    const std::size_t offset = doc["bufferViews"][4].value("byteOffset", std::size_t(0));
    bin[offset] = '\x60';  // 60000 = 0xea60, little-endian
    bin[offset + 1] = '\xea';
  });

  // Nesting deeper than any parser's stack (extras may hold any JSON).
  for (const auto& [name, open, close] :
       {std::tuple<std::string, std::string, std::string>{"deep-arrays", "[", "]"},
        std::tuple<std::string, std::string, std::string>{"deep-objects", "{\"a\":", "}"}}) {
    json doc = base.doc;
    doc["asset"]["extras"] = "@DEEP@";
    doc["buffers"] = json::array({{{"byteLength", base.bin.size()}}});
    std::string json_text = doc.dump();
    json_text.replace(json_text.find("\"@DEEP@\""), 8, nested(open, close, 100000, "0"));
    add(name, "glb", glb_of_text(json_text, base.bin));
    add(name + "-text", "gltf", json_text);
  }

  // Image headers claiming 10^10 pixels.
  glb("image-bomb-png", [](json& doc, std::string& bin) {
    const std::string png = png_claiming(100000, 100000);
    while (bin.size() % 4) bin += '\0';
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", png.size()}});
    bin += png;
    doc["images"][0]["bufferView"] = doc["bufferViews"].size() - 1;
  });
  add("image-bomb-png-external", "gltf", gltf_text_with_image("bomb.png"));
  jt::write_file_atomically((dir / "bomb.png").string(), png_claiming(100000, 100000));

  // URIs that are not paths inside the asset's folder.
  add("uri-absolute", "gltf", gltf_text_with_image("/etc/hostname"));
  add("uri-percent-absolute", "gltf", gltf_text_with_image("%2Fetc%2Fhostname"));
  add("uri-file-scheme", "gltf", gltf_text_with_image("file:///etc/hostname"));
  add("uri-http", "gltf", gltf_text_with_image("http://example.com/texture.png"));
  add("uri-windows-drive", "gltf", gltf_text_with_image("C:\\textures\\wood.png"));
  add("uri-escapes-folder", "gltf", gltf_text_with_image("../../../../../../../../etc/hostname"),
      {"--confine-uris"});
  add("uri-percent-escapes-folder", "gltf", gltf_text_with_image("%2E%2E/%2E%2E/%2E%2E/%2E%2E/etc/hostname"),
      {"--confine-uris"});
  add("uri-bad-escape", "gltf", gltf_text_with_image("tex%zz.png"));
  add("uri-escaped-nul", "gltf", gltf_text_with_image("tex%00.png"));

  // Documents that are not glTF objects.
  add("top-level-array", "gltf", "[]");
  add("json-cut-short", "gltf", base.doc.dump().substr(0, 100));

  // EXT_meshopt_compression views that lie (support/meshopt_test_assets.h).
  add_meshopt_hostile_files(dir, out);
  return out;
}

GltfAsset skinned_tube_and_box(const fs::path& dir, double node_scale) {
  Builder b;
  const SkinnedTubeData t = make_skinned_tube(32, 24);
  json tube = grid_primitive(b, t.g, false);
  tube["attributes"]["JOINTS_0"] = b.joints(t.joints);
  tube["attributes"]["WEIGHTS_0"] = b.floats(t.weights, 4, "VEC4", kArrayBuffer, false);
  b.push("meshes", {{"name", "tube"}, {"primitives", {tube}}});
  b.push("meshes", {{"name", "box"}, {"primitives", {grid_primitive(b, make_box(), false)}}});
  std::vector<float> ibm;  // joint k at (0, k, 0) in the bind pose
  for (int k = 0; k < 3; ++k)
    ibm.insert(ibm.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -static_cast<float>(k), 0, 1});
  const int ibm_accessor = b.floats(ibm, 16, "MAT4", 0, false);
  b.push("skins",
         {{"name", "skin"}, {"joints", {2, 3, 4}}, {"inverseBindMatrices", ibm_accessor}, {"skeleton", 2}});
  const double half = 15.0 * M_PI / 180.0;  // half of the 30-degree bend
  b.push("nodes", {{"name", "scaled"}, {"scale", {node_scale, node_scale, node_scale}}, {"children", {1}}});
  b.push("nodes", {{"name", "tube"}, {"mesh", 0}, {"skin", 0}});
  b.push("nodes", {{"name", "joint0"}, {"children", {3}}});
  b.push("nodes", {{"name", "joint1"},
                   {"translation", {0.0, 1.0, 0.0}},
                   {"rotation", {0.0, 0.0, std::sin(half), std::cos(half)}},
                   {"children", {4}}});
  b.push("nodes", {{"name", "joint2"}, {"translation", {0.0, 1.0, 0.0}}});
  b.push("nodes", {{"name", "box"}, {"mesh", 1}, {"translation", {1.5, 0.5, 0.0}}});
  b.doc()["scenes"] = json::array({{{"name", "scene"}, {"nodes", {0, 2, 5}}}});
  b.doc()["scene"] = 0;
  return write_glb(b, dir / "skinned_tube_and_box.glb");
}

GltfAsset gpu_instanced_boxes(const fs::path& dir) {
  Builder b;
  b.push("meshes", {{"name", "box"}, {"primitives", {grid_primitive(b, make_box(), false)}}});
  const float r = float(std::sqrt(0.5));
  const std::vector<float> translation = {0, 0, 0, 2, 0, 0, 0, 3, 0};
  const std::vector<float> rotation = {0, 0, 0, 1, 0, r, 0, r, 0, 0, 0, 1};
  const std::vector<float> scale = {1, 1, 1, 1, 1, 1, 1, 1, 0.5f};
  json ext = {{"attributes",
               {{"TRANSLATION", b.floats(translation, 3, "VEC3", 0, false)},
                {"ROTATION", b.floats(rotation, 4, "VEC4", 0, false)},
                {"SCALE", b.floats(scale, 3, "VEC3", 0, false)}}}};
  b.push("nodes", {{"name", "boxes"},
                   {"mesh", 0},
                   {"translation", {0.0, 0.0, -1.0}},
                   {"extensions", {{"EXT_mesh_gpu_instancing", ext}}}});
  b.doc()["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
  b.doc()["scenes"] = json::array({{{"name", "scene"}, {"nodes", {0}}}});
  b.doc()["scene"] = 0;
  return write_glb(b, dir / "gpu_instanced_boxes.glb");
}

GltfAsset two_scenes(const fs::path& dir) {
  Builder b;
  b.push("meshes", {{"name", "grid"}, {"primitives", {grid_primitive(b, make_grid(4, 4, 0.25f), false)}}});
  b.push("meshes", {{"name", "box"}, {"primitives", {grid_primitive(b, make_box(), false)}}});
  b.push("nodes", {{"name", "grid"}, {"mesh", 0}});
  b.push("nodes", {{"name", "box"}, {"mesh", 1}, {"translation", {2.0, 0.0, 0.0}}});
  b.doc()["scenes"] = json::array({{{"name", "shown"}, {"nodes", {0}}}, {{"name", "other"}, {"nodes", {1}}}});
  b.doc()["scene"] = 0;
  return write_glb(b, dir / "two_scenes.glb");
}

GltfAsset material_variants(const fs::path& dir) {
  Builder b;
  describe_textured_grid(b, 4, ImageStorage::kBufferView, "");
  const std::string large = encode_png(512, 512, 3, checkerboard_rgb(512, 512, 64, kCheckerA, kCheckerB));
  const int image = b.push(
      "images",
      {{"name", "large"}, {"mimeType", "image/png"}, {"bufferView", b.view(large.data(), large.size(), 0)}});
  const int texture = b.push("textures", {{"sampler", 0}, {"source", image}});
  b.push("materials",
         {{"name", "large"},
          {"pbrMetallicRoughness",
           {{"baseColorTexture", {{"index", texture}}}, {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}}});
  b.doc()["meshes"][0]["primitives"][0]["extensions"]["KHR_materials_variants"] = {
      {"mappings", {{{"material", 1}, {"variants", {0}}}}}};
  b.doc()["extensions"]["KHR_materials_variants"] = {{"variants", {{{"name", "large"}}}}};
  b.doc()["extensionsUsed"] = {"KHR_materials_variants"};
  return write_glb(b, dir / "material_variants.glb");
}

}  // namespace jt::test
