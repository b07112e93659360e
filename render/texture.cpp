#include "render/texture.h"

#include <algorithm>
#include <cmath>

namespace jt::render {

TextureImage to_rgba(const Image8& image) {
  TextureImage out;
  out.width = image.width;
  out.height = image.height;
  const std::size_t n = std::size_t(image.width) * std::size_t(image.height);
  out.rgba.resize(n * 4);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = image.pixels.data() + i * std::size_t(image.channels);
    std::uint8_t* q = out.rgba.data() + i * 4;
    switch (image.channels) {
      case 1:
        q[0] = q[1] = q[2] = p[0], q[3] = 255;
        break;
      case 2:
        q[0] = q[1] = q[2] = p[0], q[3] = p[1];
        break;
      case 3:
        q[0] = p[0], q[1] = p[1], q[2] = p[2], q[3] = 255;
        break;
      default:
        q[0] = p[0], q[1] = p[1], q[2] = p[2], q[3] = p[3];
        break;
    }
  }
  return out;
}

const std::array<float, 256>& srgb_to_linear_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      t[std::size_t(i)] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return table;
}

float linear_to_srgb(float linear) {
  const float c = linear <= 0.f ? 0.f : (linear >= 1.f ? 1.f : linear);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.f / 2.4f) - 0.055f;
}

float srgb_to_linear(float encoded) {
  const float c = encoded <= 0.f ? 0.f : (encoded >= 1.f ? 1.f : encoded);
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

namespace {

// A texel index in [0, n) for integer coordinate i under the wrap mode.
inline int wrap_index(int i, int n, Wrap mode) {
  switch (mode) {
    case Wrap::ClampToEdge:
      return i < 0 ? 0 : (i >= n ? n - 1 : i);
    case Wrap::MirroredRepeat: {
      const int period = 2 * n;
      int k = i % period;
      if (k < 0) k += period;
      return k < n ? k : period - 1 - k;
    }
    case Wrap::Repeat:
    default: {
      int k = i % n;
      return k < 0 ? k + n : k;
    }
  }
}

Eigen::Vector4f bilinear(const std::uint8_t* rgba, int width, int height, Wrap wrap_s, Wrap wrap_t, float u,
                         float v, bool srgb);

}  // namespace

Eigen::Vector4f sample_bilinear(const TextureImage& image, Wrap wrap_s, Wrap wrap_t, float u, float v,
                                bool srgb) {
  return bilinear(image.rgba.data(), image.width, image.height, wrap_s, wrap_t, u, v, srgb);
}

void build_mipmaps(TextureImage& image, bool srgb) {
  std::vector<MipLevel>& chain = srgb ? image.srgb_mips : image.linear_mips;
  chain.clear();
  const std::array<float, 256>& lut = srgb_to_linear_table();
  const std::uint8_t* above = image.rgba.data();
  int w = image.width, h = image.height;
  while (w > 1 || h > 1) {
    MipLevel level;
    level.width = std::max(1, w / 2);
    level.height = std::max(1, h / 2);
    level.rgba.resize(std::size_t(level.width) * std::size_t(level.height) * 4);
    for (int y = 0; y < level.height; ++y)
      for (int x = 0; x < level.width; ++x) {
        const int xs[2] = {std::min(2 * x, w - 1), std::min(2 * x + 1, w - 1)};
        const int ys[2] = {std::min(2 * y, h - 1), std::min(2 * y + 1, h - 1)};
        std::uint8_t* out =
            level.rgba.data() + (std::size_t(y) * std::size_t(level.width) + std::size_t(x)) * 4;
        for (int c = 0; c < 4; ++c) {
          float sum = 0;
          for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) {
              const std::uint8_t t =
                  above[(std::size_t(ys[j]) * std::size_t(w) + std::size_t(xs[i])) * 4 + std::size_t(c)];
              sum += srgb && c < 3 ? lut[t] : float(t) / 255.f;
            }
          const float mean = 0.25f * sum;
          out[c] = std::uint8_t(std::lround(255.f * (srgb && c < 3 ? linear_to_srgb(mean) : mean)));
        }
      }
    chain.push_back(std::move(level));
    above = chain.back().rgba.data();
    w = chain.back().width;
    h = chain.back().height;
  }
}

