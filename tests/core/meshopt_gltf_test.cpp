// EXT_meshopt_compression through the asset reader and writer (core/meshopt_views.h,
// core/gltf_writer.h): compressed views read as the bytes they describe, written back with the same
// streams, tuned primitives written as compressed views and read back exactly as encoded, and the
// extension listed, required and dropped as the output needs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "codecs/draco_primitive_codec.h"
#include "codecs/meshopt_primitive_codec.h"
#include "core/gltf_asset.h"
#include "core/gltf_writer.h"
#include "core/meshopt_views.h"
#include "support/gltf_test_assets.h"
#include "support/meshopt_test_assets.h"
#include "support/test_support.h"

namespace {

using nlohmann::json;

bool lists(const json& doc, const char* key, const char* ext) {
  if (!doc.contains(key)) return false;
  return std::find(doc[key].begin(), doc[key].end(), ext) != doc[key].end();
}

std::size_t meshopt_views(const json& doc) {
  std::size_t n = 0;
  for (const json& v : doc.value("bufferViews", json::array())) n += jt::gltf::is_meshopt_view(v);
  return n;
}

void expect_same_geometry(const jt::PrimitiveGeometry& a, const jt::PrimitiveGeometry& b) {
  ASSERT_EQ(a.attributes.size(), b.attributes.size());
  for (std::size_t i = 0; i < a.attributes.size(); ++i) {
    const jt::VertexAttribute* other = b.find(a.attributes[i].semantic);
    ASSERT_NE(other, nullptr) << a.attributes[i].semantic;
    EXPECT_EQ(a.attributes[i].values, other->values) << a.attributes[i].semantic;
    EXPECT_EQ(a.attributes[i].component_type, other->component_type) << a.attributes[i].semantic;
    EXPECT_EQ(a.attributes[i].normalized, other->normalized) << a.attributes[i].semantic;
  }
  EXPECT_EQ(a.indices, b.indices);
}

struct Encoded {
  jt::codecs::MeshoptEncoded e;
  jt::DracoReplacement r;
};

std::vector<Encoded> encode_all(const jt::GltfAsset& in, const jt::codecs::MeshoptBits& bits = {}) {
  std::vector<Encoded> out(in.primitives.size());
  for (std::size_t i = 0; i < in.primitives.size(); ++i) {
    if (!in.primitives[i].tuned) continue;
    out[i].e = jt::codecs::encode_meshopt_primitive(in.primitives[i].geometry, bits);
    out[i].r.decoded = &out[i].e.decoded;
    out[i].r.meshopt = &out[i].e.views;
  }
  return out;
}

jt::AssetReplacements slots(const std::vector<Encoded>& e) {
  jt::AssetReplacements r;
  for (const Encoded& x : e) r.push_back(x.r.meshopt ? &x.r : nullptr);
  return r;
}

TEST(MeshoptGltf, ATunedPrimitiveIsWrittenAsCompressedViewsAndReadBackAsEncoded) {
  jt::test::TempDir dir;
  const jt::GltfAsset in = jt::read_gltf_asset(jt::test::textured_grid(dir.path(), 16).path.string());
  const auto enc = encode_all(in);
  const jt::AssetFiles files = jt::serialize_asset(in, slots(enc), jt::AssetFormat::Glb, "x");
  EXPECT_EQ(files.geometry_bytes, enc[0].e.stream_bytes());
  EXPECT_EQ(jt::serialized_size(in, slots(enc), jt::AssetFormat::Glb, "x"), files.total_bytes());
  const jt::GltfAsset out = jt::parse_gltf_asset(files.files[0].second, "x.glb");
  ASSERT_TRUE(out.primitives[0].tuned) << out.primitives[0].reason;
  expect_same_geometry(out.primitives[0].geometry, enc[0].e.decoded);
  // Within the bits' bound of the input: positions within half the grid step (same vertex order
  // is not promised, so each decoded position is matched to its nearest input vertex).
  const jt::VertexAttribute& p_in = in.primitives[0].geometry.attributes[0];
  const jt::VertexAttribute& p_out = out.primitives[0].geometry.attributes[0];
  for (std::size_t i = 0; i < p_out.count(); ++i) {
    double best = 1e9;
    for (std::size_t j = 0; j < p_in.count(); ++j) {
      double d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::fabs(double(p_out.at(i)[k]) - p_in.at(j)[k]));
      best = std::min(best, d);
    }
    EXPECT_LE(best, enc[0].e.position_step / 2) << "vertex " << i;
  }
  EXPECT_TRUE(lists(out.doc, "extensionsUsed", "EXT_meshopt_compression"));
  EXPECT_TRUE(lists(out.doc, "extensionsRequired", "EXT_meshopt_compression"));
  EXPECT_TRUE(lists(out.doc, "extensionsRequired", "KHR_mesh_quantization"));  // int8 normals
  ASSERT_EQ(out.doc["buffers"].size(), 2u);
  EXPECT_FALSE(out.doc["buffers"][1].contains("uri"));
  EXPECT_EQ(out.doc["buffers"][1]["extensions"]["EXT_meshopt_compression"]["fallback"], true);
  EXPECT_EQ(meshopt_views(out.doc), 4u);  // POSITION, NORMAL, TEXCOORD_0, indices
  EXPECT_EQ(out.images[0].bytes, in.images[0].bytes);
  // The primitive's stored bytes are its streams.
  EXPECT_EQ(out.primitives[0].geometry_bytes, enc[0].e.stream_bytes());
}

