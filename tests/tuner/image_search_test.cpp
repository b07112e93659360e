// tune --images: keep leaves every image as read; auto shrinks an oversized texture while the
// written file, read back and rendered, stays within the budget; the report's image figures are
// the file's; and the search along each image's line picks what judging every candidate picks.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/gltf_asset.h"
#include "core/image_codec.h"
#include "render/scene.h"
#include "support/cli_json.h"
#include "support/gltf_test_assets.h"
#include "support/png_writer.h"
#include "support/test_support.h"
#include "tuner/asset_candidates.h"
#include "tuner/image_candidate_set.h"
#include "tuner/image_materials.h"
#include "tuner/tune.h"
#include "tuner/tune_input.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A smooth RGB gradient, far more pixels than a small grid on screen can show.
std::string smooth_png(int side) {
  std::vector<std::uint8_t> px(std::size_t(side) * side * 3);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      std::uint8_t* p = &px[(std::size_t(y) * side + x) * 3];
      p[0] = std::uint8_t(40 + 180 * x / side);
      p[1] = std::uint8_t(60 + 150 * y / side);
      p[2] = std::uint8_t(128 + 60 * std::sin(6.2831853 * (x + y) / side));
    }
  return jt::test::encode_png(std::uint32_t(side), std::uint32_t(side), 3, px);
}

// A gradient with a sharp-edged disc and thin stripes: detail that small copies lose, so the
// cheapest candidates fail and the answer lies inside the candidate set.
std::string detailed_png(int side) {
  std::vector<std::uint8_t> px(std::size_t(side) * side * 3);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      std::uint8_t* p = &px[(std::size_t(y) * side + x) * 3];
      const double dx = x - side * 0.5, dy = y - side * 0.5;
      const bool disc = dx * dx + dy * dy < side * side * 0.09;
      const bool stripe = (x / 2) % 4 == 0 && y < side / 3;
      p[0] = disc ? 230 : std::uint8_t(30 + 120 * x / side);
      p[1] = stripe ? 250 : disc ? 40 : std::uint8_t(50 + 100 * y / side);
      p[2] = disc ? 60 : 160;
    }
  return jt::test::encode_png(std::uint32_t(side), std::uint32_t(side), 3, px);
}

std::size_t sum_of(const json& images, const char* side) {
  std::size_t total = 0;
  for (const json& i : images) total += i[side]["bytes"].get<std::size_t>();
  return total;
}

TEST(ImageSearchCli, KeepLeavesEveryImageByteIdentical) {
  jt::test::TempDir dir;
  const auto a = jt::test::textured_grid_with_png(dir.path(), 8, smooth_png(256));
  const fs::path out = dir.file("kept.glb");
  const json r =
      jt::test::run_jodtune_json({"tune", a.path.string(), "--images", "keep", "--out", out.string(),
                                  "--json", "--quiet", "--best-effort", "--views", "2"});
  const jt::GltfAsset in = jt::read_gltf_asset(a.path.string()), written = jt::read_gltf_asset(out.string());
  ASSERT_EQ(written.images.size(), in.images.size());
  for (std::size_t i = 0; i < in.images.size(); ++i) {
    EXPECT_EQ(written.images[i].bytes, in.images[i].bytes);
    EXPECT_EQ(written.images[i].mime, in.images[i].mime);
  }
  const json& asset = r["asset"];
  ASSERT_EQ(asset["images"].size(), 1u);
  EXPECT_TRUE(asset["images"][0]["kept"].get<bool>());
  EXPECT_EQ(asset["image_bytes_in"], asset["image_bytes_out"]);
  EXPECT_EQ(asset["image_bytes_out"].get<std::size_t>(), in.image_bytes());
  EXPECT_EQ(r["parameters"]["images"]["mode"], "keep");
}

