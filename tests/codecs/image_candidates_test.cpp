// Image candidates (codecs/image_candidates): resampling in the space each use is defined in,
// alpha kept only where read, every encoder's output decoding to the size and type it claims,
// and the same bytes on every run. Inputs are generated here.
#include "codecs/image_candidates.h"

#include <gtest/gtest.h>
#include <vips/vips.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/avif_image.h"
#include "core/image_codec.h"
#include "core/image_info.h"
#include "core/mesh_io.h"

namespace {

using jt::Image8;
using jt::codecs::EncodedImage;
using jt::codecs::ImageEncoder;
using jt::codecs::ImageUse;

ImageUse color_use(bool alpha = false) {
  ImageUse u;
  u.color = true;
  u.alpha = alpha;
  u.labels = {"baseColor:material 0"};
  return u;
}
ImageUse normal_use() {
  ImageUse u;
  u.normal = true;
  u.labels = {"normal:material 0"};
  return u;
}
ImageUse data_use() {
  ImageUse u;
  u.data = true;
  u.labels = {"metallicRoughness:material 0"};
  return u;
}

Image8 checker(int w, int h, int channels) {
  Image8 im{w, h, channels, std::vector<std::uint8_t>(std::size_t(w) * h * channels)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c)
        im.pixels[(std::size_t(y) * w + x) * channels + c] = (x + y) % 2 ? 255 : 0;
  return im;
}

// A smooth colourful RGBA image: what a texture looks like to an encoder.
Image8 gradient(int w, int h, int channels) {
  Image8 im{w, h, channels, std::vector<std::uint8_t>(std::size_t(w) * h * channels)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &im.pixels[(std::size_t(y) * w + x) * channels];
      const std::uint8_t v[4] = {std::uint8_t(x * 255 / (w - 1)), std::uint8_t(y * 255 / (h - 1)),
                                 std::uint8_t(128 + 100 * std::sin(x * 0.3) * std::cos(y * 0.2)),
                                 std::uint8_t((x + y) * 255 / (w + h - 2))};
      for (int c = 0; c < channels; ++c) p[c] = v[c];
    }
  return im;
}

// Tangent-space normals of a bumpy surface, stored as glTF says (texel = (n + 1) / 2).
Image8 bumpy_normals(int w, int h) {
  Image8 im{w, h, 3, std::vector<std::uint8_t>(std::size_t(w) * h * 3)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double n[3] = {0.7 * std::sin(x * 0.9), 0.7 * std::cos(y * 1.3), 1.0};
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int c = 0; c < 3; ++c)
        im.pixels[(std::size_t(y) * w + x) * 3 + c] = std::uint8_t(std::lround((n[c] / len + 1.0) * 127.5));
    }
  return im;
}

EncodedImage encode(const Image8& im, const ImageUse& use, double scale, ImageEncoder e, int q = 80) {
  return jt::codecs::encode_image_candidate(jt::encode_png(im, "test"), use, scale, e, q,
                                            "test.glb: image 0");
}

double normal_length_error(const Image8& im) {
  double worst = 0.0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.at(x, y);
      double s = 0.0;
      for (int c = 0; c < 3; ++c) s += std::pow(p[c] / 255.0 * 2.0 - 1.0, 2);
      worst = std::max(worst, std::fabs(std::sqrt(s) - 1.0));
    }
  return worst;
}

TEST(ImageCandidates, ColourIsResizedInLinearLight) {
  // A 1-pixel black/white checker halved: linear mid-grey (0.5) is sRGB 188, not the 128 of
  // averaging the stored values.
  const EncodedImage out = encode(checker(32, 32, 3), color_use(), 0.5, ImageEncoder::PngLossless);
  const Image8 im = jt::decode_image(out.bytes, "out");
  ASSERT_EQ(im.width, 16);
  ASSERT_EQ(im.height, 16);
  EXPECT_EQ(im.channels, 1) << "a grey image stays grey";
  for (int y = 3; y < 13; ++y)
    for (int x = 3; x < 13; ++x) EXPECT_NEAR(im.at(x, y)[0], 188, 1) << x << "," << y;
}

