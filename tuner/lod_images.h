// Images sized for the distances each level of detail is shown from. A level is on screen from its
// swap distance outwards, where the object is smaller than at any nearer distance, so its textures
// are read through coarser mipmap levels: the renderer says how finely each image is read there
// (render::texel_reads over the table's views: rho, level-0 texels per pixel). A pixel with
// footprint rho reads the original through mipmap level log2(rho), an average of the image at
// 1/rho of its size; the image resized by s (Lanczos3, in the space its use is defined in:
// codecs/image_candidates.h) gives it the same detail wherever rho >= 1/s, and less only where
// rho < 1/s. So s = 1/rho_q, rho_q the footprint below which kFinerReads of the image's reads lie:
// all other pixels get every texel they averaged before. (The smallest footprint alone would let
// a few pixels decide, e.g. where a UV map squeezes many triangles into few texels; the render
// decides whether those few are seen.) Whatever the budget would allow, a level gets no more texels
// than that. Each resized level is then judged on the render at its swap distance against its
// swap's reference (the original, or the previous level for the step criterion, drawn with its
// images as read); where it falls outside the level's budget (or, for a level that misses its
// budget already, more than kOverBudgetSlack below its JOD with the images as read) the scale is doubled
// until it holds, or the images are kept.
//
// Level 0 keeps its images: it is on screen from point-blank range. An image no view reads at the
// swap distance is kept too (it may be an alternative for viewers without a texture extension, or
// hidden from the table's views only), as is one read at about its full resolution, through a
// sampler without mipmaps, or whose resized copy is not smaller.
#pragma once

#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "core/gltf_image_replacement.h"
#include "tuner/image_outcome.h"
#include "tuner/rendered_scorer.h"

namespace jt::tuner {

// The share of an image's reads at a swap distance that may be given fewer texels than they
// averaged from the original.
inline constexpr double kFinerReads = 0.01;
// A level that misses its budget with its images as read (the farthest distance searched did not
// reach it) may lose this much more JOD to its resized images: about ColorVideoVDP's own
// run-to-run spread between renders that differ in texture filtering alone.
inline constexpr double kOverBudgetSlack = 0.1;

struct LevelImages {
  std::vector<ImageOutcome> images;            // one per asset image
  std::vector<ImageReplacement> replacements;  // one per asset image; empty bytes: kept
  std::vector<render::TexelReads> reads;       // per image, over the views at the swap distance
  std::optional<double> rendered_jod;          // the level with its images, at its swap distance
  std::size_t judged = 0;                      // renders spent
  ImageReplacements slots() const;
  bool any_replaced() const;
};

// The images of `asset` for one level shown from `swap_distance` onwards. `base` is a scorer on that
// asset (any distance: its views, display and framing are used); `level` is the level's candidate
// as the renderer draws it (Encoded::primitives); `against`, when set, the scene the swap was
// judged against (the previous level, step criterion), else the original. `budget` is the level's
// (JOD >= -budget); `kept_jod` its JOD there with every image as read. Throws MeshIoError naming the asset
// when an image cannot be decoded.
LevelImages size_level_images(const GltfAsset& asset, const RenderedScorer& base,
                              const codecs::Encoded& level, double swap_distance,
                              std::shared_ptr<const render::Scene> against, double budget, double kept_jod);

// [{image, uses, in, out, kept, encoder, quality, scale, ..., reason, texels_per_pixel: {finest, at_quantile,
//   median}}]
nlohmann::json level_images_json(const LevelImages& images);

}  // namespace jt::tuner
