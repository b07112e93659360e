// The size and kind of a glTF image from its header bytes alone, so textures can be checked and
// described without decoding them. Formats read: PNG (W3C PNG specification, 3rd edition),
// JPEG (ITU-T T.81 / ISO/IEC 10918-1, annex B), WebP (RIFF container per RFC 9649; VP8 key frame
// header per RFC 6386 section 9.1; VP8L header per the WebP Lossless Bitstream Specification),
// KTX2 (Khronos KTX File Format Specification, version 2), AVIF (AV1 Image File Format; its boxes
// parsed by libheif, core/avif_image.h).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace jt {

// The longest side an image may claim: what the decoders (core/image_codec.h) accept, and twice
// what WebGL 2 guarantees. A header claiming more is refused when the asset is read, so a
// 100000 x 100000 "image bomb" never reaches a decoder.
inline constexpr std::uint32_t kMaxImageSide = 32768;

struct ImageInfo {
  std::string mime;  // "image/png", "image/jpeg", "image/webp", "image/avif" or "image/ktx2", from the bytes
  std::uint32_t width = 0, height = 0;
};

// Reads the width and height from a PNG, JPEG, WebP, AVIF or KTX2 header, every read bounds-checked.
// `declared_mime` is the glTF image's mimeType ("" when none was given); when given, it must match
// the bytes. `name` labels the messages and usually says which image it is ("Duck.glb: image 0").
// Throws MeshIoError with a one-line what() "<name>: <what is wrong>", e.g.
// "Duck.glb: image 0: declared image/png but the bytes are a JPEG".
ImageInfo read_image_info(std::string_view bytes, const std::string& declared_mime, const std::string& name);

}  // namespace jt