TEST(ImageSearchCli, AutoShrinksAnOversizedSmoothTextureAndTheWrittenFileIsWithinBudget) {
  jt::test::TempDir dir;
  const auto a = jt::test::textured_grid_with_png(dir.path(), 8, smooth_png(512));
  const fs::path out = dir.file("tuned.glb");
  const json r = jt::test::run_jodtune_json({"tune", a.path.string(), "--images", "auto", "--out",
                                             out.string(), "--json", "--quiet", "--views", "2"});
  const jt::GltfAsset in = jt::read_gltf_asset(a.path.string()), written = jt::read_gltf_asset(out.string());
  ASSERT_EQ(written.images.size(), 1u);
  EXPECT_LT(written.images[0].bytes.size(), in.images[0].bytes.size() / 4);
  EXPECT_LT(written.images[0].width * written.images[0].height, in.images[0].width * in.images[0].height);

  // The report's figures are the written file's, and add up.
  const json& asset = r["asset"];
  const json& image = asset["images"][0];
  EXPECT_FALSE(image["kept"].get<bool>());
  EXPECT_EQ(image["uses"], json::array({"baseColor:material 0"}));
  EXPECT_EQ(image["out"]["bytes"].get<std::size_t>(), written.images[0].bytes.size());
  EXPECT_EQ(image["out"]["mime_type"], written.images[0].mime);
  EXPECT_EQ(image["out"]["width"].get<std::uint32_t>(), written.images[0].width);
  EXPECT_EQ(image["in"]["bytes"].get<std::size_t>(), in.images[0].bytes.size());
  EXPECT_FALSE(image["reason"].get<std::string>().empty());
  EXPECT_EQ(asset["output_bytes"].get<std::size_t>(), fs::file_size(out));
  EXPECT_EQ(asset["image_bytes_in"].get<std::size_t>(), sum_of(asset["images"], "in"));
  EXPECT_EQ(asset["image_bytes_out"].get<std::size_t>(), sum_of(asset["images"], "out"));
  EXPECT_EQ(asset["image_bytes_out"].get<std::size_t>(), written.image_bytes());
  EXPECT_EQ(asset["geometry_bytes_out"].get<std::size_t>() + asset["image_bytes_out"].get<std::size_t>() +
                asset["other_bytes"].get<std::size_t>(),
            asset["output_bytes"].get<std::size_t>());
  EXPECT_LT(asset["output_bytes"].get<std::size_t>(),
            asset["image_search"]["keep_file_bytes"].get<std::size_t>());

  // Read back and rendered from the tune's views, the file is what the report promised.
  const json m = jt::test::run_jodtune_json(
      {"metric", a.path.string(), out.string(), "--metric", "cvvdp", "--views", "2", "--json"});
  const double jod = m["rendered_jod"].get<double>();
  EXPECT_GE(jod, -1.0);
  EXPECT_NEAR(jod, asset["image_search"]["rendered_jod"].get<double>(), 1e-9);
}

// One geometry candidate, one image, a few encoders and qualities: the search along the line
// against judging every candidate smaller than the original and taking the smallest file within
// budget.
TEST(ImageSearch, SmartPicksWhatJudgingEveryCandidatePicks) {
  jt::test::TempDir dir;
  const auto a = jt::test::textured_grid_with_png(dir.path(), 6, detailed_png(128));
  const jt::tuner::TuneInput input = jt::tuner::load_tune_input(a.path.string());
  jt::tuner::TuneOptions options;
  options.grid.ratios = {1.0};
  options.grid.qps = {14};
  options.grid.metric = jt::tuner::MetricChoice::Cvvdp;
  options.rendered.views = 2;
  options.images.encoders = {"webp", "jpeg"};
  options.images.qualities = {50, 90};
  const jt::tuner::TuneRun run =
      jt::tuner::tune(input.loaded.mesh, options, input.source(options.grid.attributes, options.grid.encode));
  ASSERT_TRUE(run.result.images);
  const jt::tuner::ImageSearchResult& smart = *run.result.images;

  const auto& source = dynamic_cast<const jt::tuner::AssetSource&>(run.grid->source());
  const jt::GltfAsset& asset = source.asset();
  const jt::codecs::ImageUse use = jt::codecs::image_uses(asset.doc)[0];
  std::vector<jt::tuner::ImageCandidate> all = jt::tuner::smaller_image_candidates(
      asset.images[0], use, jt::decode_image(asset.images[0].bytes, "test"), options.images, "test");
  ASSERT_GE(all.size(), 10u);
  jt::codecs::EncodeOptions encode = run.grid->options().encode;
  encode.qp = 14;
  const jt::codecs::Encoded geometry = source.encode(0, encode);
  jt::tuner::ImageMaterials materials(jt::render::load_materials(asset), "test");
  std::optional<std::size_t> best;
  std::size_t best_bytes = source.glb_bytes(0, encode, {});  // every image kept
  std::size_t passing = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const jt::render::Scene scene = jt::render::build_scene(
        asset, [&](std::size_t i) -> const jt::PrimitiveGeometry& { return geometry.primitives[i]; },
        materials.with({{0, std::to_string(k), &all[k].image.bytes}}));
    if (run.grid->rendered_scorer()->score_scene(scene).jod < -options.search.threshold) continue;
    ++passing;
    const jt::ImageReplacement replacement{all[k].image.bytes, all[k].image.mime};
    jt::ImageReplacements slots;
    slots.by_image = {&replacement};
    const std::size_t bytes = source.glb_bytes(0, encode, slots);
    if (bytes < best_bytes) {
      best_bytes = bytes;
      best = k;
    }
  }
  // A set where some candidates fail and some pass, so the test can tell a search from a guess.
  EXPECT_GT(passing, 0u);
  EXPECT_LT(passing, all.size());
  ASSERT_TRUE(best);
  EXPECT_EQ(smart.file_bytes, best_bytes);
  const jt::tuner::ImageOutcome& chosen = smart.images[0];
  ASSERT_FALSE(chosen.kept);
  EXPECT_EQ(chosen.encoder, jt::codecs::encoder_name(all[*best].encoder));
  EXPECT_EQ(chosen.quality, all[*best].quality);
  EXPECT_DOUBLE_EQ(chosen.scale, all[*best].scale);
  // Fewer renders than candidates: that is the point of the line.
  EXPECT_LT(smart.judged, all.size() / 2);
}

}  // namespace
