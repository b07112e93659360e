// Image replacements in the asset writer: PNG/JPEG in place, WebP/AVIF through EXT_texture_webp /
// EXT_texture_avif (required without a fallback, only used with one), the old bytes compacted
// away, and no replacement giving the same bytes as before. The WebP bytes come from libwebp's own
// encoder, independent of the code under test.
#include <gtest/gtest.h>
#include <webp/encode.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/file_bytes.h"
#include "core/gltf_asset.h"
#include "core/gltf_image_replacement.h"
#include "core/gltf_materials.h"
#include "core/gltf_writer.h"
#include "core/image_codec.h"
#include "support/gltf_test_assets.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string lossless_webp(int w, int h) {
  std::vector<std::uint8_t> rgb(std::size_t(w) * std::size_t(h) * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = std::uint8_t(i * 37);
  std::uint8_t* out = nullptr;
  const std::size_t n = WebPEncodeLosslessRGB(rgb.data(), w, h, w * 3, &out);
  std::string bytes(reinterpret_cast<const char*>(out), n);
  WebPFree(out);
  return bytes;
}

jt::AssetReplacements no_geometry(const jt::GltfAsset& asset) {
  return jt::AssetReplacements(asset.primitives.size());
}

bool lists(const json& doc, const char* key, const char* ext) {
  return doc.contains(key) && std::find(doc[key].begin(), doc[key].end(), ext) != doc[key].end();
}

TEST(GltfWriterImages, NoReplacementIsByteIdentical) {
  jt::test::TempDir dir;
  for (const fs::path& path :
       {jt::test::textured_quad(dir.path()).path, jt::test::external_gltf(dir.path()).path}) {
    const jt::GltfAsset in = jt::read_gltf_asset(path.string());
    const jt::AssetFormat format = jt::asset_format_for(path.string());
    const jt::AssetFiles before = jt::serialize_asset(in, no_geometry(in), format, "out");
    jt::ImageReplacements none;
    none.by_image.assign(in.images.size(), nullptr);
    for (const jt::ImageReplacements& images : {jt::ImageReplacements{}, none}) {
      const jt::AssetFiles after = jt::serialize_asset(in, no_geometry(in), format, "out", images);
      EXPECT_EQ(after.files, before.files) << path;
      EXPECT_EQ(jt::serialized_size(in, no_geometry(in), format, "out", images), before.total_bytes());
    }
  }
}

TEST(GltfWriterImages, WebpWithoutFallbackIsRequiredAndDropsTheOldBytes) {
  jt::test::TempDir dir;
  const jt::GltfAsset in = jt::read_gltf_asset(jt::test::textured_quad(dir.path()).path.string());
  const jt::ImageReplacement webp{lossless_webp(8, 8), "image/webp"};
  jt::ImageReplacements images;
  images.by_image = {&webp};
  const jt::AssetFiles files = jt::serialize_asset(in, no_geometry(in), jt::AssetFormat::Glb, "out", images);
  EXPECT_EQ(jt::serialized_size(in, no_geometry(in), jt::AssetFormat::Glb, "out", images),
            files.total_bytes());
  const std::string& glb = files.files[0].second;
  EXPECT_EQ(glb.find(in.images[0].bytes), std::string::npos) << "the replaced PNG is still in the buffer";

  const jt::GltfAsset out = jt::parse_gltf_asset(glb, "out.glb");
  const json& texture = out.doc["textures"][0];
  EXPECT_FALSE(texture.contains("source"));
  EXPECT_EQ(texture["extensions"]["EXT_texture_webp"]["source"], 0);
  EXPECT_TRUE(lists(out.doc, "extensionsUsed", "EXT_texture_webp"));
  EXPECT_TRUE(lists(out.doc, "extensionsRequired", "EXT_texture_webp"));
  ASSERT_EQ(out.images.size(), 1u);
  EXPECT_EQ(out.images[0].mime, "image/webp");
  EXPECT_EQ(out.images[0].bytes, webp.bytes);
  EXPECT_EQ(out.doc["images"][0]["mimeType"], "image/webp");
  EXPECT_EQ(jt::texture_image_choices(out.doc, 0), std::vector<long>{0});
  EXPECT_EQ(jt::decode_image(out.images[0].bytes, "webp").width, 8);
}

TEST(GltfWriterImages, WebpWithFallbackKeepsTheCoreSource) {
  jt::test::TempDir dir;
  const jt::GltfAsset in = jt::read_gltf_asset(jt::test::textured_quad(dir.path()).path.string());
  const jt::ImageReplacement webp{lossless_webp(8, 8), "image/webp"};
  jt::ImageReplacements images;
  images.by_image = {&webp};
  images.fallback = true;
  const jt::AssetFiles files = jt::serialize_asset(in, no_geometry(in), jt::AssetFormat::Glb, "out", images);
  const jt::GltfAsset out = jt::parse_gltf_asset(files.files[0].second, "out.glb");
  const json& texture = out.doc["textures"][0];
  EXPECT_EQ(texture["source"], 0);
  EXPECT_EQ(texture["extensions"]["EXT_texture_webp"]["source"], 1);
  EXPECT_TRUE(lists(out.doc, "extensionsUsed", "EXT_texture_webp"));
  EXPECT_FALSE(lists(out.doc, "extensionsRequired", "EXT_texture_webp"));
  ASSERT_EQ(out.images.size(), 2u);
  EXPECT_EQ(out.images[0].bytes, in.images[0].bytes);
  EXPECT_EQ(out.images[1].bytes, webp.bytes);
  // A viewer (and the renderer) shows the WebP, the PNG is for viewers without the extension.
  EXPECT_EQ(jt::texture_image_choices(out.doc, 0), (std::vector<long>{1, 0}));
}

