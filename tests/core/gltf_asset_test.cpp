// The glTF asset model and its writer: whole documents read (GLB, .gltf with external and data-URI
// resources), written back with only the replaced primitives changed, and malformed documents
// refused with one line naming the file.
#include "core/gltf_asset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "core/file_bytes.h"
#include "core/gltf_document.h"
#include "core/gltf_writer.h"
#include "core/mesh_io.h"
#include "support/gltf_test_assets.h"
#include "support/primitive_glb.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string glb_bytes(const json& doc, const std::string& bin) { return jt::test::glb_container(doc, bin); }

// A copy of a GLB with its JSON changed by `mutate` (and its BIN chunk by `mutate_bin`).
fs::path mutated(const fs::path& glb, const fs::path& out, const std::function<void(json&)>& mutate,
                 const std::function<void(std::string&)>& mutate_bin = nullptr) {
  const std::string bytes = jt::read_file_bytes(glb.string());
  const jt::gltf::Container c = jt::gltf::split_glb(bytes, glb.string());
  json doc = json::parse(c.json_text);
  std::string bin(c.bin);
  mutate(doc);
  if (mutate_bin) mutate_bin(bin);
  jt::write_file_atomically(out.string(), glb_bytes(doc, bin));
  return out;
}

std::string error_of(const std::function<void()>& f) { return jt::test::mesh_io_error(f); }

// Accessor `a` of `asset` as raw bytes (its elements, stride removed).
std::string accessor_bytes(const jt::GltfAsset& asset, std::size_t a) {
  const json& acc = asset.doc["accessors"][a];
  const json& view = asset.doc["bufferViews"][acc["bufferView"].get<std::size_t>()];
  const std::string& buffer = asset.buffers[view["buffer"].get<std::size_t>()];
  return buffer.substr(view.value("byteOffset", std::size_t(0)) + acc.value("byteOffset", std::size_t(0)),
                       view["byteLength"].get<std::size_t>() - acc.value("byteOffset", std::size_t(0)));
}

jt::GltfAsset round_trip(const jt::GltfAsset& in, jt::AssetFormat format, const fs::path& dir) {
  const jt::AssetReplacements none(in.primitives.size(), nullptr);
  const fs::path out = dir / (format == jt::AssetFormat::Glb ? "copy.glb" : "copy.gltf");
  jt::write_asset(in, none, out.string());
  return jt::read_gltf_asset(out.string());
}

TEST(GltfAsset, TexturedGridReadsWholeWithItsImage) {
  jt::test::TempDir dir;
  const auto a = jt::test::textured_grid(dir.path(), 4);
  const jt::GltfAsset asset = jt::read_gltf_asset(a.path.string());
  ASSERT_EQ(asset.primitives.size(), 1u);
  const jt::AssetPrimitive& p = asset.primitives[0];
  EXPECT_TRUE(p.tuned) << p.reason;
  EXPECT_EQ(p.geometry.num_vertices(), 25u);
  EXPECT_EQ(p.geometry.num_triangles(), 32u);
  ASSERT_NE(p.geometry.find("TEXCOORD_0"), nullptr);
  ASSERT_NE(p.geometry.find("NORMAL"), nullptr);
  ASSERT_EQ(asset.images.size(), 1u);
  EXPECT_EQ(asset.images[0].bytes, jt::test::checker_png());
  EXPECT_EQ(asset.images[0].mime, "image/png");
  EXPECT_EQ(asset.images[0].width, 64u);
  EXPECT_EQ(asset.input_bytes, fs::file_size(a.path));
  ASSERT_EQ(asset.instances.size(), 1u);
}

