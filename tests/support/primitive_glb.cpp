#include "support/primitive_glb.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/file_bytes.h"

namespace jt::test {

using nlohmann::json;

PrimitiveGeometry primitive_of(const jt::Mesh& mesh) {
  PrimitiveGeometry g;
  VertexAttribute pos;
  pos.semantic = "POSITION";
  pos.components = 3;
  for (const Vec3& p : mesh.positions)
    pos.values.insert(pos.values.end(), {float(p.x()), float(p.y()), float(p.z())});
  g.attributes.push_back(std::move(pos));
  for (const Tri& t : mesh.faces) g.indices.insert(g.indices.end(), t.begin(), t.end());
  return g;
}

std::string glb_container(const json& doc, const std::string& bin) {
  std::string text = doc.dump();
  while (text.size() % 4) text.push_back(' ');
  std::string b = bin;
  while (b.size() % 4) b.push_back('\0');
  std::string out = "glTF";
  auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  u32(2);
  u32(static_cast<std::uint32_t>(12 + 8 + text.size() + (b.empty() ? 0 : 8 + b.size())));
  u32(static_cast<std::uint32_t>(text.size()));
  out += "JSON" + text;
  if (!b.empty()) {
    u32(static_cast<std::uint32_t>(b.size()));
    out += std::string("BIN\0", 4) + b;
  }
  return out;
}

void write_pieces_glb(const std::filesystem::path& path, const std::vector<GlbPiece>& pieces) {
  std::string bin;
  json accessors = json::array(), views = json::array(), meshes = json::array(), nodes = json::array();
  json roots = json::array();
  auto add_view = [&](const void* data, std::size_t bytes, int target) {
    while (bin.size() % 4) bin.push_back('\0');
    views.push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}, {"target", target}});
    bin.append(static_cast<const char*>(data), bytes);
    return views.size() - 1;
  };
  static const char* const kTypes[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
  for (const GlbPiece& piece : pieces) {
    json attributes = json::object();
    for (const VertexAttribute& a : piece.geometry.attributes) {
      json acc = {{"bufferView", add_view(a.values.data(), a.values.size() * sizeof(float), 34962)},
                  {"componentType", 5126},
                  {"count", a.count()},
                  {"type", kTypes[a.components]}};
      if (a.semantic == "POSITION") {
        std::vector<float> lo(3, std::numeric_limits<float>::max()),
            hi(3, std::numeric_limits<float>::lowest());
        for (std::size_t i = 0; i < a.count(); ++i)
          for (int k = 0; k < 3; ++k)
            lo[k] = std::min(lo[k], a.at(i)[k]), hi[k] = std::max(hi[k], a.at(i)[k]);
        acc["min"] = lo;
        acc["max"] = hi;
      }
      accessors.push_back(acc);
      attributes[a.semantic] = accessors.size() - 1;
    }
    const std::vector<std::uint32_t>& idx = piece.geometry.indices;
    accessors.push_back({{"bufferView", add_view(idx.data(), idx.size() * 4, 34963)},
                         {"componentType", 5125},
                         {"count", idx.size()},
                         {"type", "SCALAR"}});
    meshes.push_back({{"primitives", {{{"attributes", attributes}, {"indices", accessors.size() - 1}}}}});
    json node = {{"mesh", meshes.size() - 1}};
    if (piece.translation != std::array<double, 3>{0, 0, 0}) node["translation"] = piece.translation;
    nodes.push_back(node);
    roots.push_back(nodes.size() - 1);
  }
  while (bin.size() % 4) bin.push_back('\0');
  const json doc = {{"asset", {{"version", "2.0"}, {"generator", "jodtune tests"}}},
                    {"scene", 0},
                    {"scenes", {{{"nodes", roots}}}},
                    {"nodes", nodes},
                    {"meshes", meshes},
                    {"accessors", accessors},
                    {"bufferViews", views},
                    {"buffers", {{{"byteLength", bin.size()}}}}};
  const std::string out = glb_container(doc, bin);
  std::filesystem::create_directories(path.parent_path());
  jt::write_file_atomically(path.string(), out);
}

}  // namespace jt::test