TEST(MeshoptGltf, GltfOutputKeepsTheStreamsInItsBin) {
  jt::test::TempDir dir;
  const jt::GltfAsset in = jt::read_gltf_asset(jt::test::textured_grid(dir.path() / "in", 6).path.string());
  const auto enc = encode_all(in);
  const std::string path = (dir.path() / "out" / "grid.gltf").string();
  std::filesystem::create_directories(dir.path() / "out");
  jt::write_asset(in, slots(enc), path);
  const jt::GltfAsset out = jt::read_gltf_asset(path);
  expect_same_geometry(out.primitives[0].geometry, enc[0].e.decoded);
  EXPECT_TRUE(out.doc["buffers"][0].contains("uri"));
  EXPECT_FALSE(out.doc["buffers"][1].contains("uri"));
}

TEST(MeshoptGltf, AnAssetCompressedThroughoutReadsAsItsSourceAndIsWrittenBackAsItCameIn) {
  jt::test::TempDir dir;
  const jt::GltfAsset plain =
      jt::read_gltf_asset(jt::test::skinned_strip(dir.path() / "plain").path.string());
  const jt::GltfAsset in = jt::read_gltf_asset(jt::test::meshopt_skinned_strip(dir.path()).path.string());
  ASSERT_TRUE(in.primitives[0].tuned) << in.primitives[0].reason;
  // Unfiltered views (INDICES for the indices) carry their bytes exactly.
  expect_same_geometry(in.primitives[0].geometry, plain.primitives[0].geometry);
  ASSERT_EQ(in.skins.size(), 1u);
  for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(in.skins[0].inverse_bind[j], plain.skins[0].inverse_bind[j]);
  // Nothing tuned: every compressed view keeps its stream, byte for byte.
  const jt::AssetFiles files = jt::serialize_asset(in, {nullptr}, jt::AssetFormat::Glb, "x");
  const jt::GltfAsset out = jt::parse_gltf_asset(files.files[0].second, "x.glb");
  ASSERT_EQ(meshopt_views(out.doc), meshopt_views(in.doc));
  std::vector<std::string> streams_in, streams_out;
  for (const json& v : in.doc["bufferViews"])
    if (jt::gltf::is_meshopt_view(v)) streams_in.emplace_back(jt::gltf::meshopt_stream(v, in.buffers));
  for (const json& v : out.doc["bufferViews"])
    if (jt::gltf::is_meshopt_view(v)) streams_out.emplace_back(jt::gltf::meshopt_stream(v, out.buffers));
  std::sort(streams_in.begin(), streams_in.end());
  std::sort(streams_out.begin(), streams_out.end());
  EXPECT_EQ(streams_in, streams_out);
  expect_same_geometry(out.primitives[0].geometry, in.primitives[0].geometry);
  // The rotation keyframes (QUATERNION filter, 12 bits) read as the unit quaternions they were.
  const json& sampler = out.doc["animations"][0]["samplers"][0];
  const json& acc = out.doc["accessors"][sampler["output"].get<std::size_t>()];
  EXPECT_EQ(acc["componentType"], 5122);
  const json& view = out.doc["bufferViews"][acc["bufferView"].get<std::size_t>()];
  const std::string_view bytes = std::string_view(out.buffers[view["buffer"].get<std::size_t>()])
                                     .substr(view.value("byteOffset", std::size_t(0)), view["byteLength"]);
  const double s45 = std::sin(M_PI / 8), c45 = std::cos(M_PI / 8);
  const double expected[3][4] = {{0, 0, 0, 1}, {0, 0, s45, c45}, {0, 0, 0, 1}};
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 4; ++c) {
      std::int16_t q;
      std::memcpy(&q, bytes.data() + 8 * k + 2 * c, 2);
      EXPECT_NEAR(q / 32767.0, expected[k][c], 2e-3) << "keyframe " << k << " component " << c;
    }
}