TEST(ImageCandidates, FullSizeLosslessKeepsThePixels) {
  // sRGB -> linear -> sRGB without resizing gives every 8-bit value back, alpha included.
  for (int channels : {1, 2, 3, 4}) {
    const Image8 in = gradient(40, 24, channels);
    const Image8 out =
        jt::decode_image(encode(in, color_use(true), 1.0, ImageEncoder::PngLossless).bytes, "out");
    EXPECT_EQ(out.channels, channels);
    EXPECT_EQ(out.pixels, in.pixels) << channels << " channels";
  }
}

TEST(ImageCandidates, LinearDataIsNotGammaConverted) {
  const EncodedImage out = encode(checker(32, 32, 3), data_use(), 0.5, ImageEncoder::PngLossless);
  const Image8 im = jt::decode_image(out.bytes, "out");
  for (int y = 3; y < 13; ++y)
    for (int x = 3; x < 13; ++x) EXPECT_NEAR(im.at(x, y)[0], 128, 1) << x << "," << y;
  // Channels stay apart: an image whose channels differ keeps them.
  const Image8 g = gradient(32, 32, 3);
  const Image8 same = jt::decode_image(encode(g, data_use(), 1.0, ImageEncoder::PngLossless).bytes, "out");
  EXPECT_EQ(same.pixels, g.pixels);
}

TEST(ImageCandidates, NormalMapsStayUnitLength) {
  const Image8 in = bumpy_normals(64, 64);
  ASSERT_LT(normal_length_error(in), 1.0 / 127);
  for (double scale : {0.5, 0.37, 0.25})
    for (ImageEncoder e : {ImageEncoder::PngLossless, ImageEncoder::WebpLossless}) {
      const Image8 out = jt::decode_image(encode(in, normal_use(), scale, e).bytes, "out");
      EXPECT_EQ(out.width, std::lround(64 * scale));
      EXPECT_LT(normal_length_error(out), 1.0 / 127) << scale << " " << jt::codecs::encoder_name(e);
    }
  // Normals tilted left and right in alternate columns average to one pointing straight out:
  // renormalized it is (0, 0, 1), stored as (128, 128, 255), where the plain average has z = 0.8.
  Image8 tilted{16, 16, 3, std::vector<std::uint8_t>(16 * 16 * 3)};
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      std::uint8_t* p = &tilted.pixels[(std::size_t(y) * 16 + x) * 3];
      p[0] = x % 2 ? 204 : 51;  // +-0.6
      p[1] = 128;
      p[2] = 230;  // 0.8
    }
  const Image8 out =
      jt::decode_image(encode(tilted, normal_use(), 0.5, ImageEncoder::PngLossless).bytes, "out");
  for (int y = 2; y < 6; ++y)
    for (int x = 2; x < 6; ++x) {
      EXPECT_NEAR(out.at(x, y)[0], 128, 1);
      EXPECT_EQ(out.at(x, y)[2], 255);
    }
}

TEST(ImageCandidates, AlphaIsKeptOnlyWhereUsed) {
  const Image8 in = gradient(32, 32, 4);
  for (ImageEncoder e : {ImageEncoder::PngLossless, ImageEncoder::WebpLossy, ImageEncoder::WebpLossless}) {
    EXPECT_EQ(jt::decode_image(encode(in, color_use(true), 0.5, e).bytes, "out").channels, 4)
        << jt::codecs::encoder_name(e);
    EXPECT_EQ(jt::decode_image(encode(in, color_use(false), 0.5, e).bytes, "out").channels, 3)
        << jt::codecs::encoder_name(e);
  }
  // Alpha is resized as coverage and colour premultiplied: transparent red next to opaque green
  // lends no red to the texels in between.
  Image8 edge{8, 8, 4, std::vector<std::uint8_t>(8 * 8 * 4)};
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      std::uint8_t* p = &edge.pixels[(std::size_t(y) * 8 + x) * 4];
      p[0] = x < 4 ? 255 : 0;
      p[1] = x < 4 ? 0 : 255;
      p[3] = x < 4 ? 0 : 255;
    }
  const Image8 out =
      jt::decode_image(encode(edge, color_use(true), 0.5, ImageEncoder::PngLossless).bytes, "out");
  ASSERT_EQ(out.channels, 4);
  bool partial = false;
  for (int x = 0; x < 4; ++x) {
    const std::uint8_t* p = out.at(x, 1);
    partial = partial || (p[3] > 0 && p[3] < 255);
    if (p[3] > 0) {
      EXPECT_EQ(p[0], 0) << "red bled into column " << x;
    }
  }
  EXPECT_TRUE(partial);
}

