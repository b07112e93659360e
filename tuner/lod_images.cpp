#include "tuner/lod_images.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "codecs/image_candidates.h"
#include "codecs/image_uses.h"
#include "tuner/asset_report.h"
#include "tuner/image_materials.h"
#include "tuner/image_search.h"

namespace jt::tuner {

namespace {

// A resized copy smaller than this fraction of a side is worth writing; closer to 1 the saving is
// within what re-encoding adds or takes away.
constexpr double kLargestUsefulScale = 0.9;

// The encoder that keeps an image in its own format (so the level needs no texture extension the
// input did not use): PNG and WebP losslessly where the input may be lossless, JPEG and lossy
// WebP at a high quality; the render at the swap distance judges what the re-encoding costs.
struct SameFormat {
  codecs::ImageEncoder encoder;
  int quality = 0;
};
std::optional<SameFormat> same_format(const std::string& mime, const codecs::ImageUse& use) {
  if (mime == "image/png") return SameFormat{codecs::ImageEncoder::PngLossless, 0};
  if (mime == "image/jpeg") return SameFormat{codecs::ImageEncoder::Jpeg, 90};
  if (mime == "image/webp")
    return codecs::encoder_refusal(use, codecs::ImageEncoder::WebpLossy).empty()
               ? SameFormat{codecs::ImageEncoder::WebpLossy, 90}
               : SameFormat{codecs::ImageEncoder::WebpLossless, 0};
  if (mime == "image/avif" && codecs::avif_available()) return SameFormat{codecs::ImageEncoder::Avif, 90};
  return std::nullopt;
}

std::vector<render::TexelReads> reads_over_views(const render::Scene& scene,
                                                 const std::vector<render::Camera>& cameras,
                                                 std::size_t images) {
  std::vector<render::TexelReads> reads(images);
  for (const render::Camera& cam : cameras) {
    const std::vector<render::TexelReads> view = render::texel_reads(scene, cam);
    for (std::size_t i = 0; i < images && i < view.size(); ++i) reads[i].add(view[i]);
  }
  return reads;
}

}  // namespace

ImageReplacements LevelImages::slots() const { return replacement_slots(replacements); }

bool LevelImages::any_replaced() const { return jt::any_replaced(replacements); }

LevelImages size_level_images(const GltfAsset& asset, const RenderedScorer& base,
                              const codecs::Encoded& level, double swap_distance,
                              std::shared_ptr<const render::Scene> against, double budget, double kept_jod) {
  LevelImages out;
  out.images = kept_images(asset, "");
  out.replacements.resize(asset.images.size());
  out.reads.resize(asset.images.size());
  if (asset.images.empty()) return out;
  const std::unique_ptr<RenderedScorer> at_swap = base.at_distance(swap_distance, std::move(against));
  render::Scene scene = at_swap->candidate_scene(level);
  out.reads = reads_over_views(scene, at_swap->cameras(), asset.images.size());

  // Each image's smallest useful scale: 1 / rho_q.
  const std::vector<codecs::ImageUse> uses = codecs::image_uses(asset.doc);
  std::vector<double> scale(asset.images.size(), 1.0);
  std::vector<std::optional<SameFormat>> format(asset.images.size());
  for (std::size_t i = 0; i < asset.images.size(); ++i) {
    ImageOutcome& o = out.images[i];
    const render::TexelReads& reads = out.reads[i];
    const double rho = reads.quantile(kFinerReads);
    format[i] = i < uses.size() ? same_format(asset.images[i].mime, uses[i]) : std::nullopt;
    if (i >= uses.size() || !uses[i].used())
      o.reason = "kept: no material uses it";
    else if (reads.pixels == 0)
      o.reason = "kept: no view reads it at the swap distance";
    else if (reads.unfiltered > 0)
      o.reason = "kept: its sampler has no mipmaps, so level 0 is read at any distance";
    else if (1.0 / rho > kLargestUsefulScale)
      o.reason = "kept: read at its full resolution at the swap distance";
    else if (!format[i])
      o.reason = "kept: " + asset.images[i].mime + " is not re-encoded here";
    else
      scale[i] = 1.0 / rho;
  }

  // Encode at the scales, judge, and double the scales that are below 1 until the level holds.
  ImageMaterials materials(scene.materials, asset.name);
  const std::string name = asset.name.empty() ? std::string("asset") : asset.name;
  for (int attempt = 0;; ++attempt) {
    std::vector<ImageMaterials::Swap> swaps;
    for (std::size_t i = 0; i < asset.images.size(); ++i) {
      out.replacements[i] = {};
      if (!(scale[i] < 1.0)) continue;
      const codecs::EncodedImage e =
          codecs::encode_image_candidate(asset.images[i].bytes, uses[i], scale[i], format[i]->encoder,
                                         format[i]->quality, name + ": image " + std::to_string(i));
      ImageOutcome& o = out.images[i];
      if (e.bytes.size() >= asset.images[i].bytes.size()) {
        o.reason = "kept: the resized copy is not smaller";
        scale[i] = 1.0;
        continue;
      }
      out.replacements[i] = {e.bytes, e.mime};
      o.kept = false;
      o.out = {e.width, e.height, e.mime, e.bytes.size()};
      o.encoder = codecs::encoder_name(format[i]->encoder);
      o.quality = format[i]->quality;
      o.scale = scale[i];
      o.reason = attempt == 0 ? "resized to the texels read at the swap distance"
                              : "resized to the texels read at the swap distance, then enlarged x" +
                                    std::to_string(1 << attempt) + " to hold the level's budget";
      swaps.push_back(
          {i, std::to_string(e.width) + "x" + std::to_string(e.height), &out.replacements[i].bytes});
    }
    if (swaps.empty()) break;
    scene.materials = materials.with(swaps);
    const RenderedScore score = at_swap->score_scene(scene);
    ++out.judged;
    out.rendered_jod = score.jod;
    if (score.jod >= std::min(-budget, kept_jod - kOverBudgetSlack)) break;
    for (std::size_t i = 0; i < asset.images.size(); ++i) {
      if (!(scale[i] < 1.0)) continue;
      scale[i] = std::min(1.0, 2.0 * scale[i]);
      if (!(scale[i] < 1.0)) out.images[i].reason = "kept: no smaller copy holds the level's budget";
    }
  }
  for (std::size_t i = 0; i < asset.images.size(); ++i)
    if (out.replacements[i].bytes.empty()) {
      ImageOutcome& o = out.images[i];
      o.kept = true;
      o.out = o.in;
      o.encoder.clear();
      o.quality = 0;
      o.scale = 1.0;
    }
  if (!out.any_replaced()) out.rendered_jod.reset();
  return out;
}

nlohmann::json level_images_json(const LevelImages& images) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t k = 0; k < images.images.size(); ++k) {
    nlohmann::json j = image_outcome_json(images.images[k]);
    const render::TexelReads& reads = images.reads[k];
    auto finite = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    j["texels_per_pixel"] = {{"finest", finite(reads.finest)},
                             {"at_quantile", finite(reads.quantile(kFinerReads))},
                             {"quantile", kFinerReads},
                             {"median", finite(reads.quantile(0.5))},
                             {"pixels", reads.pixels}};
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace jt::tuner