TEST(MeshoptGltf, TheExtensionGoesWhenNoCompressedViewIsLeft) {
  jt::test::TempDir dir;
  const jt::GltfAsset in = jt::read_gltf_asset(jt::test::meshopt_grid(dir.path()).path.string());
  ASSERT_TRUE(in.primitives[0].tuned) << in.primitives[0].reason;
  jt::codecs::PrimitiveBits bits;
  const jt::codecs::EncodedPrimitive d = jt::codecs::encode_primitive(in.primitives[0].geometry, bits);
  jt::DracoReplacement r;
  r.stream = d.stream;
  r.attribute_ids = d.attribute_ids;
  r.decoded = &d.decoded;
  const jt::AssetFiles files = jt::serialize_asset(in, {&r}, jt::AssetFormat::Glb, "x");
  const jt::GltfAsset out = jt::parse_gltf_asset(files.files[0].second, "x.glb");
  EXPECT_EQ(meshopt_views(out.doc), 0u);
  EXPECT_FALSE(lists(out.doc, "extensionsUsed", "EXT_meshopt_compression"));
  EXPECT_FALSE(lists(out.doc, "extensionsRequired", "EXT_meshopt_compression"));
  EXPECT_EQ(out.doc["buffers"].size(), 1u);
  EXPECT_TRUE(lists(out.doc, "extensionsRequired", "KHR_draco_mesh_compression"));
  // Compacted: the image and the Draco stream are all the buffer holds.
  EXPECT_EQ(out.doc["bufferViews"].size(), 2u);
  EXPECT_TRUE(out.primitives[0].tuned);
}

TEST(MeshoptGltf, ReencodingACompressedAssetDropsTheOldStreams) {
  jt::test::TempDir dir;
  const jt::GltfAsset in = jt::read_gltf_asset(jt::test::meshopt_grid(dir.path()).path.string());
  jt::codecs::MeshoptBits coarse;
  coarse.position = 6;
  const auto enc = encode_all(in, coarse);
  const jt::AssetFiles files = jt::serialize_asset(in, slots(enc), jt::AssetFormat::Glb, "x");
  const jt::GltfAsset out = jt::parse_gltf_asset(files.files[0].second, "x.glb");
  EXPECT_EQ(meshopt_views(out.doc), 4u);
  EXPECT_EQ(out.doc["bufferViews"].size(), 5u);  // and the image's
  expect_same_geometry(out.primitives[0].geometry, enc[0].e.decoded);
  EXPECT_TRUE(jt::writer_warnings(in).empty());  // the writer knows the extension: it compacts
}

TEST(MeshoptGltf, TheRequiredExtensionIsAccepted) {
  EXPECT_TRUE(jt::is_supported_required_extension("EXT_meshopt_compression"));
  EXPECT_FALSE(jt::is_supported_required_extension("KHR_meshopt_compression"));
}

TEST(MeshoptGltf, SharedAssetsWrittenWithMeshoptReadBackAsEncoded) {
  JT_REQUIRE_SHARED();
  jt::test::TempDir dir;
  for (const char* name : {"BoxTextured.glb", "CesiumMan.glb", "BrainStem.glb"}) {
    const jt::GltfAsset in = jt::read_gltf_asset((jt::test::shared_dir() / "assets" / name).string());
    const auto enc = encode_all(in);
    const jt::AssetFiles files = jt::serialize_asset(in, slots(enc), jt::AssetFormat::Glb, "x");
    const jt::GltfAsset out = jt::parse_gltf_asset(files.files[0].second, name);
    for (std::size_t i = 0; i < in.primitives.size(); ++i)
      if (enc[i].r.meshopt) expect_same_geometry(out.primitives[i].geometry, enc[i].e.decoded);
  }
}

}  // namespace