TEST(GltfAsset, WritingWithoutChangesKeepsEverythingButTheBufferLayout) {
  jt::test::TempDir dir;
  const auto a = jt::test::two_mesh_scene(dir.path());
  const jt::GltfAsset in = jt::read_gltf_asset(a.path.string());
  const jt::GltfAsset out = round_trip(in, jt::AssetFormat::Glb, dir.path());
  for (const char* key :
       {"asset", "scene", "scenes", "nodes", "cameras", "materials", "meshes", "extensionsUsed"})
    EXPECT_EQ(out.doc.value(key, json()), in.doc.value(key, json())) << key;
  EXPECT_EQ(out.doc["materials"][0]["extensions"]["EXT_jodtune_test_unknown"],
            in.doc["materials"][0]["extensions"]["EXT_jodtune_test_unknown"]);
  ASSERT_EQ(out.instances.size(), in.instances.size());
  for (std::size_t i = 0; i < in.instances.size(); ++i)
    EXPECT_TRUE(out.instances[i].world.isApprox(in.instances[i].world));
  for (std::size_t i = 0; i < in.primitives.size(); ++i)
    for (std::size_t k = 0; k < in.primitives[i].geometry.attributes.size(); ++k)
      EXPECT_EQ(out.primitives[i].geometry.attributes[k].values,
                in.primitives[i].geometry.attributes[k].values);
}

TEST(GltfAsset, SkinAnimationAndMorphTargetsPassThrough) {
  jt::test::TempDir dir;
  for (const auto& a : {jt::test::skinned_strip(dir.path()), jt::test::morph_primitive(dir.path())}) {
    const jt::GltfAsset in = jt::read_gltf_asset(a.path.string());
    const jt::GltfAsset out = round_trip(in, jt::AssetFormat::Glb, dir.path());
    for (const char* key : {"skins", "animations", "nodes", "meshes"})
      EXPECT_EQ(out.doc.value(key, json()), in.doc.value(key, json())) << a.path << " " << key;
    // Accessors keep their indices here (nothing was replaced), and their bytes.
    ASSERT_EQ(out.doc["accessors"].size(), in.doc["accessors"].size());
    for (std::size_t k = 0; k < in.doc["accessors"].size(); ++k)
      EXPECT_EQ(accessor_bytes(out, k), accessor_bytes(in, k)) << a.path << " accessor " << k;
  }
}

TEST(GltfAsset, MorphTargetsArePrimitivesLeftAlone) {
  jt::test::TempDir dir;
  const jt::GltfAsset in = jt::read_gltf_asset(jt::test::morph_primitive(dir.path()).path.string());
  ASSERT_EQ(in.primitives.size(), 1u);
  EXPECT_FALSE(in.primitives[0].tuned);
  EXPECT_NE(in.primitives[0].reason.find("morph target"), std::string::npos) << in.primitives[0].reason;
  EXPECT_EQ(in.primitives[0].morph_targets, 1u);
}

TEST(GltfAsset, ReplacedPrimitiveIsWrittenAndTheOldBytesGo) {
  jt::test::TempDir dir;
  const jt::GltfAsset in = jt::read_gltf_asset(jt::test::textured_grid(dir.path(), 8).path.string());
  // The grid replaced by its own geometry stored plainly, with one triangle fewer.
  jt::PrimitiveGeometry smaller = in.primitives[0].geometry;
  smaller.indices.resize(smaller.indices.size() - 3);
  jt::DracoReplacement r;
  r.decoded = &smaller;
  const jt::AssetFiles files = jt::serialize_asset(in, {&r}, jt::AssetFormat::Glb, "x");
  const jt::GltfAsset out = jt::parse_gltf_asset(files.files[0].second, "x.glb");
  ASSERT_TRUE(out.primitives[0].tuned);
  EXPECT_EQ(out.primitives[0].geometry.indices, smaller.indices);
  EXPECT_EQ(out.images[0].bytes, in.images[0].bytes);
  EXPECT_EQ(out.doc["materials"], in.doc["materials"]);
  // Compacted: the old accessors are gone, so the buffer holds the new geometry and the image only.
  EXPECT_EQ(out.doc["accessors"].size(), 4u);
  EXPECT_LE(out.buffers[0].size(), in.buffers[0].size());
}

