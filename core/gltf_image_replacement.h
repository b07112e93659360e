// Replacing a glTF document's images, in its JSON: which image each texture names, where the new
// bytes go, and which texture-format extensions the result uses and requires. The writer
// (core/gltf_writer.h) lays the bytes out. Specification: glTF 2.0 §3.8 (images: bufferView with
// mimeType, or uri), EXT_texture_webp and EXT_texture_avif (the texture's extension object names the
// image; a texture without a core `source` needs the extension in extensionsRequired).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/gltf_asset.h"

namespace jt {

// A new image for asset.images[i]: its bytes and their MIME type (image/png, image/jpeg, image/webp
// or image/avif; codecs/image_candidates.h makes them).
struct ImageReplacement {
  std::string bytes;
  std::string mime;
};

struct ImageReplacements {
  // by_image[i] replaces asset.images[i] (nullptr keeps it); empty (the default) replaces none, and
  // the file is written exactly as without this argument.
  std::vector<const ImageReplacement*> by_image;
  // A PNG or JPEG replacement takes the image's place (bytes and mimeType). A WebP or AVIF one, with
  // fallback false (the default, the smaller file), also takes the image's place: the textures that
  // showed it name it through EXT_texture_webp / EXT_texture_avif only, and the extension is
  // required (viewers without it cannot open the file). With fallback true the original image stays
  // as the textures' core `source`, the new one is appended to the images and named by the
  // extension, which is then only used.
  bool fallback = false;
};

// One ImageReplacement per image, empty bytes for an image kept: whether any is replaced, and the
// writer's view of them (empty, replacing none, when none is).
bool any_replaced(const std::vector<ImageReplacement>& per_image);
ImageReplacements replacement_slots(const std::vector<ImageReplacement>& per_image, bool fallback = false);

// What the writer does with each image of the output document.
struct ImagePlan {
  // One per output image (the input's, then any appended fallback alternatives): the bytes to
  // write, or nullptr for the image as read.
  std::vector<const ImageReplacement*> bytes_of;
  std::vector<std::size_t> origin;  // the input image each stands for (names written files)
  bool any = false;                 // some image is replaced
};

// Rewrites `out`'s images and textures for `replacements` (see ImageReplacements) and returns where
// each image's bytes come from. `images` are the input's. With fallback, only a PNG or JPEG image
// gets an appended alternative (an image already WebP or AVIF is replaced in place). Throws
// std::invalid_argument on a slot count that is not 0 or images.size(), or a MIME type other than
// PNG, JPEG, WebP or AVIF.
ImagePlan plan_image_replacements(nlohmann::json& out, const std::vector<AssetImage>& images,
                                  const ImageReplacements& replacements);

// Lists EXT_texture_webp and EXT_texture_avif in `out`'s extensionsUsed exactly when a texture uses
// them, and in extensionsRequired when some such texture has no core `source` (or the input
// already required it).
void list_texture_format_extensions(nlohmann::json& out, const nlohmann::json& input);

// The file extension for a MIME type: ".png", ".jpg", ".webp" or ".avif".
const char* image_file_extension(const std::string& mime);

}  // namespace jt
