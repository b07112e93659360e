// Uncompressed GLB: the size a mesh costs with no codec at all, and a file any glTF viewer opens.
#include <algorithm>
#include <cstring>
#include <nlohmann/json.hpp>
#include <numeric>

#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "core/mesh_writers.h"

namespace jt {
namespace {

struct Split {
  std::vector<std::uint32_t> corner_position, corner_normal, corner_texcoord;  // per glTF vertex
  std::vector<std::uint32_t> indices;                                          // per corner
};

// glTF vertices carry every attribute, so each distinct (position, normal, texcoord) index
// combination among the corners becomes one vertex, numbered in order of first use.
Split split_at_seams(const Mesh& mesh) {
  const bool n = mesh.has_normals(), t = mesh.has_texcoords();
  const std::size_t corners = mesh.faces.size() * 3;
  Split s;
  s.indices.resize(corners);
  auto key = [&](std::size_t c) {
    const std::size_t f = c / 3, k = c % 3;
    return std::array<std::uint32_t, 3>{mesh.faces[f][k], n ? mesh.normal_faces[f][k] : 0u,
                                        t ? mesh.texcoord_faces[f][k] : 0u};
  };
  if (!n && !t) {
    s.corner_position.resize(mesh.positions.size());
    std::iota(s.corner_position.begin(), s.corner_position.end(), 0u);
    for (std::size_t c = 0; c < corners; ++c) s.indices[c] = mesh.faces[c / 3][c % 3];
    return s;
  }
  std::vector<std::uint32_t> order(corners);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const auto ka = key(a), kb = key(b);
    return ka < kb || (ka == kb && a < b);
  });
  // First corner (smallest index, thanks to the tie-break) of each group, then number by it.
  std::vector<std::uint32_t> rep(corners);
  for (std::size_t i = 0; i < corners;) {
    std::size_t j = i;
    while (j < corners && key(order[j]) == key(order[i])) ++j;
    for (std::size_t k = i; k < j; ++k) rep[order[k]] = order[i];
    i = j;
  }
  std::vector<std::uint32_t> id(corners, UINT32_MAX);
  for (std::size_t c = 0; c < corners; ++c) {
    std::uint32_t& v = id[rep[c]];
    if (v == UINT32_MAX) {
      v = static_cast<std::uint32_t>(s.corner_position.size());
      const auto k = key(c);
      s.corner_position.push_back(k[0]);
      if (n) s.corner_normal.push_back(k[1]);
      if (t) s.corner_texcoord.push_back(k[2]);
    }
    s.indices[c] = v;
  }
  return s;
}

void append(std::vector<std::uint8_t>& bin, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  bin.insert(bin.end(), p, p + bytes);
  while (bin.size() % 4) bin.push_back(0);
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}

}  // namespace

std::vector<std::uint8_t> uncompressed_glb_bytes(const Mesh& mesh) {
  if (mesh.faces.empty()) throw MeshIoError("GLB: mesh has no triangles");
  const Split s = split_at_seams(mesh);
  const std::size_t nv = s.corner_position.size();
  nlohmann::json accessors = nlohmann::json::array(), views = nlohmann::json::array(), attributes;
  std::vector<std::uint8_t> bin;

  auto add_view = [&](const void* data, std::size_t bytes, int target) {
    views.push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}, {"target", target}});
    append(bin, data, bytes);
    return views.size() - 1;
  };
  auto add_float_attribute = [&](const char* semantic, int comps, const std::vector<float>& data,
                                 bool bounds) {
    const std::size_t view = add_view(data.data(), data.size() * 4, 34962);
    nlohmann::json acc = {
        {"bufferView", view}, {"componentType", 5126}, {"count", nv}, {"type", comps == 2 ? "VEC2" : "VEC3"}};
    if (bounds) {  // glTF requires min/max on POSITION
      std::vector<float> lo(comps, std::numeric_limits<float>::max()),
          hi(comps, -std::numeric_limits<float>::max());
      for (std::size_t i = 0; i < nv; ++i)
        for (int k = 0; k < comps; ++k)
          lo[k] = std::min(lo[k], data[i * comps + k]), hi[k] = std::max(hi[k], data[i * comps + k]);
      acc["min"] = lo;
      acc["max"] = hi;
    }
    accessors.push_back(acc);
    attributes[semantic] = accessors.size() - 1;
  };

  std::vector<float> buf(nv * 3);
  for (std::size_t i = 0; i < nv; ++i)
    for (int k = 0; k < 3; ++k) buf[3 * i + k] = static_cast<float>(mesh.positions[s.corner_position[i]][k]);
  add_float_attribute("POSITION", 3, buf, true);
  if (mesh.has_normals()) {
    for (std::size_t i = 0; i < nv; ++i)
      for (int k = 0; k < 3; ++k) buf[3 * i + k] = mesh.normals[s.corner_normal[i]][k];
    add_float_attribute("NORMAL", 3, buf, false);
  }
  if (mesh.has_texcoords()) {
    std::vector<float> uv(nv * 2);
    // glTF puts the texture origin at the top left, OBJ/PLY at the bottom left.
    for (std::size_t i = 0; i < nv; ++i) {
      uv[2 * i] = mesh.texcoords[s.corner_texcoord[i]].x();
      uv[2 * i + 1] = 1.0f - mesh.texcoords[s.corner_texcoord[i]].y();
    }
    add_float_attribute("TEXCOORD_0", 2, uv, false);
  }
  if (mesh.has_colors()) {
    for (std::size_t i = 0; i < nv; ++i)
      for (int k = 0; k < 3; ++k) buf[3 * i + k] = mesh.colors[s.corner_position[i]][k];
    add_float_attribute("COLOR_0", 3, buf, false);
  }
  const std::size_t index_view = add_view(s.indices.data(), s.indices.size() * 4, 34963);
  accessors.push_back(
      {{"bufferView", index_view}, {"componentType", 5125}, {"count", s.indices.size()}, {"type", "SCALAR"}});
  const std::size_t index_accessor = accessors.size() - 1;

  const nlohmann::json gltf = {
      {"asset", {{"version", "2.0"}, {"generator", "jodtune"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes",
       {{{"primitives", {{{"attributes", attributes}, {"indices", index_accessor}, {"mode", 4}}}}}}},
      {"accessors", accessors},
      {"bufferViews", views},
      {"buffers", {{{"byteLength", bin.size()}}}}};
  std::string json = gltf.dump();
  while (json.size() % 4) json.push_back(' ');

  std::vector<std::uint8_t> out;
  const std::size_t total = 12 + 8 + json.size() + 8 + bin.size();
  if (total > UINT32_MAX) throw MeshIoError("GLB: mesh too large for a 4 GB GLB container");
  out.reserve(total);
  out.insert(out.end(), {'g', 'l', 'T', 'F'});
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(total));
  put_u32(out, static_cast<std::uint32_t>(json.size()));
  out.insert(out.end(), {'J', 'S', 'O', 'N'});
  out.insert(out.end(), json.begin(), json.end());
  put_u32(out, static_cast<std::uint32_t>(bin.size()));
  out.insert(out.end(), {'B', 'I', 'N', '\0'});
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

void save_glb(const Mesh& mesh, const std::string& path) {
  const std::vector<std::uint8_t> bytes = uncompressed_glb_bytes(mesh);
  write_file_atomically(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace jt
