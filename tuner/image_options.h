// What `tune --images` may do to a glTF asset's images: keep them byte for byte, or search smaller
// and re-encoded copies under the same rendered-JOD budget as the geometry (tuner/image_search.h).
#pragma once

#include <string>
#include <vector>

#include "codecs/image_candidates.h"

namespace jt::tuner {

enum class ImageMode { Keep, Auto };
ImageMode parse_image_mode(const std::string& name);  // "keep" | "auto"
std::string to_string(ImageMode mode);

struct ImageSearchOptions {
  ImageMode mode = ImageMode::Auto;
  // The formats candidates may be written in: "webp" (lossy for colour, lossless for every use),
  // "jpeg", "png" (lossless), "png-palette" (colour only), "avif". The default leaves AVIF out:
  // Babylon.js and the Khronos sample viewer do not read EXT_texture_avif, and it encodes slowly.
  std::vector<std::string> encoders = {"webp", "jpeg", "png"};
  // Keep the original PNG/JPEG as the textures' core source beside a WebP/AVIF choice, for viewers
  // without the extension (the file then holds both; candidates are ranked by the new image's bytes).
  bool fallback = false;
  // Each side is scaled by 1, 1/sqrt(2), 1/2, ... while the shorter side keeps at least min_side
  // pixels (an image smaller than that is only re-encoded).
  int min_side = 16;
  std::vector<int> qualities = {50, 65, 80, 90};
};

// "webp,jpeg" -> {"webp", "jpeg"}; throws std::invalid_argument naming a value that is not an
// encoder, and on an empty list.
std::vector<std::string> parse_image_encoders(const std::string& list);
std::string format_image_encoders(const std::vector<std::string>& encoders);

// The scales of an image of `width` x `height` under `options` (1 first, descending).
std::vector<double> image_scales(std::uint32_t width, std::uint32_t height, int min_side);

// The encoders `names` stand for, each with whether it takes a quality. Throws std::invalid_argument
// when "avif" is asked for and libvips here cannot write it.
struct EncoderChoice {
  codecs::ImageEncoder encoder;
  bool lossy = false;
};
std::vector<EncoderChoice> encoder_choices(const std::vector<std::string>& names);

}  // namespace jt::tuner
