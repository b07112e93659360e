// Image headers: PNG (W3C PNG specification, 3rd edition, sections 5.2-5.4 and 11.2.1), JPEG
// (ITU-T T.81 annex B: markers, segment lengths, frame header B.2.2), WebP (RFC 9649: RIFF header,
// simple and extended formats; VP8 frame header per RFC 6386 sections 9.1 and 19.1; VP8L header per
// the WebP Lossless Bitstream Specification section 3), KTX2 (KTX File Format Specification v2,
// sections 3.1-3.4), AVIF (core/avif_image.h: libheif parses its boxes). Only the header is read: the point
// is to learn an image's size and whether its bytes are what the glTF says they are, without a decoder.
#include "core/image_info.h"

#include <cstdio>

#include "core/avif_image.h"
#include "core/crc32.h"
#include "core/mesh_io.h"

namespace jt {
namespace {

enum class Kind { kPng, kJpeg, kWebp, kKtx2, kAvif };

const char* mime_of(Kind k) {
  switch (k) {
    case Kind::kPng:
      return "image/png";
    case Kind::kJpeg:
      return "image/jpeg";
    case Kind::kWebp:
      return "image/webp";
    case Kind::kKtx2:
      return "image/ktx2";
    case Kind::kAvif:
      return "image/avif";
  }
  return "";
}

const char* label_of(Kind k) {
  switch (k) {
    case Kind::kPng:
      return "PNG";
    case Kind::kJpeg:
      return "JPEG";
    case Kind::kWebp:
      return "WebP";
    case Kind::kKtx2:
      return "KTX2";
    case Kind::kAvif:
      return "AVIF";
  }
  return "";
}

std::string hex_bytes(std::string_view b, std::size_t n) {
  std::string out;
  char buf[4];
  for (std::size_t i = 0; i < n && i < b.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%02X", static_cast<unsigned char>(b[i]));
    if (!out.empty()) out += ' ';
    out += buf;
  }
  return out;
}

// A chunk or marker name quoted for a message; control bytes would break the one-line promise.
std::string printable(std::string_view s) {
  std::string out;
  for (char c : s) out += (c >= 0x20 && c < 0x7F) ? c : '?';
  return out;
}

bool starts_with(std::string_view b, std::string_view prefix) { return b.substr(0, prefix.size()) == prefix; }

// Every read goes through here, so no parser can index past the end: a short file becomes
// "<format> header is truncated" rather than a read out of bounds.
class Bytes {
 public:
  Bytes(std::string_view b, const std::string& name, Kind kind) : b_(b), name_(name), kind_(kind) {}

  [[noreturn]] void fail(const std::string& what) const { throw MeshIoError(name_ + ": " + what); }
  [[noreturn]] void truncated() const { fail(std::string(label_of(kind_)) + " header is truncated"); }

  std::size_t size() const { return b_.size(); }
  void need(std::size_t pos, std::size_t n) const {
    if (pos > b_.size() || n > b_.size() - pos) truncated();
  }
  std::string_view view(std::size_t pos, std::size_t n) const {
    need(pos, n);
    return b_.substr(pos, n);
  }
  std::uint32_t u8(std::size_t pos) const {
    need(pos, 1);
    return static_cast<unsigned char>(b_[pos]);
  }
  std::uint32_t be16(std::size_t pos) const { return u8(pos) << 8 | u8(pos + 1); }
  std::uint32_t be32(std::size_t pos) const { return be16(pos) << 16 | be16(pos + 2); }
  std::uint32_t le16(std::size_t pos) const { return u8(pos) | u8(pos + 1) << 8; }
  std::uint32_t le24(std::size_t pos) const { return le16(pos) | u8(pos + 2) << 16; }
  std::uint32_t le32(std::size_t pos) const { return le24(pos) | u8(pos + 3) << 24; }

