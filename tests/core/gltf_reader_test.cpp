// glTF: text files with external and data-URI buffers, node transforms, strips, Draco-compressed
// primitives, and malformed documents.
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/mesh_io.h"
#include "core/mesh_writers.h"
#include "core/primitives.h"
#include "support/primitive_glb.h"
#include "support/test_support.h"

namespace {

using nlohmann::json;

// Three float positions and three uint16 indices (padded): one triangle.
std::string triangle_bin() {
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint16_t idx[4] = {0, 1, 2, 0};
  std::string bin(reinterpret_cast<const char*>(pos), sizeof pos);
  bin.append(reinterpret_cast<const char*>(idx), sizeof idx);
  return bin;
}

json triangle_doc(const std::string& uri, int mode = 4) {
  return {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"children", {1}}, {"translation", {10, 0, 0}}}, {{"mesh", 0}, {"scale", {2, 2, 2}}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}, {"mode", mode}}}}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
        {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
        {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}}}},
      {"buffers", {{{"uri", uri}, {"byteLength", 44}}}}};
}

std::string glb(const json& doc, const std::string& bin) { return jt::test::glb_container(doc, bin); }

TEST(GltfReader, ExternalBufferAndNodeTransforms) {
  jt::test::TempDir dir;
  dir.write("tri.bin", triangle_bin());
  const auto path = dir.write("tri.gltf", triangle_doc("tri.bin").dump());
  const auto m = jt::load_mesh(path.string());
  EXPECT_EQ(m.format, "gltf");
  ASSERT_EQ(m.mesh.num_faces(), 1u);
  EXPECT_EQ(m.mesh.positions[1], jt::Vec3(12, 0, 0));  // scaled by 2, then moved by 10
}

TEST(GltfReader, DataUriBuffer) {
  const std::string bin = triangle_bin();
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (std::size_t i = 0; i < bin.size(); i += 3) {
    std::uint32_t v = static_cast<std::uint8_t>(bin[i]) << 16;
    if (i + 1 < bin.size()) v |= static_cast<std::uint8_t>(bin[i + 1]) << 8;
    if (i + 2 < bin.size()) v |= static_cast<std::uint8_t>(bin[i + 2]);
    b64 += k[(v >> 18) & 63];
    b64 += k[(v >> 12) & 63];
    b64 += i + 1 < bin.size() ? k[(v >> 6) & 63] : '=';
    b64 += i + 2 < bin.size() ? k[v & 63] : '=';
  }
  jt::test::TempDir dir;
  const auto path = dir.write("d.gltf", triangle_doc("data:application/octet-stream;base64," + b64).dump());
  EXPECT_EQ(jt::load_mesh(path.string()).mesh.num_faces(), 1u);
}

TEST(GltfReader, DracoCompressedPrimitiveInGlb) {
  const jt::Mesh sphere = jt::make_icosphere(1.0, 2);
  const std::vector<std::uint8_t> drc = jt::drc_bytes(sphere);
  std::string bin(drc.begin(), drc.end());
  // Draco gives the position attribute unique id 0 (the first attribute to_draco_mesh adds).
  json doc = {
      {"asset", {{"version", "2.0"}}},
      {"extensionsUsed", {"KHR_draco_mesh_compression"}},
      {"extensionsRequired", {"KHR_draco_mesh_compression"}},
      {"meshes",
       {{{"primitives",
          {{{"attributes", {{"POSITION", 0}}},
            {"indices", 1},
            {"extensions",
             {{"KHR_draco_mesh_compression", {{"bufferView", 0}, {"attributes", {{"POSITION", 0}}}}}}}}}}}}},
      {"accessors",
       {{{"componentType", 5126}, {"count", sphere.num_vertices()}, {"type", "VEC3"}},
        {{"componentType", 5125}, {"count", sphere.num_faces() * 3}, {"type", "SCALAR"}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteLength", bin.size()}}}},
      {"buffers", {{{"byteLength", bin.size()}}}}};
  jt::test::TempDir dir;
  const auto m = jt::load_mesh(dir.write("d.glb", glb(doc, bin)).string());
  EXPECT_EQ(m.mesh.num_vertices(), sphere.num_vertices());
  EXPECT_EQ(m.mesh.num_faces(), sphere.num_faces());
  EXPECT_NEAR(jt::surface_area(m.mesh), jt::surface_area(sphere), 1e-3);
}

TEST(GltfReader, TriangleStripMode) {
  jt::test::TempDir dir;
  json doc = triangle_doc("");
  doc["buffers"][0].erase("uri");
  doc["meshes"][0]["primitives"][0]["mode"] = 5;
  EXPECT_EQ(jt::load_mesh(dir.write("s.glb", glb(doc, triangle_bin())).string()).mesh.num_faces(), 1u);
}

TEST(GltfReader, Broken) {
  const std::string bin = triangle_bin();
  json base = triangle_doc("");
  base["buffers"][0].erase("uri");
  std::vector<std::pair<std::string, std::string>> cases;
  auto with = [&](const std::string& what, auto edit) {
    json d = base;
    edit(d);
    cases.push_back({what, glb(d, bin)});
  };
  with("index accessor longer than its view", [](json& d) { d["accessors"][1]["componentType"] = 5125; });
  cases.push_back({"index value out of range", [&] {
                     std::string b = bin;
                     const std::uint16_t bad = 9;
                     std::memcpy(b.data() + 38, &bad, 2);
                     return glb(base, b);
                   }()});
  with("accessor past view", [](json& d) { d["accessors"][0]["count"] = 4000000000u; });
  with("view past buffer", [](json& d) { d["bufferViews"][0]["byteLength"] = 4000; });
  with("buffer larger than chunk", [](json& d) { d["buffers"][0]["byteLength"] = 999999; });
  with("bad accessor index", [](json& d) { d["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 7; });
  with("negative index", [](json& d) { d["meshes"][0]["primitives"][0]["indices"] = -1; });
  with("node cycle", [](json& d) { d["nodes"][1]["children"] = {0}; });
  with("no position", [](json& d) { d["meshes"][0]["primitives"][0]["attributes"].erase("POSITION"); });
  with("wrong version", [](json& d) { d["asset"]["version"] = "1.0"; });
  with("unknown required extension", [](json& d) { d["extensionsRequired"] = {"EXT_magic"}; });
  with("sparse", [](json& d) { d["accessors"][0]["sparse"] = json::object(); });
  with("string where number", [](json& d) { d["accessors"][0]["count"] = "three"; });
  with("external uri in glb", [](json& d) { d["buffers"][0]["uri"] = "x.bin"; });
  cases.push_back({"truncated", glb(base, bin).substr(0, 60)});
  cases.push_back({"not glb", "glTX0000000000000000000000"});
  cases.push_back({"bad json", glb(base, bin).replace(20, 1, "#")});
  for (const auto& [what, bytes] : cases) {
    SCOPED_TRACE(what);
    jt::test::TempDir dir;
    const auto path = dir.write("b.glb", bytes);
    try {
      jt::load_mesh(path.string());
      ADD_FAILURE() << "loaded";
    } catch (const jt::MeshIoError& e) {
      const std::string err = e.what();
      EXPECT_NE(err.find("b.glb"), std::string::npos) << err;
      EXPECT_EQ(err.find('\n'), std::string::npos) << err;
    }
  }
}

}  // namespace
