// What became of each image of a glTF asset in a tune, for the report (tuner/asset_report.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace jt::tuner {

struct ImageSide {
  std::uint32_t width = 0, height = 0;
  std::string mime;
  std::size_t bytes = 0;
};

// What became of one image of the asset.
struct ImageOutcome {
  std::size_t image = 0;
  std::vector<std::string> uses;  // codecs::ImageUse::labels
  ImageSide in, out;
  bool kept = true;
  std::string encoder;  // codecs::encoder_name, or "" when kept
  int quality = 0;      // 0: lossless or kept
  double scale = 1.0;
  std::optional<double> psnr;  // the choice's image-space score (tuner/image_candidate_set.h)
  std::size_t candidates = 0;  // on its line (the original included)
  std::size_t judged = 0;      // renders spent on it
  std::string reason;          // why kept, or why this choice
};

}  // namespace jt::tuner