 private:
  std::string_view b_;
  const std::string& name_;
  Kind kind_;
};

void require_nonzero(const Bytes& in, const char* format, std::uint32_t width, std::uint32_t height) {
  if (width == 0) in.fail(std::string(format) + " has zero width");
  if (height == 0) in.fail(std::string(format) + " has zero height");
}

ImageInfo read_png(const Bytes& in) {
  static constexpr std::string_view kSignature("\x89PNG\r\n\x1A\n", 8);
  if (in.view(0, 8) != kSignature)
    // Bytes 4-7 are there to catch transfers that rewrite line endings or strip the high bit.
    in.fail("PNG signature is damaged (" + hex_bytes(in.view(0, 8), 8) + ")");
  // The IHDR chunk must come first and hold exactly 13 bytes (section 11.2.1).
  if (in.be32(8) != 13 || in.view(12, 4) != "IHDR") in.fail("PNG first chunk is not a 13-byte IHDR");
  in.need(8, 8 + 13 + 4);
  // The CRC covers the chunk type and data; checked before the fields so a corrupted header is
  // reported as corruption rather than as whichever field it happened to garble.
  if (crc32(in.view(12, 4 + 13)) != in.be32(29)) in.fail("PNG IHDR CRC does not match");
  const std::uint32_t width = in.be32(16), height = in.be32(20);
  require_nonzero(in, "PNG", width, height);
  constexpr std::uint32_t kMax = 0x7FFFFFFFu;  // PNG four-byte unsigned integers stop at 2^31-1
  if (width > kMax || height > kMax)
    in.fail("PNG size " + std::to_string(width) + "x" + std::to_string(height) + " exceeds 2^31-1");
  const std::uint32_t depth = in.u8(24), colour = in.u8(25);
  bool allowed = false;
  switch (colour) {
    case 0:
      allowed = depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16;
      break;
    case 3:
      allowed = depth == 1 || depth == 2 || depth == 4 || depth == 8;
      break;
    case 2:
    case 4:
    case 6:
      allowed = depth == 8 || depth == 16;
      break;
  }
  if (!allowed)
    in.fail("PNG colour type " + std::to_string(colour) + " with bit depth " + std::to_string(depth) +
            " is not a combination PNG allows");
  if (in.u8(26) != 0 || in.u8(27) != 0 || in.u8(28) > 1)
    in.fail("PNG IHDR compression, filter or interlace method is not one PNG defines");
  return {"image/png", width, height};
}

ImageInfo read_jpeg(const Bytes& in) {
  std::size_t p = 2;  // after SOI
  for (;;) {
    if (p >= in.size()) in.fail("JPEG data ends before a SOF marker");
    if (in.u8(p) != 0xFF)
      in.fail("JPEG: expected a marker at byte " + std::to_string(p) + ", found " +
              hex_bytes(in.view(p, 1), 1));
    // Any number of 0xFF fill bytes may precede a marker (T.81 B.1.1.2).
    while (p < in.size() && in.u8(p) == 0xFF) ++p;
    if (p >= in.size()) in.fail("JPEG data ends before a SOF marker");
    const std::uint32_t marker = in.u8(p);
    const std::size_t marker_at = p - 1;
    ++p;
    // TEM and RSTn stand alone, without a length.
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;
    if (marker == 0x00 || marker == 0xD8)
      in.fail("JPEG: byte " + std::to_string(marker_at) + " is FF " + hex_bytes(in.view(p - 1, 1), 1) +
              ", not a marker that can appear before the frame header");
    if (marker == 0xDA) in.fail("JPEG has no SOF marker before its image data");
    if (marker == 0xD9) in.fail("JPEG reaches its end (EOI) without a SOF marker");
    if (p + 2 > in.size()) in.fail("JPEG data ends inside the marker at byte " + std::to_string(marker_at));
    const std::uint32_t length = in.be16(p);  // counts its own two bytes, not the marker
    if (length < 2)
      in.fail("JPEG marker at byte " + std::to_string(marker_at) + " has length " + std::to_string(length));
    if (length > in.size() - p)
      in.fail("JPEG segment at byte " + std::to_string(marker_at) + " (length " + std::to_string(length) +
              ") runs past the end of the data");
    // SOF0..SOF15 share the frame header layout; C4 (DHT), C8 (JPG, reserved) and CC (DAC) sit in
    // the same range but are not frames.
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      if (length < 8) in.fail("JPEG SOF segment is " + std::to_string(length) + " bytes, shorter than 8");
      const std::uint32_t height = in.be16(p + 3), width = in.be16(p + 5), components = in.u8(p + 7);
      if (components == 0 || length != 8 + 3 * components)
        in.fail("JPEG SOF length " + std::to_string(length) + " does not match its " +
                std::to_string(components) + " components");
      // Height 0 means "given later by a DNL marker" (T.81 B.2.5); glTF loaders do not support it.
      require_nonzero(in, "JPEG", width, height);
      return {"image/jpeg", width, height};
    }
    p += length;
  }
}

ImageInfo read_webp(const Bytes& in) {
  in.need(0, 12);
  const std::uint32_t riff_size = in.le32(4);  // counts from byte 8
  if (riff_size > in.size() - 8)
    in.fail("WebP RIFF size " + std::to_string(riff_size) + " is larger than the " +
            std::to_string(in.size() - 8) + " bytes that follow it");
  const std::size_t end = 8 + static_cast<std::size_t>(riff_size);
  if (end < 20) in.fail("WebP RIFF data is too short to hold a chunk");
  const std::string fourcc(in.view(12, 4));
  const std::uint32_t chunk_size = in.le32(16);
  if (chunk_size > end - 20)
    in.fail("WebP '" + printable(fourcc) + "' chunk (" + std::to_string(chunk_size) +
            " bytes) runs past the RIFF data");
  constexpr std::size_t d = 20;  // first chunk's payload
  auto need_chunk = [&](std::uint32_t n) {
    if (chunk_size < n)
      in.fail("WebP '" + printable(fourcc) + "' chunk is " + std::to_string(chunk_size) +
              " bytes, shorter than " + std::to_string(n));
  };
  if (fourcc == "VP8 ") {
    need_chunk(10);
    // Frame tag (RFC 6386 9.1): bit 0 clear marks a key frame, the only kind that carries a size.
    if (in.u8(d) & 1) in.fail("WebP VP8 frame is not a key frame");
    if (in.view(d + 3, 3) != std::string_view("\x9D\x01\x2A", 3))
      in.fail("WebP VP8 start code is " + hex_bytes(in.view(d + 3, 3), 3) + ", not 9D 01 2A");
    // The top two bits of each are an upscaling hint, not part of the size.
    const std::uint32_t width = in.le16(d + 6) & 0x3FFF, height = in.le16(d + 8) & 0x3FFF;
    require_nonzero(in, "WebP", width, height);
    return {"image/webp", width, height};
  }
  if (fourcc == "VP8L") {
    need_chunk(5);
    if (in.u8(d) != 0x2F) in.fail("WebP VP8L signature is " + hex_bytes(in.view(d, 1), 1) + ", not 2F");
    const std::uint32_t bits = in.le32(d + 1);
    if (bits >> 29) in.fail("WebP VP8L version " + std::to_string(bits >> 29) + " is not 0");
    return {"image/webp", (bits & 0x3FFF) + 1, ((bits >> 14) & 0x3FFF) + 1};
  }
  if (fourcc == "VP8X") {
    need_chunk(10);
    const std::uint32_t width = in.le24(d + 4) + 1, height = in.le24(d + 7) + 1;
    if (static_cast<std::uint64_t>(width) * height > 0xFFFFFFFFull)
      in.fail("WebP canvas " + std::to_string(width) + "x" + std::to_string(height) +
              " exceeds 2^32-1 pixels");
    return {"image/webp", width, height};
  }
  in.fail("WebP first chunk is '" + printable(fourcc) + "', not VP8, VP8L or VP8X");
}

ImageInfo read_ktx2(const Bytes& in) {
  static constexpr std::string_view kIdentifier("\xABKTX 20\xBB\r\n\x1A\n", 12);
  if (in.view(0, 12) != kIdentifier)
    in.fail("KTX2 identifier is damaged (" + hex_bytes(in.view(0, 12), 12) + ")");
  in.need(0, 80);  // identifier, nine header words, then the index (section 3)
  const std::uint32_t width = in.le32(20), height = in.le32(24), depth = in.le32(28);
  const std::uint32_t layers = in.le32(32), faces = in.le32(36);
  if (width == 0) in.fail("KTX2 has zero width");
  // KHR_texture_basisu: material textures must be of KTX "2D" type (KTX v2 section 4.1).
  if (height == 0) in.fail("KTX2 pixelHeight is 0: a 1D texture, and glTF textures must be 2D");
  if (depth != 0)
    in.fail("KTX2 pixelDepth is " + std::to_string(depth) + ": a 3D texture, and glTF textures must be 2D");
  if (layers != 0)
    in.fail("KTX2 layerCount is " + std::to_string(layers) +
            ": an array texture, and glTF textures must be 2D");
  if (faces != 1)
    in.fail("KTX2 faceCount is " + std::to_string(faces) + ": not a single 2D face as glTF textures must be");
  return {"image/ktx2", width, height};
}

// Names what the bytes look like when they are none of the four, so a message can say "a GIF"
// instead of leaving the reader to dump the file.
std::string describe_unknown(std::string_view b) {
  if (b.empty()) return "the image is empty (0 bytes)";
  std::string kind;
  if (starts_with(b, "GIF87a") || starts_with(b, "GIF89a"))
    kind = "a GIF";
  else if (starts_with(b, "BM"))
    kind = "a BMP";
  else if (starts_with(b, std::string_view("II*\0", 4)) || starts_with(b, std::string_view("MM\0*", 4)))
    kind = "a TIFF";
  else if (starts_with(b, "RIFF") && b.size() >= 12)
    kind = "a RIFF '" + printable(b.substr(8, 4)) + "' file";
  else if (starts_with(b, "\xABKTX "))
    kind = "a KTX 1 texture";
  else if (starts_with(b, std::string_view("\0\0\0\x0CjP  ", 8)) || starts_with(b, "\xFF\x4F\xFF\x51"))
    kind = "a JPEG 2000";
  else if (starts_with(b, "<"))
    kind = "text (XML, SVG or HTML)";
  else if (starts_with(b, "{"))
    kind = "text (JSON)";
  if (!kind.empty()) return "the bytes are " + kind + ", not a PNG, JPEG, WebP, AVIF or KTX2 image";
  return "not a PNG, JPEG, WebP, AVIF or KTX2 image (first bytes " + hex_bytes(b, 8) + ")";
}

}  // namespace