TEST(GltfAsset, GltfWithExternalFilesIsWrittenAsGltfBinAndImage) {
  jt::test::TempDir dir;
  const auto a = jt::test::external_gltf(dir.path() / "in");
  const jt::GltfAsset in = jt::read_gltf_asset(a.path.string());
  EXPECT_TRUE(in.images[0].external);
  fs::create_directories(dir.path() / "out");
  const std::size_t bytes =
      jt::write_asset(in, jt::AssetReplacements(1, nullptr), (dir.path() / "out" / "copy.gltf").string());
  EXPECT_TRUE(fs::exists(dir.path() / "out" / "copy.bin"));
  EXPECT_TRUE(fs::exists(dir.path() / "out" / "texture.png"));
  EXPECT_EQ(bytes, fs::file_size(dir.path() / "out" / "copy.gltf") +
                       fs::file_size(dir.path() / "out" / "copy.bin") +
                       fs::file_size(dir.path() / "out" / "texture.png"));
  const jt::GltfAsset out = jt::read_gltf_asset((dir.path() / "out" / "copy.gltf").string());
  EXPECT_EQ(out.images[0].bytes, in.images[0].bytes);
  // The same asset as a GLB carries the image inside.
  const jt::GltfAsset glb = round_trip(in, jt::AssetFormat::Glb, dir.path());
  EXPECT_EQ(glb.images[0].bytes, in.images[0].bytes);
  EXPECT_FALSE(glb.doc["images"][0].contains("uri"));
}

TEST(GltfAsset, DataUrisAndTextureTransformAreRead) {
  jt::test::TempDir dir;
  const jt::GltfAsset d = jt::read_gltf_asset(jt::test::data_uri_gltf(dir.path()).path.string());
  EXPECT_EQ(d.images[0].bytes, jt::test::checker_png());
  EXPECT_TRUE(d.primitives[0].tuned);
  const jt::GltfAsset t = jt::read_gltf_asset(jt::test::texture_transform_material(dir.path()).path.string());
  EXPECT_TRUE(t.primitives[0].tuned);
  const jt::GltfAsset out = round_trip(t, jt::AssetFormat::Glb, dir.path());
  EXPECT_EQ(out.doc["materials"], t.doc["materials"]);
  EXPECT_EQ(out.doc["extensionsRequired"], t.doc["extensionsRequired"]);
}

TEST(GltfAsset, SharedAssetsReadAndRoundTrip) {
  JT_REQUIRE_SHARED();
  jt::test::TempDir dir;
  for (const char* name : {"Duck.glb", "Avocado.glb", "CesiumMan.glb", "BoxTextured.glb"}) {
    const fs::path path = jt::test::shared_dir() / "assets" / name;
    if (!fs::exists(path)) GTEST_SKIP() << path << " is absent";
    const jt::GltfAsset in = jt::read_gltf_asset(path.string());
    for (const jt::AssetPrimitive& p : in.primitives) EXPECT_TRUE(p.tuned) << name << ": " << p.reason;
    const jt::GltfAsset out = round_trip(in, jt::AssetFormat::Glb, dir.path());
    EXPECT_EQ(out.doc["nodes"], in.doc["nodes"]) << name;
    EXPECT_EQ(out.doc["materials"], in.doc["materials"]) << name;
    ASSERT_EQ(out.images.size(), in.images.size());
    for (std::size_t i = 0; i < in.images.size(); ++i)
      EXPECT_EQ(out.images[i].bytes, in.images[i].bytes) << name;
  }
}