TEST(ImageCandidates, EveryEncoderDecodesToItsSizeAndType) {
  const Image8 in = gradient(64, 48, 3);
  struct Case {
    ImageEncoder encoder;
    const char* mime;
  };
  for (const Case& c :
       {Case{ImageEncoder::PngLossless, "image/png"}, Case{ImageEncoder::PngPalette, "image/png"},
        Case{ImageEncoder::Jpeg, "image/jpeg"}, Case{ImageEncoder::WebpLossy, "image/webp"},
        Case{ImageEncoder::WebpLossless, "image/webp"}, Case{ImageEncoder::Avif, "image/avif"}}) {
    if (c.encoder == ImageEncoder::Avif && !jt::codecs::avif_available()) {
      ADD_FAILURE() << "libvips here has no AVIF encoder: "
                    << jt::codecs::encoder_refusal(color_use(), c.encoder);
      continue;
    }
    for (double scale : {1.0, 0.3, 0.01}) {
      const EncodedImage out = encode(in, color_use(), scale, c.encoder, 70);
      const std::uint32_t w = std::max(1L, std::lround(64 * scale)),
                          h = std::max(1L, std::lround(48 * scale));
      EXPECT_EQ(out.mime, c.mime);
      EXPECT_EQ(out.width, w);
      EXPECT_EQ(out.height, h);
      const jt::ImageInfo info = jt::read_image_info(out.bytes, out.mime, "out");
      EXPECT_EQ(info.mime, c.mime);
      EXPECT_EQ(info.width, w);
      EXPECT_EQ(info.height, h);
      const Image8 back = jt::decode_image(out.bytes, "out");
      EXPECT_EQ(back.width, int(w)) << jt::codecs::encoder_name(c.encoder);
      EXPECT_EQ(back.height, int(h));
    }
  }
}

TEST(ImageCandidates, LossyOutputIsCloseToTheInput) {
  const Image8 in = gradient(64, 64, 3);
  for (ImageEncoder e :
       {ImageEncoder::Jpeg, ImageEncoder::WebpLossy, ImageEncoder::Avif, ImageEncoder::PngPalette}) {
    if (e == ImageEncoder::Avif && !jt::codecs::avif_available()) continue;
    const Image8 back = jt::decode_image(encode(in, color_use(), 1.0, e, 90).bytes, "out");
    ASSERT_EQ(back.pixels.size(), in.pixels.size()) << jt::codecs::encoder_name(e);
    double err = 0.0;
    for (std::size_t i = 0; i < in.pixels.size(); ++i)
      err += std::fabs(double(back.pixels[i]) - in.pixels[i]);
    // A 256-colour palette dithers a smooth gradient: more error per texel, no banding.
    EXPECT_LT(err / in.pixels.size(), e == ImageEncoder::PngPalette ? 8.0 : 4.0)
        << jt::codecs::encoder_name(e);
  }
}

