#include "tuner/image_candidate_set.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace jt::tuner {

namespace {

bool any_alpha(const Image8& image) {
  if (image.channels != 2 && image.channels != 4) return false;
  for (std::size_t i = std::size_t(image.channels) - 1; i < image.pixels.size();
       i += std::size_t(image.channels))
    if (image.pixels[i] != 255) return true;
  return false;
}

}  // namespace

std::string ImageCandidate::describe() const {
  if (keep) return "kept";
  char buf[128];
  if (quality > 0)
    std::snprintf(buf, sizeof buf, "%s q%d at %.2f (%ux%u)", codecs::encoder_name(encoder), quality, scale,
                  image.width, image.height);
  else
    std::snprintf(buf, sizeof buf, "%s at %.2f (%ux%u)", codecs::encoder_name(encoder), scale, image.width,
                  image.height);
  return buf;
}

namespace {

// Channel c (0-3 = R, G, B, A) of a pixel of N channels, N known at compile time.
template <int N>
inline double channel_of(const std::uint8_t* p, int c) {
  if (c == 3) return N == 2 ? p[1] : N == 4 ? p[3] : 255.0;
  return N <= 2 ? p[0] : p[c];
}

// The squared differences magnified_psnr sums, with the candidate's (N) and the original's (M)
// channel counts as template arguments and each column's taps computed once, so the pixel loop has
// no branch on the layout. The arithmetic and the order of the sum are channel()'s loop's.
template <int N, int M>
double magnified_squared_error(const Image8& original, const Image8& candidate, int channels) {
  const int W = original.width, H = original.height, w = candidate.width, h = candidate.height;
  struct Tap {
    int x0, x1;
    double t;
  };
  std::vector<Tap> columns(static_cast<std::size_t>(W));
  for (int x = 0; x < W; ++x) {
    // Texel centres at half-integers, as the renderer samples, clamped at the edges.
    const double fx = std::clamp((x + 0.5) * w / W - 0.5, 0.0, double(w - 1));
    const int x0 = int(fx);
    columns[std::size_t(x)] = {x0 * N, std::min(x0 + 1, w - 1) * N, fx - x0};
  }
  const std::size_t row = std::size_t(w) * N;
  double sum = 0;
  for (int y = 0; y < H; ++y) {
    const double fy = std::clamp((y + 0.5) * h / H - 0.5, 0.0, double(h - 1));
    const int y0 = int(fy), y1 = std::min(y0 + 1, h - 1);
    const double ty = fy - y0;
    const std::uint8_t* r0 = candidate.pixels.data() + std::size_t(y0) * row;
    const std::uint8_t* r1 = candidate.pixels.data() + std::size_t(y1) * row;
    const std::uint8_t* o = original.pixels.data() + std::size_t(y) * std::size_t(W) * M;
    for (int x = 0; x < W; ++x, o += M) {
      const Tap& tap = columns[std::size_t(x)];
      const double tx = tap.t;
      const std::uint8_t *a = r0 + tap.x0, *b = r0 + tap.x1, *c = r1 + tap.x0, *d = r1 + tap.x1;
      for (int k = 0; k < channels; ++k) {
        const double v = (1 - ty) * ((1 - tx) * channel_of<N>(a, k) + tx * channel_of<N>(b, k)) +
                         ty * ((1 - tx) * channel_of<N>(c, k) + tx * channel_of<N>(d, k));
        const double e = v - channel_of<M>(o, k);
        sum += e * e;
      }
    }
  }
  return sum;
}

template <int N>
double magnified_squared_error(const Image8& original, const Image8& candidate, int channels) {
  switch (original.channels) {
    case 1:
      return magnified_squared_error<N, 1>(original, candidate, channels);
    case 2:
      return magnified_squared_error<N, 2>(original, candidate, channels);
    case 3:
      return magnified_squared_error<N, 3>(original, candidate, channels);
    default:
      return magnified_squared_error<N, 4>(original, candidate, channels);
  }
}

}  // namespace

double magnified_psnr(const Image8& original, const Image8& candidate, bool alpha) {
  const int channels = alpha ? 4 : 3;
  const int W = original.width, H = original.height, w = candidate.width, h = candidate.height;
  if (W <= 0 || H <= 0 || w <= 0 || h <= 0) return 0.0;
  if (original.channels < 1 || original.channels > 4 || candidate.channels < 1 || candidate.channels > 4)
    throw std::invalid_argument("magnified_psnr: images need 1 to 4 channels");
  double sum = 0;
  switch (candidate.channels) {
    case 1:
      sum = magnified_squared_error<1>(original, candidate, channels);
      break;
    case 2:
      sum = magnified_squared_error<2>(original, candidate, channels);
      break;
    case 3:
      sum = magnified_squared_error<3>(original, candidate, channels);
      break;
    default:
      sum = magnified_squared_error<4>(original, candidate, channels);
      break;
  }
  const double mse = sum / (double(W) * double(H) * channels);
  return mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
}

