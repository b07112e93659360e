#include "core/image_codec.h"

// libjpeg's header needs FILE and size_t declared first.
#include <jpeglib.h>
#include <png.h>
#include <webp/decode.h>

#include <csetjmp>
#include <cstddef>
#include <cstdio>
#include <cstring>

#include "core/avif_image.h"
#include "core/file_bytes.h"
#include "core/image_info.h"
#include "core/mesh_io.h"

namespace jt {
namespace {

// Larger sides than this are refused: no glTF texture needs them, and it bounds every allocation.
constexpr std::uint32_t kMaxSide = kMaxImageSide;

// Deflate cannot expand data by more than about 1032:1 and JPEG's entropy coding by little more than
// that on flat images; a decoded size beyond this ratio (plus slack for tiny files) means a header
// claims more than its file can back.
bool backed_by(std::size_t decoded_bytes, std::size_t stream_bytes) {
  return decoded_bytes <= stream_bytes * 4096 + (std::size_t(1) << 22);
}

[[noreturn]] void fail(const std::string& name, const std::string& what) {
  throw MeshIoError(name + ": " + what);
}

bool starts_with(std::string_view bytes, const char* magic, std::size_t n, std::size_t at = 0) {
  return bytes.size() >= at + n && std::memcmp(bytes.data() + at, magic, n) == 0;
}

// ---- PNG ----
// libpng reports errors through a callback that must not return; it longjmps back to the
// setjmp in the decoding function, which turns the saved message into a MeshIoError. Only trivially
// destructible locals live between the setjmp and the libpng calls.
struct PngContext {
  std::string_view bytes;
  std::size_t cursor = 0;
  std::string* sink = nullptr;  // for writing
  char message[256] = {};
};

void png_error_fn(png_structp png, png_const_charp msg) {
  auto* ctx = static_cast<PngContext*>(png_get_error_ptr(png));
  std::snprintf(ctx->message, sizeof ctx->message, "%s", msg ? msg : "libpng error");
  png_longjmp(png, 1);
}
void png_warning_fn(png_structp, png_const_charp) {}  // warnings (bad CRC in ancillary chunks) are not errors

void png_read_fn(png_structp png, png_bytep out, png_size_t n) {
  auto* ctx = static_cast<PngContext*>(png_get_io_ptr(png));
  if (n > ctx->bytes.size() - ctx->cursor) png_error(png, "file ends inside the image data");
  std::memcpy(out, ctx->bytes.data() + ctx->cursor, n);
  ctx->cursor += n;
}

void png_write_fn(png_structp png, png_bytep data, png_size_t n) {
  auto* ctx = static_cast<PngContext*>(png_get_io_ptr(png));
  ctx->sink->append(reinterpret_cast<const char*>(data), n);
}
void png_flush_fn(png_structp) {}

// The C++ allocations the libpng functions need, kept out of the functions that call setjmp so that
// no local of theirs can be clobbered by the longjmp.
[[gnu::noinline]] void allocate_rows(Image8& image, std::vector<png_bytep>& rows, int w, int h,
                                     int channels) {
  image.width = w;
  image.height = h;
  image.channels = channels;
  image.pixels.resize(std::size_t(w) * std::size_t(h) * std::size_t(channels));
  rows.resize(std::size_t(h));
  for (int y = 0; y < h; ++y)
    rows[std::size_t(y)] = image.pixels.data() + std::size_t(y) * std::size_t(w) * std::size_t(channels);
}

// 0 on success, 1 on a libpng error (message in ctx), 2 when the header claims more than the bytes.
int png_decode_into(PngContext& ctx, Image8& image, std::vector<png_bytep>& rows) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, png_error_fn, png_warning_fn);
  if (!png) return 1;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return 1;
  }
  volatile int status = 1;  // read after the longjmp
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return status;
  }
  png_set_read_fn(png, &ctx, png_read_fn);
  png_set_user_limits(png, kMaxSide, kMaxSide);
  png_read_info(png, info);
  // Palette -> RGB, gray below 8 bits -> 8 bits, tRNS -> alpha channel; 16 bits rounded to 8.
  png_set_expand(png);
  png_set_scale_16(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  const int channels = png_get_channels(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  if (channels < 1 || channels > 4 || row_bytes != std::size_t(w) * std::size_t(channels)) {
    png_error(png, "unexpected pixel layout after expansion");
  }
  if (!backed_by(row_bytes * h, ctx.bytes.size())) {
    status = 2;
    png_error(png, "too large");
  }
  allocate_rows(image, rows, int(w), int(h), channels);
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return 0;
}

Image8 decode_png(std::string_view bytes, const std::string& name) {
  PngContext ctx;
  ctx.bytes = bytes;
  Image8 image;
  std::vector<png_bytep> rows;
  const int status = png_decode_into(ctx, image, rows);
  if (status == 2) fail(name, "PNG: image size is larger than its file can hold");
  if (status != 0) fail(name, std::string("PNG: ") + (ctx.message[0] ? ctx.message : "out of memory"));
  return image;
}

// ---- JPEG ----
struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {};
};