TEST(ImageCandidates, AvifAlphaAndDecoding) {
  if (!jt::codecs::avif_available()) GTEST_SKIP() << "no AVIF encoder in this libvips";
  const EncodedImage out = encode(gradient(40, 30, 4), color_use(true), 1.0, ImageEncoder::Avif, 60);
  EXPECT_TRUE(jt::is_avif(out.bytes));
  const Image8 back = jt::decode_image(out.bytes, "out");
  EXPECT_EQ(back.channels, 4);
  EXPECT_EQ(back.width, 40);
  // A damaged AVIF is one line naming the image, in the header reader and the decoder.
  for (const std::string& bad : {out.bytes.substr(0, 40), std::string("\0\0\0\x10"
                                                                      "ftypavif\0\0\0\0",
                                                                      16)}) {
    try {
      jt::read_image_info(bad, "image/avif", "bad.glb: image 1");
      ADD_FAILURE() << "read a damaged AVIF header";
    } catch (const jt::MeshIoError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("bad.glb: image 1: AVIF: ", 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos);
    }
  }
  const std::string cut = out.bytes.substr(0, out.bytes.size() / 2);
  try {
    jt::decode_image(cut, "cut.glb: image 3");
    ADD_FAILURE() << "decoded half an AVIF";
  } catch (const jt::MeshIoError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("cut.glb: image 3: AVIF: ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

TEST(ImageCandidates, SameBytesEveryRunAndThreadCount) {
  const Image8 in = gradient(96, 80, 4);
  const int threads = vips_concurrency_get();
  for (ImageEncoder e : {ImageEncoder::PngLossless, ImageEncoder::PngPalette, ImageEncoder::Jpeg,
                         ImageEncoder::WebpLossy, ImageEncoder::WebpLossless, ImageEncoder::Avif}) {
    if (e == ImageEncoder::Avif && !jt::codecs::avif_available()) continue;
    const ImageUse use = color_use(e != ImageEncoder::Jpeg);
    const std::string first = encode(in, use, 0.6, e).bytes;
    EXPECT_EQ(encode(in, use, 0.6, e).bytes, first) << jt::codecs::encoder_name(e);
    vips_concurrency_set(1);
    EXPECT_EQ(encode(in, use, 0.6, e).bytes, first) << jt::codecs::encoder_name(e) << " with one thread";
    vips_concurrency_set(threads > 1 ? threads : 4);
    EXPECT_EQ(encode(in, use, 0.6, e).bytes, first) << jt::codecs::encoder_name(e) << " with more threads";
    vips_concurrency_set(threads);
  }
}

TEST(ImageCandidates, RefusesWhatAnEncoderCannotCarry) {
  const Image8 rgba = gradient(16, 16, 4);
  EXPECT_THROW(encode(rgba, color_use(true), 1.0, ImageEncoder::Jpeg), std::invalid_argument);
  EXPECT_NO_THROW(encode(rgba, color_use(false), 1.0, ImageEncoder::Jpeg));  // alpha unused: dropped
  EXPECT_EQ(jt::codecs::encoder_refusal(color_use(true), ImageEncoder::Jpeg, false), "");
  EXPECT_NE(jt::codecs::encoder_refusal(normal_use(), ImageEncoder::WebpLossy), "");
  EXPECT_NE(jt::codecs::encoder_refusal(data_use(), ImageEncoder::WebpLossy), "");
  EXPECT_EQ(jt::codecs::encoder_refusal(normal_use(), ImageEncoder::Jpeg), "");
  EXPECT_THROW(encode(bumpy_normals(8, 8), normal_use(), 1.0, ImageEncoder::WebpLossy),
               std::invalid_argument);
  for (double bad : {0.0, -0.5, 1.5, std::nan("")})
    EXPECT_THROW(encode(rgba, color_use(), bad, ImageEncoder::PngLossless), std::invalid_argument) << bad;
}

TEST(ImageCandidates, BadBytesAreOneLineNamingTheImage) {
  try {
    jt::codecs::encode_image_candidate(std::string("GIF89a....."), color_use(), 0.5,
                                       ImageEncoder::PngLossless, 0, "Duck.glb: image 0");
    ADD_FAILURE() << "a GIF was accepted";
  } catch (const jt::MeshIoError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("Duck.glb: image 0: ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

}  // namespace