TEST(GltfWriterImages, PngReplacementChangesOnlyTheBytes) {
  jt::test::TempDir dir;
  const jt::GltfAsset in = jt::read_gltf_asset(jt::test::textured_quad(dir.path()).path.string());
  jt::Image8 small{4, 4, 3, std::vector<std::uint8_t>(48, 90)};
  const jt::ImageReplacement png{jt::encode_png(small, "small"), "image/png"};
  jt::ImageReplacements images;
  images.by_image = {&png};
  const jt::GltfAsset out = jt::parse_gltf_asset(
      jt::serialize_asset(in, no_geometry(in), jt::AssetFormat::Glb, "out", images).files[0].second,
      "out.glb");
  EXPECT_EQ(out.images[0].bytes, png.bytes);
  EXPECT_EQ(out.images[0].width, 4u);
  EXPECT_EQ(out.doc["textures"], in.doc["textures"]);
  EXPECT_FALSE(out.doc.contains("extensionsRequired"));
  EXPECT_FALSE(lists(out.doc, "extensionsUsed", "EXT_texture_webp"));
}

TEST(GltfWriterImages, GltfWritesTheNewImageAsAFileWithItsExtension) {
  jt::test::TempDir dir;
  const jt::GltfAsset in = jt::read_gltf_asset(jt::test::external_gltf(dir.path() / "in").path.string());
  const jt::ImageReplacement webp{lossless_webp(8, 8), "image/webp"};
  jt::ImageReplacements images;
  images.by_image = {&webp};
  const fs::path target = dir.path() / "out" / "asset.gltf";
  fs::create_directories(target.parent_path());
  jt::write_asset(in, no_geometry(in), target.string(), images);
  EXPECT_TRUE(fs::exists(dir.path() / "out" / "texture.webp"));
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "texture.png"));
  const jt::GltfAsset out = jt::read_gltf_asset(target.string());
  EXPECT_EQ(out.doc["images"][0]["uri"], "texture.webp");
  EXPECT_EQ(out.images[0].bytes, webp.bytes);
  EXPECT_TRUE(lists(out.doc, "extensionsRequired", "EXT_texture_webp"));

  // A data-URI image becomes a file named after the output.
  const jt::GltfAsset data = jt::read_gltf_asset(jt::test::data_uri_gltf(dir.path() / "data").path.string());
  const jt::AssetFiles files =
      jt::serialize_asset(data, no_geometry(data), jt::AssetFormat::Gltf, "scene", images);
  bool found = false;
  for (const auto& f : files.files)
    found = found || (f.first == "scene_image0.webp" && f.second == webp.bytes);
  EXPECT_TRUE(found);
}

TEST(GltfWriterImages, AvifMovesTheTextureToItsExtensionAndBack) {
  json doc = {{"images", {{{"bufferView", 0}, {"mimeType", "image/png"}}}}, {"textures", {{{"source", 0}}}}};
  std::vector<jt::AssetImage> images(1);
  images[0].mime = "image/png";
  const jt::ImageReplacement avif{"not decoded here", "image/avif"};
  jt::ImageReplacements r;
  r.by_image = {&avif};
  const json input = doc;
  const jt::ImagePlan plan = jt::plan_image_replacements(doc, images, r);
  jt::list_texture_format_extensions(doc, input);
  EXPECT_TRUE(plan.any);
  EXPECT_EQ(plan.bytes_of[0], &avif);
  EXPECT_EQ(doc["textures"][0], json({{"extensions", {{"EXT_texture_avif", {{"source", 0}}}}}}));
  EXPECT_EQ(doc["extensionsUsed"], json({"EXT_texture_avif"}));
  EXPECT_EQ(doc["extensionsRequired"], json({"EXT_texture_avif"}));

  // Replaced again by a PNG, the image is the core source once more and nothing is listed.
  images[0].mime = "image/avif";
  const jt::ImageReplacement png{"png bytes", "image/png"};
  r.by_image = {&png};
  const json second = doc;
  jt::plan_image_replacements(doc, images, r);
  jt::list_texture_format_extensions(doc, second);
  EXPECT_EQ(doc["textures"][0], json({{"source", 0}}));
  EXPECT_FALSE(doc.contains("extensionsUsed"));
  EXPECT_FALSE(doc.contains("extensionsRequired"));

  const jt::ImageReplacement gif{"GIF89a", "image/gif"};
  r.by_image = {&gif};
  EXPECT_THROW(jt::plan_image_replacements(doc, images, r), std::invalid_argument);
}

TEST(GltfMaterials, TextureImageChoicesPreferWhatViewersShow) {
  const json doc = {{"textures",
                     {{{"source", 2},
                       {"extensions",
                        {{"KHR_texture_basisu", {{"source", 3}}},
                         {"EXT_texture_webp", {{"source", 1}}},
                         {"EXT_texture_avif", {{"source", 0}}}}}}}}};
  EXPECT_EQ(jt::texture_image_choices(doc, 0), (std::vector<long>{0, 1, 2, 3}));
  EXPECT_TRUE(jt::texture_image_choices(doc, 1).empty());
}

TEST(GltfAssetReader, AcceptsRequiredTextureFormatExtensions) {
  EXPECT_TRUE(jt::is_supported_required_extension("EXT_texture_webp"));
  EXPECT_TRUE(jt::is_supported_required_extension("EXT_texture_avif"));
}

}  // namespace