void jpeg_error_exit(j_common_ptr cinfo) {
  auto* err = reinterpret_cast<JpegError*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, err->message);
  std::longjmp(err->jump, 1);
}
void jpeg_quiet(j_common_ptr, int) {}  // corrupt-data warnings still decode; the result is what it is

Image8 decode_jpeg(std::string_view bytes, const std::string& name) {
  jpeg_decompress_struct cinfo;
  JpegError err;
  cinfo.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = jpeg_error_exit;
  err.mgr.emit_message = jpeg_quiet;
  Image8 image;
  const char* volatile refusal = nullptr;  // read after the longjmp
  if (setjmp(err.jump)) {
    jpeg_destroy_decompress(&cinfo);
    fail(name, std::string("JPEG: ") + (refusal ? refusal : err.message));
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(bytes.data()),
               static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&cinfo, TRUE);
  if (cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK) {
    refusal = "CMYK images are not supported";
    std::longjmp(err.jump, 1);
  }
  cinfo.out_color_space = cinfo.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&cinfo);
  const std::size_t w = cinfo.output_width, h = cinfo.output_height;
  const int channels = cinfo.output_components;
  if (w > kMaxSide || h > kMaxSide || !backed_by(w * h * std::size_t(channels), bytes.size())) {
    refusal = "image size is larger than its file can hold";
    std::longjmp(err.jump, 1);
  }
  image.width = int(w);
  image.height = int(h);
  image.channels = channels;
  image.pixels.resize(w * h * std::size_t(channels));
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = image.pixels.data() + std::size_t(cinfo.output_scanline) * w * std::size_t(channels);
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return image;
}

// ---- WebP ----
Image8 decode_webp(std::string_view bytes, const std::string& name) {
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
  WebPBitstreamFeatures features;
  if (WebPGetFeatures(data, bytes.size(), &features) != VP8_STATUS_OK) fail(name, "WebP: unreadable header");
  if (features.width <= 0 || features.height <= 0 || std::uint32_t(features.width) > kMaxSide ||
      std::uint32_t(features.height) > kMaxSide) {
    fail(name, "WebP: bad image size");
  }
  Image8 image;
  image.width = features.width;
  image.height = features.height;
  image.channels = features.has_alpha ? 4 : 3;
  const std::size_t stride = std::size_t(image.width) * std::size_t(image.channels);
  if (!backed_by(stride * std::size_t(image.height), bytes.size())) {
    fail(name, "WebP: image size is larger than its file can hold");
  }
  image.pixels.resize(stride * std::size_t(image.height));
  const std::uint8_t* ok =
      features.has_alpha
          ? WebPDecodeRGBAInto(data, bytes.size(), image.pixels.data(), image.pixels.size(), int(stride))
          : WebPDecodeRGBInto(data, bytes.size(), image.pixels.data(), image.pixels.size(), int(stride));
  if (!ok) fail(name, "WebP: damaged image data");
  return image;
}

}  // namespace

Image8 decode_image(std::string_view bytes, const std::string& name) {
  if (starts_with(bytes, "\x89PNG\r\n\x1a\n", 8)) return decode_png(bytes, name);
  if (starts_with(bytes, "\xff\xd8\xff", 3)) return decode_jpeg(bytes, name);
  if (starts_with(bytes, "RIFF", 4) && starts_with(bytes, "WEBP", 4, 8)) return decode_webp(bytes, name);
  if (is_avif(bytes)) return decode_avif(bytes, name);
  if (starts_with(bytes, "\xabKTX 20\xbb", 8)) fail(name, "KTX2 textures cannot be decoded");
  fail(name, "not a PNG, JPEG, WebP or AVIF image");
}

Image8 read_image_file(const std::string& path) { return decode_image(read_file_bytes(path), path); }

namespace {

// 0 on success, 1 on a libpng error (message in ctx).
int png_encode_into(PngContext& ctx, const Image8& image, png_bytep* rows) {
  static constexpr int kColorTypes[5] = {0, PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                         PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ctx, png_error_fn, png_warning_fn);
  if (!png) return 1;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return 1;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return 1;
  }
  png_set_write_fn(png, &ctx, png_write_fn, png_flush_fn);
  // Rendered views are written often and read once by a metric: a fast level keeps writing cheap.
  png_set_compression_level(png, 3);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, kColorTypes[image.channels],
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return 0;
}

}  // namespace

std::string encode_png(const Image8& image, const std::string& name) {
  if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
      image.pixels.size() !=
          std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels)) {
    fail(name, "cannot write a PNG of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                   "x" + std::to_string(image.channels) + " from " + std::to_string(image.pixels.size()) +
                   " bytes");
  }
  std::string out;
  PngContext ctx;
  ctx.sink = &out;
  const std::size_t stride = std::size_t(image.width) * std::size_t(image.channels);
  std::vector<png_bytep> rows(std::size_t(image.height));
  for (std::size_t y = 0; y < rows.size(); ++y)
    rows[y] = const_cast<png_bytep>(image.pixels.data() + y * stride);
  if (png_encode_into(ctx, image, rows.data()) != 0) {
    fail(name, std::string("PNG: ") + (ctx.message[0] ? ctx.message : "out of memory"));
  }
  return out;
}

void write_png(const std::string& path, const Image8& image) {
  write_file_atomically(path, encode_png(image, path));
}

}  // namespace jt
