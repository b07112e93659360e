// Levels of detail with images sized for their swap distance (tuner/lod_images.h): the scale is the
// renderer's footprint rule, the resized level is judged where it is shown, level 0 and
// `--images keep` keep every image byte for byte, and the report states the file as written.
#include "tuner/lod_images.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/gltf_asset.h"
#include "core/image_codec.h"
#include "support/gltf_test_assets.h"
#include "support/test_support.h"
#include "tuner/asset_candidates.h"

namespace jt::tuner {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A 256 x 256 colour image with detail at every scale (smooth ramps and a fine ripple), so that
// resizing it changes its bytes and a resized copy is smaller.
std::string detailed_png() {
  const int n = 256;
  Image8 image{n, n, 3, std::vector<std::uint8_t>(std::size_t(n) * n * 3)};
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      std::uint8_t* p = image.pixels.data() + (std::size_t(y) * n + std::size_t(x)) * 3;
      const double ripple = 20 * std::sin(0.7 * x) * std::cos(0.5 * y);
      p[0] = std::uint8_t(std::clamp(40 + 0.6 * x + ripple, 0.0, 255.0));
      p[1] = std::uint8_t(std::clamp(60 + 0.5 * y - ripple, 0.0, 255.0));
      p[2] = std::uint8_t(std::clamp(200 - 0.3 * (x + y) + ripple, 0.0, 255.0));
    }
  return encode_png(image, "detailed");
}

TEST(LodImages, ALevelSeenSmallGetsItsImageResizedToTheTexelsItsPixelsRead) {
  test::TempDir dir;
  const auto asset = std::make_shared<const GltfAsset>(
      read_gltf_asset(test::textured_grid_with_png(dir.path(), 4, detailed_png()).path.string()));
  AssetSource source(asset);
  source.build_levels({1.0}, {});
  codecs::EncodeOptions e;
  e.qp = 12;
  const codecs::Encoded level = source.encode(0, e);
  RenderedOptions options;
  options.viewing.distance = 3;
  const RenderedScorer base(asset, options);

  // From 20 units away the unit grid spans a few dozen pixels: several texels per pixel.
  const LevelImages far = size_level_images(*asset, base, level, 20.0, nullptr, 1.0, 0.0);
  ASSERT_EQ(far.images.size(), 1u);
  const ImageOutcome& o = far.images[0];
  const double rho = far.reads[0].quantile(kFinerReads);
  ASSERT_GT(rho, 2.0);
  EXPECT_FALSE(o.kept) << o.reason;
  EXPECT_NEAR(o.scale, 1.0 / rho, 1e-12);
  EXPECT_EQ(o.out.width, std::uint32_t(std::lround(256 / rho)));
  EXPECT_EQ(o.out.mime, "image/png");  // the input's format: no extension the input lacked
  EXPECT_LT(o.out.bytes, o.in.bytes);
  ASSERT_TRUE(far.rendered_jod.has_value());
  EXPECT_GE(*far.rendered_jod, -1.0);
  EXPECT_EQ(far.judged, 1u);
  const Image8 decoded = decode_image(far.replacements[0].bytes, "resized");
  EXPECT_EQ(std::uint32_t(decoded.width), o.out.width);

  // Up close the texture is magnified: nothing to take away.
  const LevelImages near = size_level_images(*asset, base, level, 2.0, nullptr, 1.0, 0.0);
  EXPECT_LT(near.reads[0].quantile(kFinerReads), 1.0);
  EXPECT_TRUE(near.images[0].kept);
  EXPECT_FALSE(near.any_replaced());
  EXPECT_NE(near.images[0].reason.find("full resolution"), std::string::npos) << near.images[0].reason;
}

TEST(LodImages, TheTableWritesEachLevelWithItsImagesAndKeepKeepsThemAll) {
  test::TempDir dir;
  const auto a = test::textured_grid_with_png(dir.path() / "in", 4, detailed_png());
  const GltfAsset in = read_gltf_asset(a.path.string());
  for (const char* images : {"auto", "keep"}) {
    const fs::path out = dir.path() / images;
    const test::CliResult r = test::run_jodtune({"lod", a.path.string(), "--out-dir", out.string(), "--json",
                                                 "--images", images, "--ratios", "1,0.5"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json j = json::parse(r.out);
    for (const json& row : j["levels"]) {
      const fs::path file = out / row["file"].get<std::string>();
      EXPECT_EQ(row["bytes"].get<std::size_t>(), fs::file_size(file)) << file;
      const GltfAsset level = read_gltf_asset(file.string());
      ASSERT_EQ(level.images.size(), 1u);
      if (row["level"] == 0 || std::string(images) == "keep") {
        EXPECT_EQ(level.images[0].bytes, in.images[0].bytes) << file;
        EXPECT_TRUE(row["images"].is_null()) << file;
        continue;
      }
      const json& image = row["images"][0];
      EXPECT_EQ(image["kept"].get<bool>(), level.images[0].bytes == in.images[0].bytes) << file;
      EXPECT_EQ(image["out"]["width"].get<std::uint32_t>(), level.images[0].width) << file;
      EXPECT_EQ(image["out"]["bytes"].get<std::size_t>(), level.images[0].bytes.size()) << file;
      EXPECT_GT(image["texels_per_pixel"]["pixels"].get<std::size_t>(), 0u) << file;
    }
  }
}

}  // namespace
}  // namespace jt::tuner