// Every malformed document: MeshIoError, one line, naming the file and the fault.
TEST(GltfAsset, BadInputIsRefusedWithOneLineNamingTheFile) {
  jt::test::TempDir dir;
  const fs::path grid = jt::test::textured_grid(dir.path(), 2).path;
  struct Case {
    const char* name;
    std::function<void(json&)> mutate;
    std::function<void(std::string&)> mutate_bin;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {"truncated-bin", [](json&) {}, [](std::string& bin) { bin.resize(bin.size() / 2); }, "truncated"},
      {"accessor-out-of-range", [](json& d) { d["accessors"][0]["count"] = 100000; }, nullptr, "accessor 0"},
      {"view-out-of-range", [](json& d) { d["bufferViews"][0]["byteLength"] = 1 << 30; }, nullptr,
       "bufferView 0"},
      {"node-cycle",
       [](json& d) {
         d["nodes"].push_back({{"children", {2}}});
         d["nodes"].push_back({{"children", {1}}});
       },
       nullptr, "cycle"},
      {"two-parents",
       [](json& d) {
         d["nodes"].push_back({{"children", {0}}});
         d["nodes"].push_back({{"children", {0}}});
       },
       nullptr, "two parents"},
      {"skin-non-joint",
       [](json& d) {
         d["skins"] = {{{"joints", {7}}}};
       },
       nullptr, "skin 0"},
      {"unknown-required-extension", [](json& d) { d["extensionsRequired"] = {"EXT_made_up"}; }, nullptr,
       "EXT_made_up"},
      {"meshopt-count-lies",
       [](json& d) {
         d["extensionsRequired"] = d["extensionsUsed"] = {"EXT_meshopt_compression"};
         d["bufferViews"][1]["extensions"]["EXT_meshopt_compression"] = {{"buffer", 0},
                                                                         {"byteLength", 4},
                                                                         {"byteStride", 12},
                                                                         {"count", 1000000},
                                                                         {"mode", "ATTRIBUTES"}};
       },
       nullptr, "EXT_meshopt_compression"},
      {"absolute-uri",
       [](json& d) {
         d["images"][0] = {{"uri", "/etc/passwd"}};
       },
       nullptr, "absolute"},
      {"escaping-uri",
       [](json& d) {
         d["images"][0] = {{"uri", "../../x.png"}};
       },
       nullptr, "'../../x.png'"},
      {"bad-base64",
       [](json& d) {
         d["images"][0] = {{"uri", "data:image/png;base64,iVBO*w0K"}};
       },
       nullptr, "base64"},
      {"lying-image", [](json& d) { d["images"][0]["mimeType"] = "image/jpeg"; }, nullptr, "image 0"},
      {"index-out-of-range",
       [](json& d) {
         for (const auto& item : d["meshes"][0]["primitives"][0]["attributes"].items())
           d["accessors"][item.value().get<std::size_t>()]["count"] = 2;
       },
       nullptr, "out of range"},
  };
  for (const Case& c : cases) {
    const fs::path bad = mutated(grid, dir.file(std::string(c.name) + ".glb"), c.mutate, c.mutate_bin);
    const std::string err = error_of([&] { jt::read_gltf_asset(bad.string()); });
    EXPECT_NE(err.find(bad.string()), std::string::npos) << c.name << ": " << err;
    EXPECT_NE(err.find(c.expected), std::string::npos) << c.name << ": " << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << c.name << ": " << err;
  }
  // A .gltf whose external file is missing.
  const auto ext = jt::test::external_gltf(dir.path() / "ext");
  fs::remove(dir.path() / "ext" / "asset.bin");
  const std::string err = error_of([&] { jt::read_gltf_asset(ext.path.string()); });
  EXPECT_NE(err.find("asset.bin"), std::string::npos) << err;
  EXPECT_NE(err.find(ext.path.string()), std::string::npos) << err;
}

TEST(GltfAsset, JointsMustNameJointsOfTheSkin) {
  jt::test::TempDir dir;
  const fs::path strip = jt::test::skinned_strip(dir.path()).path;
  // Two joints instead of three: the strip's JOINTS_0 values name joint 2.
  const fs::path bad = mutated(strip, dir.file("bad.glb"), [](json& d) { d["skins"][0]["joints"] = {1, 2}; });
  const std::string err = error_of([&] { jt::read_gltf_asset(bad.string()); });
  EXPECT_NE(err.find("is not a joint of skin 0"), std::string::npos) << err;
}

}  // namespace

