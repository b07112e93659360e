// PNG (W3C PNG specification, 3rd edition, sections 5 and 11.2), zlib (RFC 1950) and deflate
// stored blocks (RFC 1951 section 3.2.4).
#include "support/png_writer.h"

#include <algorithm>
#include <stdexcept>

#include "core/crc32.h"

namespace jt::test {
namespace {

void put_be32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 0xFF);
}

void put_chunk(std::string& out, const char* type, const std::string& data) {
  put_be32(out, static_cast<std::uint32_t>(data.size()));
  const std::string typed = std::string(type, 4) + data;
  out += typed;
  put_be32(out, jt::crc32(typed));
}

// A zlib stream whose deflate data is stored blocks only: no compression, but every decoder
// accepts it, and the bytes are exactly predictable.
std::string zlib_stored(const std::string& raw) {
  std::string out;
  // CMF 0x78: deflate, 32 KiB window. FLG 0x01: no dictionary, level 0, and (0x78 << 8 | 0x01) is a
  // multiple of 31 as the header check requires.
  out += '\x78';
  out += '\x01';
  constexpr std::size_t kMaxBlock = 65535;  // LEN is 16 bits
  std::size_t pos = 0;
  do {
    const std::size_t n = std::min(kMaxBlock, raw.size() - pos);
    const bool last = pos + n == raw.size();
    out += static_cast<char>(last ? 1 : 0);  // BFINAL, BTYPE 00; the rest of the byte pads to a boundary
    const std::uint16_t len = static_cast<std::uint16_t>(n), nlen = static_cast<std::uint16_t>(~len);
    out += static_cast<char>(len & 0xFF);
    out += static_cast<char>(len >> 8);
    out += static_cast<char>(nlen & 0xFF);
    out += static_cast<char>(nlen >> 8);
    out.append(raw, pos, n);
    pos += n;
  } while (pos < raw.size());
  put_be32(out, adler32(raw));
  return out;
}

}  // namespace

std::uint32_t adler32(const std::string& bytes) {
  constexpr std::uint32_t kMod = 65521;
  std::uint32_t a = 1, b = 0;
  for (const char c : bytes) {
    a = (a + static_cast<unsigned char>(c)) % kMod;
    b = (b + a) % kMod;
  }
  return b << 16 | a;
}

std::string encode_png(std::uint32_t width, std::uint32_t height, int channels,
                       const std::vector<std::uint8_t>& pixels) {
  if (channels != 3 && channels != 4) throw std::invalid_argument("encode_png: channels must be 3 or 4");
  if (width == 0 || height == 0) throw std::invalid_argument("encode_png: zero width or height");
  const std::size_t row = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  if (pixels.size() != row * height)
    throw std::invalid_argument("encode_png: pixel count does not match the size");

  std::string ihdr;
  put_be32(ihdr, width);
  put_be32(ihdr, height);
  ihdr += '\x08';                                    // bit depth
  ihdr += static_cast<char>(channels == 3 ? 2 : 6);  // colour type: truecolour, truecolour with alpha
  ihdr += std::string(3, '\0');  // compression, filter, interlace: the only defined / none

  // Each scanline starts with its filter type; 0 (None) leaves the bytes as they are.
  std::string raw;
  raw.reserve((row + 1) * height);
  for (std::uint32_t y = 0; y < height; ++y) {
    raw += '\0';
    raw.append(reinterpret_cast<const char*>(pixels.data()) + y * row, row);
  }

  std::string out("\x89PNG\r\n\x1A\n", 8);
  put_chunk(out, "IHDR", ihdr);
  put_chunk(out, "IDAT", zlib_stored(raw));
  put_chunk(out, "IEND", "");
  return out;
}

std::vector<std::uint8_t> checkerboard_rgb(std::uint32_t width, std::uint32_t height, std::uint32_t cell,
                                           const std::uint8_t (&a)[3], const std::uint8_t (&b)[3]) {
  if (cell == 0) throw std::invalid_argument("checkerboard_rgb: zero cell size");
  std::vector<std::uint8_t> px;
  px.reserve(static_cast<std::size_t>(width) * height * 3);
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x) {
      const auto& c = ((x / cell + y / cell) % 2 == 0) ? a : b;
      px.insert(px.end(), c, c + 3);
    }
  return px;
}

}  // namespace jt::test
