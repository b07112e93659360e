// AVIF images (AV1 Image File Format, AOM 2019, on ISO/IEC 23008-12 HEIF and ISO/IEC 14496-12 boxes)
// read through libheif, which parses the boxes and decodes the AV1 payload: the size from the
// primary item's properties, and the pixels as 8-bit RGB or RGBA, as a viewer shows them
// (EXT_texture_avif textures).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/image_codec.h"

namespace jt {

// True when the bytes start with an ISO BMFF 'ftyp' box naming the 'avif' brand (major or
// compatible), which is what EXT_texture_avif images must be.
bool is_avif(std::string_view bytes);

// The primary image's width and height, from the header alone. Throws MeshIoError
// "<name>: AVIF: <what is wrong>" when libheif cannot read it.
void read_avif_size(std::string_view bytes, const std::string& name, std::uint32_t& width,
                    std::uint32_t& height);

// The primary image as 8-bit RGB, or RGBA when it has an alpha plane (deeper samples rounded to 8
// bits). Sides beyond kMaxImageSide and sizes the bytes could not back are refused before decoding.
Image8 decode_avif(std::string_view bytes, const std::string& name);

}  // namespace jt
