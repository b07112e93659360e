// A minimal PNG encoder for test images (W3C PNG specification, 3rd edition; zlib stream per
// RFC 1950; deflate stored blocks per RFC 1951 section 3.2.4). Pixels are stored uncompressed:
// test textures are small, and stored blocks keep the encoder simple enough to trust.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace jt::test {

// An 8-bit RGB (channels 3) or RGBA (channels 4) PNG of `pixels`, row by row from the top,
// width * height * channels bytes. Throws std::invalid_argument on a size mismatch, zero size or
// another channel count.
std::string encode_png(std::uint32_t width, std::uint32_t height, int channels,
                       const std::vector<std::uint8_t>& pixels);

// RGB pixels of a checkerboard of `cell`-pixel squares alternating `a` and `b` (each {r, g, b}),
// starting with `a` in the top-left corner.
std::vector<std::uint8_t> checkerboard_rgb(std::uint32_t width, std::uint32_t height, std::uint32_t cell,
                                           const std::uint8_t (&a)[3], const std::uint8_t (&b)[3]);

// Adler-32 (RFC 1950 section 8.2), the checksum that ends a zlib stream.
std::uint32_t adler32(const std::string& bytes);

}  // namespace jt::test