void build_mipmaps_like(TextureImage& image, const TextureImage& model) {
  if (!model.srgb_mips.empty()) build_mipmaps(image, true);
  if (!model.linear_mips.empty()) build_mipmaps(image, false);
}

float footprint_texels_squared(const TextureImage& image, const UvFootprint& footprint) {
  const float w = float(image.width), h = float(image.height);
  return std::max(footprint.dx.x() * footprint.dx.x() * w * w + footprint.dx.y() * footprint.dx.y() * h * h,
                  footprint.dy.x() * footprint.dy.x() * w * w + footprint.dy.y() * footprint.dy.y() * h * h);
}

Eigen::Vector4f sample_texture(const TextureImage& image, const TextureRef& ref, const Eigen::Vector2f& uv,
                               const UvFootprint& footprint, bool srgb) {
  const std::vector<MipLevel>& chain = srgb ? image.srgb_mips : image.linear_mips;
  auto level0 = [&] {
    return bilinear(image.rgba.data(), image.width, image.height, ref.wrap_s, ref.wrap_t, uv.x(), uv.y(),
                    srgb);
  };
  if (!ref.mipmaps || chain.empty()) return level0();
  const float rho2 = footprint_texels_squared(image, footprint);
  const float last = float(chain.size());
  // A footprint that is not finite (a ray grazing the plane) reads the coarsest level.
  const float lambda = std::isfinite(rho2) ? std::min(0.5f * std::log2(std::max(rho2, 1e-30f)), last) : last;
  if (!(lambda > 0.f)) return level0();
  auto level = [&](int k) {
    if (k == 0) return level0();
    const MipLevel& m = chain[std::size_t(k - 1)];
    return bilinear(m.rgba.data(), m.width, m.height, ref.wrap_s, ref.wrap_t, uv.x(), uv.y(), srgb);
  };
  const int k = int(std::floor(lambda));
  const float f = lambda - float(k);
  if (k >= int(chain.size()) || f == 0.f) return level(std::min(k, int(chain.size())));
  return (1.f - f) * level(k) + f * level(k + 1);
}

namespace {

Eigen::Vector4f bilinear(const std::uint8_t* rgba, int width, int height, Wrap wrap_s, Wrap wrap_t, float u,
                         float v, bool srgb) {
  // NaN or huge UVs (broken files) must not turn into undefined integer conversions.
  if (!std::isfinite(u) || std::abs(u) > 1e6f) u = 0.f;
  if (!std::isfinite(v) || std::abs(v) > 1e6f) v = 0.f;
  const float x = u * float(width) - 0.5f, y = v * float(height) - 0.5f;
  const float fx0 = std::floor(x), fy0 = std::floor(y);
  const float ax = x - fx0, ay = y - fy0;
  const int x0 = wrap_index(int(fx0), width, wrap_s), x1 = wrap_index(int(fx0) + 1, width, wrap_s);
  const int y0 = wrap_index(int(fy0), height, wrap_t), y1 = wrap_index(int(fy0) + 1, height, wrap_t);
  const std::uint8_t* p00 = rgba + (std::size_t(y0) * std::size_t(width) + std::size_t(x0)) * 4;
  const std::uint8_t* p10 = rgba + (std::size_t(y0) * std::size_t(width) + std::size_t(x1)) * 4;
  const std::uint8_t* p01 = rgba + (std::size_t(y1) * std::size_t(width) + std::size_t(x0)) * 4;
  const std::uint8_t* p11 = rgba + (std::size_t(y1) * std::size_t(width) + std::size_t(x1)) * 4;
  const float w00 = (1 - ax) * (1 - ay), w10 = ax * (1 - ay), w01 = (1 - ax) * ay, w11 = ax * ay;
  Eigen::Vector4f out;
  const std::array<float, 256>& lut = srgb_to_linear_table();
  for (int c = 0; c < 4; ++c) {
    // Alpha is always linear.
    if (srgb && c < 3) {
      out[c] = w00 * lut[p00[c]] + w10 * lut[p10[c]] + w01 * lut[p01[c]] + w11 * lut[p11[c]];
    } else {
      out[c] = (w00 * p00[c] + w10 * p10[c] + w01 * p01[c] + w11 * p11[c]) * (1.f / 255.f);
    }
  }
  return out;
}

}  // namespace
}  // namespace jt::render
