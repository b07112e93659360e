// The .glb is valid glTF 2.0 with KHR_draco_mesh_compression and accessors that match the mesh.
#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "codecs/draco_codec.h"
#include "core/primitives.h"

namespace {

std::uint32_t u32(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

struct Glb {
  nlohmann::json json;
  std::size_t bin_bytes = 0;
};

Glb parse_glb(const std::vector<std::uint8_t>& b) {
  Glb g;
  EXPECT_GE(b.size(), 20u);
  EXPECT_EQ(std::memcmp(b.data(), "glTF", 4), 0);
  EXPECT_EQ(u32(b, 4), 2u);
  EXPECT_EQ(u32(b, 8), b.size());
  const std::uint32_t json_len = u32(b, 12);
  EXPECT_EQ(u32(b, 16), 0x4E4F534Au);  // "JSON"
  EXPECT_EQ(json_len % 4, 0u);
  g.json = nlohmann::json::parse(b.begin() + 20, b.begin() + 20 + json_len);
  const std::size_t bin_at = 20 + json_len;
  EXPECT_LE(bin_at + 8, b.size());
  EXPECT_EQ(u32(b, bin_at + 4), 0x004E4942u);  // "BIN\0"
  g.bin_bytes = u32(b, bin_at);
  EXPECT_EQ(bin_at + 8 + g.bin_bytes, b.size());
  return g;
}

TEST(DracoGlb, AccessorsAndExtensionDescribeTheDecodedMesh) {
  jt::Mesh mesh = jt::make_torus(2.0, 0.5, 48, 24);
  for (const auto& p : mesh.positions) mesh.texcoords.emplace_back(float(p.x()), float(p.y()));
  mesh.texcoord_faces = mesh.faces;
  jt::codecs::EncodeOptions o;
  o.qp = 12;
  const auto bytes = jt::codecs::make_draco_glb(mesh, o);
  const auto e = jt::codecs::encode(mesh, o);
  EXPECT_EQ(bytes.size(), e.glb_bytes);
  const Glb g = parse_glb(bytes);
  const auto& j = g.json;
  EXPECT_EQ(j["asset"]["version"], "2.0");
  const auto has = [](const nlohmann::json& list, const char* name) {
    for (const auto& x : list)
      if (x == name) return true;
    return false;
  };
  EXPECT_TRUE(has(j["extensionsUsed"], "KHR_draco_mesh_compression"));
  EXPECT_TRUE(has(j["extensionsRequired"], "KHR_draco_mesh_compression"));
  ASSERT_EQ(j["meshes"].size(), 1u);
  const auto& prim = j["meshes"][0]["primitives"][0];
  const auto& draco = prim["extensions"]["KHR_draco_mesh_compression"];
  const auto& view = j["bufferViews"][draco["bufferView"].get<int>()];
  EXPECT_LE(view["byteLength"].get<std::size_t>(), g.bin_bytes);
  // The bitstream in the GLB is about as large as the raw .drc with the same settings (it is a
  // separate encode: glTF's flipped texture v changes a few bytes).
  EXPECT_NEAR(double(view["byteLength"].get<std::size_t>()), double(e.drc_bytes), 0.02 * double(e.drc_bytes));
  ASSERT_TRUE(draco["attributes"].contains("POSITION"));
  ASSERT_TRUE(draco["attributes"].contains("TEXCOORD_0"));

  const auto& pos = j["accessors"][prim["attributes"]["POSITION"].get<int>()];
  EXPECT_EQ(pos["componentType"], 5126);  // FLOAT
  EXPECT_EQ(pos["type"], "VEC3");
  ASSERT_TRUE(pos.contains("min") && pos.contains("max"));
  // The torus has no seams in its uvs... except where they wrap, which splits glTF vertices: the
  // accessor counts per-vertex attribute tuples, at least the welded vertices.
  EXPECT_GE(pos["count"].get<std::size_t>(), e.decoded.num_vertices());
  const jt::BBox box = e.decoded.bbox();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(pos["min"][k].get<double>(), box.min[k], 1e-5);
    EXPECT_NEAR(pos["max"][k].get<double>(), box.max[k], 1e-5);
  }
  const auto& idx = j["accessors"][prim["indices"].get<int>()];
  EXPECT_EQ(idx["count"].get<std::size_t>(), 3 * e.decoded.num_faces());
  EXPECT_EQ(idx["type"], "SCALAR");
  const auto& uv = j["accessors"][prim["attributes"]["TEXCOORD_0"].get<int>()];
  EXPECT_EQ(uv["type"], "VEC2");
  EXPECT_EQ(uv["count"], pos["count"]);
}

}  // namespace
