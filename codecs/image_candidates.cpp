// Image candidates through libvips (see image_candidates.h). Sources: the sRGB transfer function of
// IEC 61966-2-1:1999 (§4.7, the glTF 2.0 base colour encoding); Lanczos3 is libvips's vips_resize
// (kernel "lanczos3", with gap 0 so the whole reduction is the Lanczos filter and no box
// pre-shrink); the normal-map convention of glTF 2.0 §3.9.3 (n = 2 * texel - 1, unit length);
// premultiplied alpha per Porter & Duff (1984), so transparent texels lend no colour to their
// neighbours. Encoders are libvips's savers: pngsave (libpng; libimagequant for palettes),
// jpegsave (libjpeg), webpsave (libwebp), heifsave with AV1 (libheif with libaom).
#include "codecs/image_candidates.h"

#include <cmath>
#include <mutex>
#include <stdexcept>
#include <vips/vips8>

#include "core/mesh_io.h"

namespace jt::codecs {
namespace {

using vips::VImage;
using vips::VOption;

// libvips starts once per process. Its operation cache would keep every candidate's intermediate
// images alive between calls without ever hitting (each call wraps new pixels), so it is off.
void start_vips() {
  static std::once_flag once;
  static bool ok = false;
  std::call_once(once, [] {
    ok = vips_init("jodtune") == 0;
    if (ok) vips_cache_set_max(0);
  });
  if (!ok) throw std::runtime_error("libvips could not start: " + std::string(vips_error_buffer()));
}

std::string first_line(std::string s) {
  const std::size_t nl = s.find('\n');
  if (nl != std::string::npos) s.resize(nl);
  return s;
}

// IEC 61966-2-1 decoding (sRGB -> linear) and encoding (linear -> sRGB) on values in [0, 1].
VImage srgb_to_linear(const VImage& v) {
  return (v <= 0.04045).ifthenelse(v / 12.92, ((v + 0.055) / 1.055).pow(2.4));
}
VImage linear_to_srgb(const VImage& v) {
  return (v <= 0.0031308).ifthenelse(v * 12.92, v.pow(1.0 / 2.4) * 1.055 - 0.055);
}

// Lanczos ringing overshoots [0, 1]; values are clamped before the transfer function and rounding.
VImage clamp01(const VImage& v) { return (v < 0.0).ifthenelse(0.0, (v > 1.0).ifthenelse(1.0, v)); }

VImage band_range(const VImage& v, int first, int n) {
  return v.extract_band(first, VImage::option()->set("n", n));
}

bool all_grey(const Image8& image) {
  if (image.channels < 3) return false;
  for (std::size_t i = 0; i + 2 < image.pixels.size(); i += std::size_t(image.channels))
    if (image.pixels[i] != image.pixels[i + 1] || image.pixels[i] != image.pixels[i + 2]) return false;
  return true;
}

struct Resized {
  VImage image;  // 8-bit, colour bands then alpha when kept
  bool alpha = false;
};

bool has_alpha(const Image8& image) { return image.channels == 2 || image.channels == 4; }

// How `in` is resampled for `use`: a grey "normal map" has no vectors to keep, so it is data.
ImageKind kind_for(const Image8& in, const ImageUse& use) {
  const int colour_bands = has_alpha(in) ? in.channels - 1 : in.channels;
  return use.kind() == ImageKind::Normal && colour_bands < 3 ? ImageKind::Data : use.kind();
}

Resized resample(const Image8& in, const ImageUse& use, int out_w, int out_h) {
  const ImageKind kind = kind_for(in, use);
  const bool alpha_present = has_alpha(in);
  const int colour_bands = alpha_present ? in.channels - 1 : in.channels;
  const bool keep_alpha = alpha_present && use.alpha && kind != ImageKind::Normal;
  VImage all = VImage::new_from_memory(const_cast<std::uint8_t*>(in.pixels.data()), in.pixels.size(),
                                       in.width, in.height, in.channels, VIPS_FORMAT_UCHAR);
  all = all.cast(VIPS_FORMAT_FLOAT) / 255.0;
  // A grey image stays grey; a normal map needs its three components.
  const int bands = kind != ImageKind::Normal && colour_bands == 3 && all_grey(in) ? 1 : colour_bands;
  VImage colour = band_range(all, 0, bands);
  VImage alpha = keep_alpha ? all.extract_band(colour_bands) : VImage();

  const bool same_size = out_w == in.width && out_h == in.height;
  auto resize = [&](const VImage& v) {
    if (same_size) return v;
    VImage r = v.resize(double(out_w) / in.width, VImage::option()
                                                      ->set("vscale", double(out_h) / in.height)
                                                      ->set("kernel", VIPS_KERNEL_LANCZOS3)
                                                      ->set("gap", 0.0));
    if (r.width() != out_w || r.height() != out_h)  // vips rounds the scaled size itself
      r = r.embed(0, 0, out_w, out_h, VImage::option()->set("extend", VIPS_EXTEND_COPY));
    return r;
  };

  switch (kind) {
    case ImageKind::Color: {
      colour = srgb_to_linear(colour);
      if (keep_alpha && !same_size) {
        VImage joined = resize((colour * alpha).bandjoin(alpha));
        alpha = clamp01(joined.extract_band(bands));
        // Where alpha rounds to 0 there is no premultiplied colour to recover, but viewers filter
        // straight-alpha textures, so those texels' colour still shows at edges: they get the
        // straight resize of the colour, as they had before.
        colour = (alpha > 0.5 / 255.0).ifthenelse(band_range(joined, 0, bands) / alpha, resize(colour));
      } else {
        colour = resize(colour);
      }
      colour = linear_to_srgb(clamp01(colour));
      break;
    }
    case ImageKind::Normal: {
      VImage n = resize(colour * 2.0 - 1.0);
      VImage length = ((n * n).bandmean() * 3.0).pow(0.5);
      // Opposite normals can average to nothing; such a texel points straight out of the surface.
      n = (length > 1e-6).ifthenelse(n / length, n.new_from_image(std::vector<double>{0, 0, 1}));
      colour = clamp01((n + 1.0) * 0.5);
      break;
    }
    case ImageKind::Data: {
      colour = clamp01(keep_alpha ? resize(colour.bandjoin(alpha)) : resize(colour));
      if (keep_alpha) {
        alpha = colour.extract_band(bands);
        colour = band_range(colour, 0, bands);
      }
      break;
    }
  }
  if (keep_alpha) colour = colour.bandjoin(clamp01(alpha));
  VImage out = (colour * 255.0).rint().cast(VIPS_FORMAT_UCHAR);
  out = out.copy(VImage::option()->set(
      "interpretation", out.bands() <= 2 ? VIPS_INTERPRETATION_B_W : VIPS_INTERPRETATION_sRGB));
  return {out, keep_alpha};
}

std::string blob_bytes(VipsBlob* blob) {
  std::size_t size = 0;
  const void* data = vips_blob_get(blob, &size);
  std::string out(static_cast<const char*>(data), size);
  vips_area_unref(VIPS_AREA(blob));
  return out;
}

int clamp_quality(int q, int lo) { return q < lo ? lo : q > 100 ? 100 : q; }

EncodedImage save(const VImage& image, ImageKind kind, ImageEncoder encoder, int quality) {
  // Normal maps and data keep every channel at full resolution (no 4:2:0).
  const VipsForeignSubsample subsample =
      kind == ImageKind::Color ? VIPS_FOREIGN_SUBSAMPLE_AUTO : VIPS_FOREIGN_SUBSAMPLE_OFF;
  EncodedImage out;
  out.width = std::uint32_t(image.width());
  out.height = std::uint32_t(image.height());
  switch (encoder) {
    case ImageEncoder::PngLossless:
      out.mime = "image/png";
      out.bytes =
          blob_bytes(image.pngsave_buffer(VImage::option()->set("compression", 9)->set("strip", true)));
      break;
    case ImageEncoder::PngPalette:
      out.mime = "image/png";
      out.bytes = blob_bytes(image.pngsave_buffer(VImage::option()
                                                      ->set("compression", 9)
                                                      ->set("palette", true)
                                                      ->set("Q", clamp_quality(quality, 0))
                                                      ->set("strip", true)));
      break;
    case ImageEncoder::Jpeg:
      out.mime = "image/jpeg";
      out.bytes = blob_bytes(image.jpegsave_buffer(VImage::option()
                                                       ->set("Q", clamp_quality(quality, 1))
                                                       ->set("optimize_coding", true)
                                                       ->set("subsample_mode", subsample)
                                                       ->set("strip", true)));
      break;
    case ImageEncoder::WebpLossy:
      out.mime = "image/webp";
      out.bytes = blob_bytes(
          image.webpsave_buffer(VImage::option()->set("Q", clamp_quality(quality, 1))->set("strip", true)));
      break;
    case ImageEncoder::WebpLossless:
      out.mime = "image/webp";
      out.bytes =
          blob_bytes(image.webpsave_buffer(VImage::option()->set("lossless", true)->set("strip", true)));
      break;
    case ImageEncoder::Avif:
      out.mime = "image/avif";
      out.bytes = blob_bytes(image.heifsave_buffer(VImage::option()
                                                       ->set("compression", VIPS_FOREIGN_HEIF_COMPRESSION_AV1)
                                                       ->set("encoder", VIPS_FOREIGN_HEIF_ENCODER_AOM)
                                                       ->set("Q", clamp_quality(quality, 1))
                                                       ->set("bitdepth", 8)
                                                       ->set("subsample_mode", subsample)
                                                       ->set("strip", true)));
      break;
  }
  return out;
}

}  // namespace

const char* encoder_name(ImageEncoder encoder) {
  switch (encoder) {
    case ImageEncoder::PngLossless:
      return "png";
    case ImageEncoder::PngPalette:
      return "png-palette";
    case ImageEncoder::Jpeg:
      return "jpeg";
    case ImageEncoder::WebpLossy:
      return "webp";
    case ImageEncoder::WebpLossless:
      return "webp-lossless";
    case ImageEncoder::Avif:
      return "avif";
  }
  return "";
}

bool avif_available() {
  static const bool available = [] {
    try {
      start_vips();
      if (!vips_type_find("VipsOperation", "heifsave_buffer")) return false;
      const VImage grey = VImage::black(16, 16).cast(VIPS_FORMAT_UCHAR);
      const VImage rgb = grey.bandjoin(grey).bandjoin(grey).copy(
          VImage::option()->set("interpretation", VIPS_INTERPRETATION_sRGB));
      return !save(rgb, ImageKind::Color, ImageEncoder::Avif, 50).bytes.empty();
    } catch (const vips::VError&) {
      vips_error_clear();
      return false;
    }
  }();
  return available;
}

std::string encoder_refusal(const ImageUse& use, ImageEncoder encoder, bool image_has_alpha) {
  const ImageKind kind = use.kind();
  if (encoder == ImageEncoder::Jpeg && image_has_alpha && use.alpha && kind != ImageKind::Normal)
    return "JPEG has no alpha channel, which this image's use reads";
  if (encoder == ImageEncoder::WebpLossy && kind == ImageKind::Normal)
    return "lossy WebP always subsamples chroma (4:2:0), which bends a normal map's vectors";
  if (encoder == ImageEncoder::WebpLossy && kind == ImageKind::Data)
    return "lossy WebP always subsamples chroma (4:2:0), which mixes the channels of linear data";
  if (encoder == ImageEncoder::Avif && !avif_available())
    return "this libvips cannot encode AVIF (no heif module with an AV1 encoder)";
  return "";
}

ResampledImage resample_image_candidate(const Image8& decoded, const ImageUse& use, double scale,
                                        const std::string& name) {
  if (!(scale > 0.0 && scale <= 1.0))
    throw std::invalid_argument("encode_image_candidate: scale must be in (0, 1], not " +
                                std::to_string(scale));
  if (decoded.width <= 0 || decoded.height <= 0 || decoded.channels < 1 || decoded.channels > 4 ||
      decoded.pixels.size() !=
          std::size_t(decoded.width) * std::size_t(decoded.height) * std::size_t(decoded.channels))
    throw std::invalid_argument(name + ": encode_image_candidate: pixels do not match their size");
  start_vips();
  const int w = std::max(1, int(std::lround(decoded.width * scale)));
  const int h = std::max(1, int(std::lround(decoded.height * scale)));
  ResampledImage out;
  out.use = use;
  out.source_alpha = has_alpha(decoded);
  out.kind = kind_for(decoded, use);
  try {
    const Resized r = resample(decoded, use, w, h);
    out.pixels.width = r.image.width();
    out.pixels.height = r.image.height();
    out.pixels.channels = r.image.bands();
    std::size_t size = 0;
    void* memory = r.image.write_to_memory(&size);
    out.pixels.pixels.assign(static_cast<const std::uint8_t*>(memory),
                             static_cast<const std::uint8_t*>(memory) + size);
    g_free(memory);
  } catch (const vips::VError& e) {
    vips_error_clear();
    throw MeshIoError(name + ": libvips: " + first_line(e.what()));
  }
  return out;
}

EncodedImage encode_resampled(const ResampledImage& resampled, ImageEncoder encoder, int quality,
                              const std::string& name) {
  const std::string refusal = encoder_refusal(resampled.use, encoder, resampled.source_alpha);
  if (!refusal.empty())
    throw std::invalid_argument(name + ": " + encoder_name(encoder) + " refused: " + refusal);
  start_vips();
  const Image8& p = resampled.pixels;
  try {
    VImage image = VImage::new_from_memory(const_cast<std::uint8_t*>(p.pixels.data()), p.pixels.size(),
                                           p.width, p.height, p.channels, VIPS_FORMAT_UCHAR);
    image = image.copy(VImage::option()->set(
        "interpretation", p.channels <= 2 ? VIPS_INTERPRETATION_B_W : VIPS_INTERPRETATION_sRGB));
    return save(image, resampled.kind, encoder, quality);
  } catch (const vips::VError& e) {
    vips_error_clear();
    throw MeshIoError(name + ": libvips: " + first_line(e.what()));
  } catch (const std::invalid_argument& e) {
    throw MeshIoError(name + ": " + e.what());
  }
}

EncodedImage encode_image_candidate(const Image8& decoded, const ImageUse& use, double scale,
                                    ImageEncoder encoder, int quality, const std::string& name) {
  const std::string refusal = encoder_refusal(use, encoder, has_alpha(decoded));
  if (!refusal.empty())
    throw std::invalid_argument(name + ": " + encoder_name(encoder) + " refused: " + refusal);
  return encode_resampled(resample_image_candidate(decoded, use, scale, name), encoder, quality, name);
}

EncodedImage encode_image_candidate(std::string_view bytes, const ImageUse& use, double scale,
                                    ImageEncoder encoder, int quality, const std::string& name) {
  return encode_image_candidate(decode_image(bytes, name), use, scale, encoder, quality, name);
}

}  // namespace jt::codecs