std::vector<ImageCandidate> smaller_image_candidates(const AssetImage& image, const codecs::ImageUse& use,
                                                     const Image8& decoded, const ImageSearchOptions& options,
                                                     const std::string& name, std::size_t* encoded) {
  const bool has_alpha = any_alpha(decoded);
  const bool judge_alpha = use.alpha && has_alpha;
  // One series per encoder and quality, its scales smallest first: bytes grow with the pixels, so
  // once a series' candidate is no smaller than the original its larger scales cannot be either,
  // and they are not encoded (the largest scales are the slowest to encode: at the full size a
  // lossless copy of a photographic JPEG is never smaller). Rounds go through the scales in that
  // order, each encoding its scale of every series still open, in parallel.
  std::vector<double> scales =
      image_scales(std::uint32_t(decoded.width), std::uint32_t(decoded.height), options.min_side);
  std::reverse(scales.begin(), scales.end());
  struct Series {
    codecs::ImageEncoder encoder;
    int quality;
    bool open = true;
  };
  std::vector<Series> series;
  for (const EncoderChoice& e : encoder_choices(options.encoders)) {
    if (!codecs::encoder_refusal(use, e.encoder, has_alpha).empty()) continue;
    // A palette keeps colours, not vectors or independent data channels.
    if (e.encoder == codecs::ImageEncoder::PngPalette && use.kind() != codecs::ImageKind::Color) continue;
    for (int q : e.lossy ? options.qualities : std::vector<int>{0}) series.push_back({e.encoder, q});
  }
  std::vector<ImageCandidate> all;
  for (double scale : scales) {
    std::vector<std::size_t> round;  // indices into series
    for (std::size_t k = 0; k < series.size(); ++k)
      if (series[k].open) round.push_back(k);
    if (round.empty()) break;
    const std::size_t first = all.size();
    for (std::size_t k : round) {
      ImageCandidate c;
      c.encoder = series[k].encoder;
      c.quality = series[k].quality;
      c.scale = scale;
      all.push_back(c);
    }
    // One resampling per scale, shared by its encoders.
    const codecs::ResampledImage resampled = codecs::resample_image_candidate(decoded, use, scale, name);
    tbb::parallel_for(first, all.size(), [&](std::size_t i) {
      ImageCandidate& c = all[i];
      c.image = codecs::encode_resampled(resampled, c.encoder, c.quality, name);
      c.bytes = c.image.bytes.size();
      // Only candidates smaller than the original can be chosen: score no others.
      if (c.bytes < image.bytes.size())
        c.psnr = magnified_psnr(decoded, decode_image(c.image.bytes, name + " (candidate)"), judge_alpha);
    });
    for (std::size_t j = 0; j < round.size(); ++j)
      if (all[first + j].bytes >= image.bytes.size()) series[round[j]].open = false;
  }
  if (encoded) *encoded = all.size();
  std::vector<ImageCandidate> smaller;
  for (ImageCandidate& c : all)
    if (c.bytes < image.bytes.size()) smaller.push_back(std::move(c));
  // Cheapest first; at equal bytes the better score first, so the reduction keeps it.
  std::sort(smaller.begin(), smaller.end(), [](const ImageCandidate& a, const ImageCandidate& b) {
    return a.bytes != b.bytes ? a.bytes < b.bytes : a.psnr > b.psnr;
  });
  return smaller;
}

ImageCandidateSet image_candidate_set(const AssetImage& image, std::size_t index, const codecs::ImageUse& use,
                                      const Image8& decoded, const ImageSearchOptions& options,
                                      const std::string& name) {
  const auto start = std::chrono::steady_clock::now();
  ImageCandidateSet set;
  set.image = index;
  set.use = use;
  set.has_alpha = any_alpha(decoded);
  double best = -std::numeric_limits<double>::infinity();
  for (ImageCandidate& c : smaller_image_candidates(image, use, decoded, options, name, &set.encoded)) {
    if (!(c.psnr > best)) continue;  // a cheaper candidate already scores at least as well
    best = c.psnr;
    set.line.push_back(std::move(c));
  }
  ImageCandidate keep;
  keep.keep = true;
  keep.bytes = image.bytes.size();
  keep.image.mime = image.mime;
  keep.image.width = image.width;
  keep.image.height = image.height;
  // The line always ends at the image as read, which the current combination is known to pass with.
  set.line.push_back(std::move(keep));
  set.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return set;
}

}  // namespace jt::tuner
