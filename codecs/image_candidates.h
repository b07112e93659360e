// Smaller or re-encoded copies of a glTF image, made with libvips as a viewer would need them: the
// size scaled with Lanczos3 in the space the image's use is defined in, then encoded as PNG
// (lossless, or palette-quantized by libimagequant), JPEG, WebP (lossy or lossless) or AVIF.
// Resampling (codecs/image_candidates.cpp says how per use): sRGB colour in linear light with
// premultiplied alpha, normal maps as vectors renormalized to unit length, linear data as stored.
// The same input gives the same bytes on every run.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "codecs/image_uses.h"
#include "core/image_codec.h"

namespace jt::codecs {

enum class ImageEncoder {
  PngLossless,   // quality ignored
  PngPalette,    // up to 256 colours; quality is libimagequant's (0-100)
  Jpeg,          // quality 1-100
  WebpLossy,     // quality 1-100
  WebpLossless,  // quality ignored
  Avif,          // AV1 in HEIF, quality 1-100; only where avif_available()
};

const char* encoder_name(
    ImageEncoder encoder);  // "png", "png-palette", "jpeg", "webp", "webp-lossless", "avif"

// Whether libvips here has a heif module with an AV1 encoder (tried once, by encoding a small image).
bool avif_available();

// Why `encoder` may not carry an image used as `use` ("" when it may):
//  - JPEG has no alpha channel, so not where a use reads alpha the image has (`image_has_alpha`;
//    true when not known);
//  - lossy WebP always codes chroma at half resolution (4:2:0; its "sharp YUV" only chooses the
//    subsampled values better), which bends a normal map's vectors and mixes the independent
//    channels of linear data: it is offered for colour only (JPEG and AVIF code normal and data
//    images at full chroma resolution instead, and the lossless encoders keep them exactly);
//  - AVIF where avif_available() is false.
std::string encoder_refusal(const ImageUse& use, ImageEncoder encoder, bool image_has_alpha = true);

struct EncodedImage {
  std::string bytes;
  std::string mime;  // image/png, image/jpeg, image/webp or image/avif
  std::uint32_t width = 0, height = 0;
};

// Decodes `bytes` (core/image_codec.h), scales both sides by `scale` (0 < scale <= 1; each side
// round(side * scale), at least 1 pixel) and encodes. The alpha channel is kept only when
// use.alpha; an image whose colour channels are all equal is written grey. `name` labels errors
// ("Duck.glb: image 0"). Throws MeshIoError naming it when the bytes cannot be decoded or libvips
// fails, std::invalid_argument on a scale out of range or an encoder encoder_refusal refuses.
EncodedImage encode_image_candidate(std::string_view bytes, const ImageUse& use, double scale,
                                    ImageEncoder encoder, int quality, const std::string& name);
// The same from pixels already decoded (to decode once for many candidates).
EncodedImage encode_image_candidate(const Image8& decoded, const ImageUse& use, double scale,
                                    ImageEncoder encoder, int quality, const std::string& name);

// The two steps of that, for encoding one scale with many encoders and qualities: the pixels
// resampled for the use (8-bit, colour bands then alpha where kept) once, then each encoding of
// them. encode_resampled(resample_image_candidate(d, use, s, n), e, q, n) is exactly
// encode_image_candidate(d, use, s, e, q, n), byte for byte. Same errors.
struct ResampledImage {
  Image8 pixels;
  ImageUse use;                      // as given (for encoder_refusal)
  ImageKind kind = ImageKind::Data;  // as resampled (a grey "normal map" is data)
  bool source_alpha = false;         // the decoded image has an alpha channel (for encoder_refusal)
};
ResampledImage resample_image_candidate(const Image8& decoded, const ImageUse& use, double scale,
                                        const std::string& name);
EncodedImage encode_resampled(const ResampledImage& resampled, ImageEncoder encoder, int quality,
                              const std::string& name);

}  // namespace jt::codecs