namespace {

// KHR_mesh_quantization: int16 positions scaled by their node, int8 normalized normals, uint16
// normalized texture coordinates.
TEST(GltfAsset, MeshQuantizationAttributesDecode) {
  std::string bin;
  auto put = [&](const void* p, std::size_t n) {
    bin.append(static_cast<const char*>(p), n);
    while (bin.size() % 4) bin.push_back('\0');
  };
  const std::int16_t pos[12] = {0, 0, 0, 0, 100, 0, 0, 0, 0, 100, 0, 0};  // VEC3 rows padded to 8 bytes
  const std::int8_t nor[12] = {0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0};
  const std::uint16_t uv[6] = {0, 0, 65535, 0, 0, 65535};
  const std::uint16_t idx[3] = {0, 1, 2};
  put(pos, sizeof pos);
  put(nor, sizeof nor);
  put(uv, sizeof uv);
  put(idx, sizeof idx);
  const json doc = {
      {"asset", {{"version", "2.0"}}},
      {"extensionsUsed", {"KHR_mesh_quantization"}},
      {"extensionsRequired", {"KHR_mesh_quantization"}},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}, {"scale", {0.01, 0.01, 0.01}}}}},
      {"meshes",
       {{{"primitives",
          {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}}, {"indices", 3}}}}}}},
      {"accessors",
       {{{"bufferView", 0},
         {"componentType", 5122},
         {"count", 3},
         {"type", "VEC3"},
         {"min", {0, 0, 0}},
         {"max", {100, 100, 0}}},
        {{"bufferView", 1}, {"componentType", 5120}, {"normalized", true}, {"count", 3}, {"type", "VEC3"}},
        {{"bufferView", 2}, {"componentType", 5123}, {"normalized", true}, {"count", 3}, {"type", "VEC2"}},
        {{"bufferView", 3}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 24}, {"byteStride", 8}},
        {{"buffer", 0}, {"byteOffset", 24}, {"byteLength", 12}, {"byteStride", 4}},
        {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 12}},
        {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 6}}}},
      {"buffers", {{{"byteLength", bin.size()}}}}};
  const jt::GltfAsset asset = jt::parse_gltf_asset(glb_bytes(doc, bin), "quantized.glb");
  ASSERT_TRUE(asset.primitives[0].tuned) << asset.primitives[0].reason;
  const jt::PrimitiveGeometry& g = asset.primitives[0].geometry;
  EXPECT_EQ(g.find("POSITION")->values, (std::vector<float>{0, 0, 0, 100, 0, 0, 0, 100, 0}));
  EXPECT_EQ(g.find("POSITION")->component_type, jt::ComponentType::Int16);
  EXPECT_FLOAT_EQ(g.find("NORMAL")->values[2], 1.0f);
  EXPECT_FLOAT_EQ(g.find("TEXCOORD_0")->values[2], 1.0f);
  const jt::Mesh world = jt::asset_world_mesh(asset);
  EXPECT_NEAR(world.bbox().max.x(), 1.0, 1e-12);
  // Written back plainly, the attributes keep their types and values.
  jt::DracoReplacement r;
  r.decoded = &g;
  const jt::AssetFiles files = jt::serialize_asset(asset, {&r}, jt::AssetFormat::Glb, "q");
  const jt::GltfAsset again = jt::parse_gltf_asset(files.files[0].second, "q.glb");
  for (const char* semantic : {"POSITION", "NORMAL", "TEXCOORD_0"}) {
    EXPECT_EQ(again.primitives[0].geometry.find(semantic)->values, g.find(semantic)->values) << semantic;
    EXPECT_EQ(again.primitives[0].geometry.find(semantic)->component_type, g.find(semantic)->component_type);
  }
}

}  // namespace

namespace {

TEST(GltfAsset, SerializedSizeIsTheWrittenSize) {
  jt::test::TempDir dir;
  for (const auto& a :
       {jt::test::textured_grid(dir.path() / "g", 8), jt::test::external_gltf(dir.path() / "e"),
        jt::test::skinned_strip(dir.path() / "s")}) {
    const jt::GltfAsset in = jt::read_gltf_asset(a.path.string());
    std::vector<jt::DracoReplacement> storage(in.primitives.size());
    jt::AssetReplacements slots(in.primitives.size(), nullptr);
    for (std::size_t i = 0; i < slots.size(); ++i) {
      storage[i].decoded = &in.primitives[i].geometry;
      slots[i] = &storage[i];
    }
    for (jt::AssetFormat f : {jt::AssetFormat::Glb, jt::AssetFormat::Gltf})
      EXPECT_EQ(jt::serialized_size(in, slots, f, "x"), jt::serialize_asset(in, slots, f, "x").total_bytes())
          << a.path;
  }
}

}  // namespace
