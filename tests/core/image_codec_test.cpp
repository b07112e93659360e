// PNG, JPEG and WebP decoding and PNG writing (core/image_codec): every PNG layout glTF textures use,
// written here with libpng's own encoder so that the decoder is checked against an independent writer.
#include "core/image_codec.h"

#include <gtest/gtest.h>
#include <jpeglib.h>
#include <png.h>
#include <webp/encode.h>

#include <csetjmp>
#include <cstdio>
#include <string>
#include <vector>

#include "core/crc32.h"
#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "support/gltf_test_assets.h"
#include "support/test_support.h"

namespace {

void append(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}
void no_flush(png_structp) {}

// A PNG with any bit depth and colour type; `rows` already holds the packed samples (16-bit
// samples big-endian, as PNG stores them). Palette images get `palette` and optional alpha `trns`.
std::string libpng_encode(int w, int h, int bit_depth, int color_type,
                          const std::vector<std::uint8_t>& packed, const std::vector<png_color>& palette = {},
                          const std::vector<png_byte>& trns = {}) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    ADD_FAILURE() << "libpng failed to encode the test image";
    return {};
  }
  png_set_write_fn(png, &out, append, no_flush);
  png_set_IHDR(png, info, w, h, bit_depth, color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (!palette.empty()) png_set_PLTE(png, info, palette.data(), int(palette.size()));
  if (!trns.empty()) png_set_tRNS(png, info, trns.data(), int(trns.size()), nullptr);
  png_write_info(png, info);
  const std::size_t stride = packed.size() / std::size_t(h);
  for (int y = 0; y < h; ++y) png_write_row(png, packed.data() + std::size_t(y) * stride);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::string libjpeg_encode_gray_ramp(int w, int h) {
  jpeg_compress_struct c;
  jpeg_error_mgr err;
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  unsigned char* buf = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&c, &buf, &size);
  c.image_width = JDIMENSION(w);
  c.image_height = JDIMENSION(h);
  c.input_components = 3;
  c.in_color_space = JCS_RGB;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, 100, TRUE);
  jpeg_start_compress(&c, TRUE);
  std::vector<std::uint8_t> row(std::size_t(w) * 3);
  while (c.next_scanline < c.image_height) {
    for (int x = 0; x < w; ++x) {
      row[std::size_t(x) * 3 + 0] = 200;
      row[std::size_t(x) * 3 + 1] = 100;
      row[std::size_t(x) * 3 + 2] = 50;
    }
    JSAMPROW r = row.data();
    jpeg_write_scanlines(&c, &r, 1);
  }
  jpeg_finish_compress(&c);
  std::string out(reinterpret_cast<const char*>(buf), size);
  jpeg_destroy_compress(&c);
  std::free(buf);
  return out;
}

TEST(ImageCodec, DecodesTheTestCheckerPng) {
  const jt::Image8 img = jt::decode_image(jt::test::checker_png(), "checker");
  ASSERT_EQ(img.width, 64);
  ASSERT_EQ(img.height, 64);
  ASSERT_EQ(img.channels, 3);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(img.at(0, 0)[c], jt::test::kCheckerA[c]);
    EXPECT_EQ(img.at(8, 0)[c], jt::test::kCheckerB[c]);
    EXPECT_EQ(img.at(8, 8)[c], jt::test::kCheckerA[c]);
    EXPECT_EQ(img.at(63, 0)[c], jt::test::kCheckerB[c]);
  }
}

TEST(ImageCodec, WritesAndReadsBackEveryChannelCount) {
  jt::test::TempDir dir;
  for (int channels = 1; channels <= 4; ++channels) {
    jt::Image8 img{5, 3, channels, {}};
    for (int i = 0; i < 5 * 3 * channels; ++i) img.pixels.push_back(std::uint8_t(i * 7 + channels));
    const std::string path = (dir.path() / ("img" + std::to_string(channels) + ".png")).string();
    jt::write_png(path, img);
    const jt::Image8 back = jt::read_image_file(path);
    EXPECT_EQ(back.width, 5);
    EXPECT_EQ(back.height, 3);
    EXPECT_EQ(back.channels, channels);
    EXPECT_EQ(back.pixels, img.pixels);
  }
}

TEST(ImageCodec, SixteenBitSamplesRoundToEightBits) {
  // 0x1234 -> 0x12 (0x1234 / 257 = 18.13), 0xff80 -> 0xff (65408 / 257 = 254.5, rounds up).
  const std::vector<std::uint8_t> packed = {0x12, 0x34, 0xff, 0x80, 0x00, 0x00,
                                            0x80, 0x80, 0x00, 0x00, 0xff, 0xff};
  const jt::Image8 img = jt::decode_image(libpng_encode(2, 1, 16, PNG_COLOR_TYPE_RGB, packed), "rgb16");
  ASSERT_EQ(img.channels, 3);
  ASSERT_EQ(img.width, 2);
  EXPECT_EQ(img.pixels, (std::vector<std::uint8_t>{0x12, 0xff, 0x00, 0x80, 0x00, 0xff}));
}

