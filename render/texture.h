// Decoded glTF textures and their sampling as WebGL samples them for three.js: bilinear within a
// level, with the sampler's wrap modes, and mipmapped (trilinear) where the surface minifies the
// texture. Mipmaps matter to the judge: a texture shown smaller than its texels is averaged by the
// viewer's GPU, so a smaller candidate image that looks the same there must not be scored as
// damage because the full-size original would alias.
// Specification: OpenGL ES 3.0 §3.8.10 (level of detail, LINEAR_MIPMAP_LINEAR), §3.8.9 mipmap
// generation; glTF 2.0 §5.26 samplers.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "core/image_codec.h"

namespace jt::render {

// glTF sampler wrap modes (glTF 2.0 §5.26).
enum class Wrap : int { Repeat = 10497, ClampToEdge = 33071, MirroredRepeat = 33648 };

// One mipmap level: 8-bit RGBA, rows from the top.
struct MipLevel {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

// An image expanded to 8-bit RGBA once, so that every fetch reads four bytes the same way.
struct TextureImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // level 0
  // Levels 1 .. down to 1x1, as generateMipmap makes them for each way the image is used: sRGB
  // textures averaged in linear light and stored sRGB-encoded (WebGL 2's SRGB8_ALPHA8, which
  // three.js uses for colour textures), data textures averaged as stored. Empty until
  // build_mipmaps.
  std::vector<MipLevel> srgb_mips, linear_mips;
};
TextureImage to_rgba(const Image8& image);

// Fills image.srgb_mips (srgb) or image.linear_mips: each level half the one above (rounded down,
// at least 1), each texel the mean of the 2x2 texels above it (the last row or column repeated
// where a side is odd). Alpha is averaged as stored.
void build_mipmaps(TextureImage& image, bool srgb);
// The chains `model` has (the uses load_materials found for it), built for `image`: a replacement
// image is then minified as the one it replaces.
void build_mipmaps_like(TextureImage& image, const TextureImage& model);

// One glTF texture as a material uses it: which image, how it wraps, which (transformed) UV set.
struct TextureRef {
  int image = -1;  // index into MaterialSet::images; -1: no texture
  Wrap wrap_s = Wrap::Repeat, wrap_t = Wrap::Repeat;
  int texcoord = 0;  // TEXCOORD_n (after KHR_texture_transform's own texCoord override)
  // The sampler's minFilter is absent (three.js then uses LINEAR_MIPMAP_LINEAR) or one of the
  // *_MIPMAP_* filters; false for NEAREST or LINEAR, which read level 0 only.
  bool mipmaps = true;
  // KHR_texture_transform as the 2x3 matrix T * R * S applied to (u, v, 1); identity when absent.
  std::array<float, 6> transform = {1, 0, 0, 0, 1, 0};
  bool valid() const { return image >= 0; }
  Eigen::Vector2f apply(float u, float v) const {
    return {transform[0] * u + transform[1] * v + transform[2],
            transform[3] * u + transform[4] * v + transform[5]};
  }
};

// sRGB-encoded byte -> linear value (IEC 61966-2-1), tabulated because every base-colour fetch
// needs four of them.
const std::array<float, 256>& srgb_to_linear_table();
float linear_to_srgb(float linear);   // clamped to [0, 1] first
float srgb_to_linear(float encoded);  // clamped to [0, 1] first

// Bilinear RGBA in [0, 1] at (u, v) (glTF convention: (0, 0) is the image's top-left corner, texel
// centres at half-integers). With `srgb` the texels are decoded to linear before they are
// filtered, as a GPU does for sRGB textures.
Eigen::Vector4f sample_bilinear(const TextureImage& image, Wrap wrap_s, Wrap wrap_t, float u, float v,
                                bool srgb);

// How far the texture coordinates move from one pixel to the next, right (dx) and down (dy): the
// pixel's footprint on the texture, which sets the mipmap level.
struct UvFootprint {
  Eigen::Vector2f dx = Eigen::Vector2f::Zero(), dy = Eigen::Vector2f::Zero();
};

// rho^2: the square of the longer of the footprint's two sides measured in level-0 texels of `image`
// (infinite or NaN for a footprint that is).
float footprint_texels_squared(const TextureImage& image, const UvFootprint& footprint);

// The texture as a GPU samples it for a pixel with this footprint: the level of detail is
// lambda = log2(rho), rho the longer of the footprint's two sides measured in level-0 texels
// (isotropic: three.js leaves a texture's anisotropy at 1); lambda <= 0 (magnified) or a sampler
// without mipmaps reads level 0 bilinearly; otherwise levels floor(lambda) and the next are read
// bilinearly and blended by lambda's fraction (LINEAR_MIPMAP_LINEAR), lambda clamped to the last
// level. Uses the level chain build_mipmaps made for `srgb`; level 0 only when it has none.
Eigen::Vector4f sample_texture(const TextureImage& image, const TextureRef& ref, const Eigen::Vector2f& uv,
                               const UvFootprint& footprint, bool srgb);

}  // namespace jt::render
