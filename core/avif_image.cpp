// AVIF through libheif (see avif_image.h). Brand check per ISO/IEC 14496-12 §4.3 (FileTypeBox) and
// the AVIF specification §7 (brands 'avif' and 'avis'); libheif does the rest.
#include "core/avif_image.h"

#include <libheif/heif.h>

#include <algorithm>
#include <cstring>
#include <memory>

#include "core/image_info.h"
#include "core/mesh_io.h"

namespace jt {
namespace {

[[noreturn]] void fail(const std::string& name, const std::string& what) {
  throw MeshIoError(name + ": AVIF: " + what);
}

std::uint32_t be32(std::string_view b, std::size_t at) {
  const auto* p = reinterpret_cast<const unsigned char*>(b.data() + at);
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

// libheif's messages may span lines; the first line is enough for a one-line error.
std::string first_line(const char* message) {
  std::string s = message ? message : "unreadable";
  const std::size_t nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
}

struct Context {
  heif_context* ctx = heif_context_alloc();
  heif_image_handle* handle = nullptr;
  heif_image* image = nullptr;
  ~Context() {
    if (image) heif_image_release(image);
    if (handle) heif_image_handle_release(handle);
    heif_context_free(ctx);
  }
};

// Opens the primary image of `bytes` (which must outlive `c`).
void open(Context& c, std::string_view bytes, const std::string& name) {
  if (!is_avif(bytes)) fail(name, "no 'ftyp' box naming the avif brand");
  if (!c.ctx) fail(name, "libheif could not allocate a context");
  heif_context_set_maximum_image_size_limit(c.ctx, int(kMaxImageSide));
  heif_error err = heif_context_read_from_memory_without_copy(c.ctx, bytes.data(), bytes.size(), nullptr);
  if (err.code != heif_error_Ok) fail(name, first_line(err.message));
  err = heif_context_get_primary_image_handle(c.ctx, &c.handle);
  if (err.code != heif_error_Ok) fail(name, first_line(err.message));
}

// AV1 can code a flat picture in a few hundred bytes, so the ratio the other decoders allow is too
// tight; this still keeps a forged header from asking for gigabytes from a small file.
bool backed_by(std::size_t decoded_bytes, std::size_t stream_bytes) {
  return decoded_bytes <= stream_bytes * 65536 + (std::size_t(1) << 26);
}

}  // namespace

bool is_avif(std::string_view b) {
  if (b.size() < 16 || b.compare(4, 4, "ftyp") != 0) return false;
  const std::size_t size = be32(b, 0);
  if (size < 16 || size > b.size() || size % 4) return false;
  if (b.compare(8, 4, "avif") == 0) return true;
  for (std::size_t at = 16; at + 4 <= size; at += 4)  // compatible brands follow the minor version
    if (b.compare(at, 4, "avif") == 0) return true;
  return false;
}

void read_avif_size(std::string_view bytes, const std::string& name, std::uint32_t& width,
                    std::uint32_t& height) {
  Context c;
  open(c, bytes, name);
  const int w = heif_image_handle_get_width(c.handle), h = heif_image_handle_get_height(c.handle);
  if (w <= 0 || h <= 0) fail(name, "the primary image has no size");
  width = std::uint32_t(w);
  height = std::uint32_t(h);
}

Image8 decode_avif(std::string_view bytes, const std::string& name) {
  Context c;
  open(c, bytes, name);
  const int w = heif_image_handle_get_width(c.handle), h = heif_image_handle_get_height(c.handle);
  if (w <= 0 || h <= 0 || std::uint32_t(w) > kMaxImageSide || std::uint32_t(h) > kMaxImageSide)
    fail(name, "bad image size");
  const bool alpha = heif_image_handle_has_alpha_channel(c.handle) != 0;
  const bool deep = heif_image_handle_get_luma_bits_per_pixel(c.handle) > 8;
  Image8 image;
  image.width = w;
  image.height = h;
  image.channels = alpha ? 4 : 3;
  const std::size_t row = std::size_t(w) * std::size_t(image.channels);
  if (!backed_by(row * std::size_t(h), bytes.size()))
    fail(name, "image size is larger than its file can hold");
  const heif_chroma chroma =
      deep ? (alpha ? heif_chroma_interleaved_RRGGBBAA_LE : heif_chroma_interleaved_RRGGBB_LE)
           : (alpha ? heif_chroma_interleaved_RGBA : heif_chroma_interleaved_RGB);
  const heif_error err = heif_decode_image(c.handle, &c.image, heif_colorspace_RGB, chroma, nullptr);
  if (err.code != heif_error_Ok) fail(name, first_line(err.message));
  if (heif_image_get_width(c.image, heif_channel_interleaved) != w ||
      heif_image_get_height(c.image, heif_channel_interleaved) != h)
    fail(name, "decoded size differs from the header's");
  int stride = 0;
  const std::uint8_t* plane = heif_image_get_plane_readonly(c.image, heif_channel_interleaved, &stride);
  if (!plane || stride <= 0) fail(name, "damaged image data");
  image.pixels.resize(row * std::size_t(h));
  const int bits = deep ? heif_image_get_bits_per_pixel_range(c.image, heif_channel_interleaved) : 8;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = plane + std::size_t(y) * std::size_t(stride);
    std::uint8_t* dst = image.pixels.data() + std::size_t(y) * row;
    if (!deep) {
      std::memcpy(dst, src, row);
      continue;
    }
    const double max_in = double((1u << bits) - 1);
    for (std::size_t k = 0; k < row; ++k) {
      const unsigned v = unsigned(src[2 * k]) | unsigned(src[2 * k + 1]) << 8;
      dst[k] = std::uint8_t(std::min(255.0, double(v) * 255.0 / max_in + 0.5));
    }
  }
  return image;
}

}  // namespace jt