ImageInfo read_image_info(std::string_view bytes, const std::string& declared_mime, const std::string& name) {
  Kind kind;
  // Detection uses short prefixes so that a damaged signature is still reported against its format.
  if (starts_with(bytes, "\x89PNG"))
    kind = Kind::kPng;
  else if (starts_with(bytes, "\xFF\xD8"))
    kind = Kind::kJpeg;
  else if (starts_with(bytes, "RIFF") && (bytes.size() < 12 || bytes.substr(8, 4) == "WEBP"))
    kind = Kind::kWebp;
  else if (starts_with(bytes, "\xABKTX 2"))
    kind = Kind::kKtx2;
  else if (is_avif(bytes))
    kind = Kind::kAvif;
  else
    throw MeshIoError(name + ": " + describe_unknown(bytes));
  if (!declared_mime.empty() && declared_mime != mime_of(kind))
    throw MeshIoError(name + ": declared " + printable(declared_mime) + " but the bytes are a " +
                      label_of(kind));
  const Bytes in(bytes, name, kind);
  switch (kind) {
    case Kind::kPng:
      return read_png(in);
    case Kind::kJpeg:
      return read_jpeg(in);
    case Kind::kWebp:
      return read_webp(in);
    case Kind::kKtx2:
      return read_ktx2(in);
    case Kind::kAvif: {
      ImageInfo info{"image/avif", 0, 0};
      read_avif_size(bytes, name, info.width, info.height);
      return info;
    }
  }
  return {};
}

}  // namespace jt