TEST(ImageCodec, PalettesExpandToRgbOrRgba) {
  const std::vector<png_color> palette = {{10, 20, 30}, {200, 150, 100}};
  // 4 pixels at 2 bits each in one byte: indices 0 1 1 0.
  const std::vector<std::uint8_t> packed = {0b00010100};
  const jt::Image8 rgb =
      jt::decode_image(libpng_encode(4, 1, 2, PNG_COLOR_TYPE_PALETTE, packed, palette), "pal");
  ASSERT_EQ(rgb.channels, 3);
  EXPECT_EQ(rgb.pixels, (std::vector<std::uint8_t>{10, 20, 30, 200, 150, 100, 200, 150, 100, 10, 20, 30}));
  const jt::Image8 rgba =
      jt::decode_image(libpng_encode(4, 1, 2, PNG_COLOR_TYPE_PALETTE, packed, palette, {255, 64}), "pal");
  ASSERT_EQ(rgba.channels, 4);
  EXPECT_EQ(rgba.at(1, 0)[3], 64);
  EXPECT_EQ(rgba.at(0, 0)[3], 255);
}

TEST(ImageCodec, LowBitGrayExpandsToEightBits) {
  const std::vector<std::uint8_t> packed = {0b10110000};  // 1-bit: 1 0 1 1 then padding
  const jt::Image8 img = jt::decode_image(libpng_encode(4, 1, 1, PNG_COLOR_TYPE_GRAY, packed), "gray1");
  ASSERT_EQ(img.channels, 1);
  EXPECT_EQ(img.pixels, (std::vector<std::uint8_t>{255, 0, 255, 255}));
}

TEST(ImageCodec, DecodesJpeg) {
  const jt::Image8 img = jt::decode_image(libjpeg_encode_gray_ramp(16, 8), "flat.jpg");
  ASSERT_EQ(img.width, 16);
  ASSERT_EQ(img.height, 8);
  ASSERT_EQ(img.channels, 3);
  // Quality 100 with chroma subsampling keeps a flat colour within a couple of levels.
  EXPECT_NEAR(img.at(7, 3)[0], 200, 3);
  EXPECT_NEAR(img.at(7, 3)[1], 100, 3);
  EXPECT_NEAR(img.at(7, 3)[2], 50, 3);
}

TEST(ImageCodec, DecodesLosslessWebp) {
  std::vector<std::uint8_t> rgb;
  for (int i = 0; i < 6 * 4 * 3; ++i) rgb.push_back(std::uint8_t(i * 11));
  std::uint8_t* out = nullptr;
  const std::size_t size = WebPEncodeLosslessRGB(rgb.data(), 6, 4, 6 * 3, &out);
  ASSERT_GT(size, 0u);
  const std::string bytes(reinterpret_cast<const char*>(out), size);
  WebPFree(out);
  const jt::Image8 img = jt::decode_image(bytes, "tex.webp");
  EXPECT_EQ(img.width, 6);
  EXPECT_EQ(img.height, 4);
  EXPECT_EQ(img.channels, 3);
  EXPECT_EQ(img.pixels, rgb);
}

TEST(ImageCodec, BadInputIsOneLineNamingTheImage) {
  const std::string png = jt::test::checker_png();
  const std::string cases[] = {png.substr(0, png.size() / 2), std::string("\xff\xd8\xff\xe0garbage", 11),
                               std::string("\xabKTX 20\xbb\r\n\x1a\n", 12), "hello", ""};
  for (const std::string& bytes : cases) {
    try {
      jt::decode_image(bytes, "Thing.glb: image 3");
      ADD_FAILURE() << "decoded " << bytes.size() << " bad bytes";
    } catch (const jt::MeshIoError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("Thing.glb: image 3: ", 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

TEST(ImageCodec, RefusesAHeaderItsFileCannotBack) {
  // A valid 1x1 PNG whose IHDR is patched to 30000 x 30000 (CRC fixed up): must refuse, not allocate.
  std::string png = libpng_encode(1, 1, 8, PNG_COLOR_TYPE_RGB, {1, 2, 3});
  const unsigned char side[4] = {0x00, 0x00, 0x75, 0x30};
  for (int k = 0; k < 4; ++k) png[16 + k] = png[20 + k] = char(side[k]);
  const std::uint32_t crc = jt::crc32(std::string_view(png).substr(12, 17));
  for (int k = 0; k < 4; ++k) png[29 + k] = char((crc >> (24 - 8 * k)) & 0xff);
  EXPECT_THROW(jt::decode_image(png, "huge.png"), jt::MeshIoError);
}

TEST(ImageCodec, WritePngRefusesAMismatchedBuffer) {
  jt::test::TempDir dir;
  const std::string path = (dir.path() / "bad.png").string();
  EXPECT_THROW(jt::write_png(path, jt::Image8{4, 4, 3, std::vector<std::uint8_t>(10)}), jt::MeshIoError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
