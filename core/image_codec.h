// Decoding the images glTF assets carry (PNG, JPEG, WebP, AVIF) into 8-bit pixels, and writing 8-bit
// PNGs, through the system libraries (libpng, libjpeg-turbo, libwebp, libheif). Colour values are passed
// through as stored: no gamma, ICC or colour-space conversion is applied, because glTF defines base-colour
// textures as sRGB-encoded and data textures (normal, metallic-roughness) as linear, and the caller
// knows which one it has.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace jt {

// Rows from the top, `channels` interleaved bytes per pixel: 1 gray, 2 gray + alpha, 3 RGB, 4 RGBA.
struct Image8 {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;  // width * height * channels

  const std::uint8_t* at(int x, int y) const {
    return pixels.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels);
  }
};

// Decodes a PNG (1/2/4/8/16-bit gray, gray + alpha, RGB, RGBA, palette; 16-bit samples are rounded
// to 8 bits, palettes expand to RGB, or RGBA when the palette has transparency), a baseline or
// progressive JPEG (gray or RGB), a WebP or an AVIF (RGB, or RGBA when it has alpha), chosen by the leading
// bytes. `name` labels the messages ("Duck.glb: image 0"). Throws MeshIoError with one line
// "<name>: <what is wrong>" on anything else (KTX2 included), on a damaged stream, and on sizes the
// bytes could not back (so a forged header cannot make it allocate gigabytes).
Image8 decode_image(std::string_view bytes, const std::string& name);

// read_file_bytes, then decode_image with the path as the name.
Image8 read_image_file(const std::string& path);

// Writes an 8-bit gray (1), gray + alpha (2), RGB (3) or RGBA (4) PNG through
// write_file_atomically, so a failure leaves no partial file. Throws MeshIoError naming the path.
void write_png(const std::string& path, const Image8& image);
// The same PNG as bytes in memory.
std::string encode_png(const Image8& image, const std::string& name);

}  // namespace jt
