// The candidates of one glTF image for the image search: every allowed scale x encoder x quality
// (tuner/image_options.h), each scale resampled once and encoded by every encoder in parallel, a
// series of one encoder and quality stopping at the first scale where it is no smaller than the
// original; each candidate given a cheap image-space score (PSNR of its pixels magnified back to the
// original's size, bilinearly as the renderer samples), and reduced to the candidates no cheaper
// one beats on that score. The rendered JOD then only needs judging along that one line, which
// runs from the cheapest candidate to the original itself.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "codecs/image_candidates.h"
#include "codecs/image_uses.h"
#include "core/gltf_asset.h"
#include "core/image_codec.h"
#include "tuner/image_options.h"

namespace jt::tuner {

struct ImageCandidate {
  bool keep = false;  // the original bytes, as read
  codecs::ImageEncoder encoder = codecs::ImageEncoder::PngLossless;
  int quality = 0;  // 0 for the lossless encoders
  double scale = 1.0;
  codecs::EncodedImage image;  // empty for keep
  std::size_t bytes = 0;
  double psnr = std::numeric_limits<double>::infinity();  // against the original's pixels
  std::string describe() const;                           // "webp q80 at 0.50 (256x256)", "kept"
};

struct ImageCandidateSet {
  std::size_t image = 0;
  codecs::ImageUse use;
  bool has_alpha = false;  // some texel's alpha is below 255
  // Ascending in bytes and in PSNR; the last is the original (keep). Every candidate is smaller
  // than the original, so no choice can grow the image.
  std::vector<ImageCandidate> line;
  std::size_t encoded = 0;  // candidates encoded (before the reduction)
  double seconds = 0;
};

// Every allowed candidate smaller than the original, cheapest first, each with its PSNR: the whole
// set the line is reduced from (an exhaustive search judges all of them). `encoded` (optional)
// receives how many were encoded.
std::vector<ImageCandidate> smaller_image_candidates(const AssetImage& image, const codecs::ImageUse& use,
                                                     const Image8& decoded, const ImageSearchOptions& options,
                                                     const std::string& name, std::size_t* encoded = nullptr);

// `decoded` is asset.images[index] decoded; `name` labels errors ("Duck.glb: image 0").
ImageCandidateSet image_candidate_set(const AssetImage& image, std::size_t index, const codecs::ImageUse& use,
                                      const Image8& decoded, const ImageSearchOptions& options,
                                      const std::string& name);

// PSNR (dB, 8-bit peak) of `candidate` against `original` after magnifying it bilinearly to the
// original's size, over R, G, B (grey counts as R = G = B) and, with `alpha`, A; infinity when equal.
double magnified_psnr(const Image8& original, const Image8& candidate, bool alpha);

}  // namespace jt::tuner
