#include "tuner/image_options.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace jt::tuner {

ImageMode parse_image_mode(const std::string& name) {
  if (name == "keep") return ImageMode::Keep;
  if (name == "auto") return ImageMode::Auto;
  throw std::invalid_argument("image mode '" + name + "': expected auto or keep");
}

std::string to_string(ImageMode mode) { return mode == ImageMode::Keep ? "keep" : "auto"; }

namespace {
const std::vector<std::string>& known_encoders() {
  static const std::vector<std::string> names = {"webp", "jpeg", "png", "png-palette", "avif"};
  return names;
}
}  // namespace

std::vector<std::string> parse_image_encoders(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto& known = known_encoders();
    if (std::find(known.begin(), known.end(), item) == known.end())
      throw std::invalid_argument("image encoder '" + item +
                                  "': expected webp, jpeg, png, png-palette or avif");
    if (std::find(out.begin(), out.end(), item) == out.end()) out.push_back(item);
  }
  if (out.empty()) throw std::invalid_argument("image encoders: the list is empty");
  return out;
}

std::string format_image_encoders(const std::vector<std::string>& encoders) {
  std::string out;
  for (const std::string& e : encoders) out += (out.empty() ? "" : ",") + e;
  return out;
}

std::vector<double> image_scales(std::uint32_t width, std::uint32_t height, int min_side) {
  std::vector<double> scales = {1.0};
  const double shorter = double(std::min(width, height));
  // Halving the area per step: bytes fall by about half, so the bisection over them stays balanced.
  for (int k = 1;; ++k) {
    const double s = std::pow(0.5, 0.5 * k);
    if (std::lround(shorter * s) < min_side) break;
    scales.push_back(s);
  }
  return scales;
}

std::vector<EncoderChoice> encoder_choices(const std::vector<std::string>& names) {
  using codecs::ImageEncoder;
  std::vector<EncoderChoice> out;
  for (const std::string& n : names) {
    if (n == "webp") {
      out.push_back({ImageEncoder::WebpLossy, true});
      out.push_back({ImageEncoder::WebpLossless, false});
    } else if (n == "jpeg") {
      out.push_back({ImageEncoder::Jpeg, true});
    } else if (n == "png") {
      out.push_back({ImageEncoder::PngLossless, false});
    } else if (n == "png-palette") {
      out.push_back({ImageEncoder::PngPalette, true});
    } else if (n == "avif") {
      if (!codecs::avif_available())
        throw std::invalid_argument("image encoder avif: libvips here has no AV1 encoder");
      out.push_back({ImageEncoder::Avif, true});
    }
  }
  return out;
}

}  // namespace jt::tuner
