// ColorVideoVDP speed on a 1920x1080 pair: a generated textured image (sines, edges and noise in
// every channel, 8-bit levels) against a copy with added noise. Cold (reference and test prepared per call,
// as a one-off `jodtune metric A.png B.png --metric cvvdp`) and with the reference prepared once (the way
// many candidates are scored against one reference).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "metric/cvvdp/cvvdp.h"

namespace {

namespace cv = jt::metric::cvvdp;

cv::Image textured(int w, int h, double noise, unsigned seed) {
  cv::Image img{w, h, std::vector<float>(std::size_t(w) * h * 3)};
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.f, float(noise));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        const double v = 0.5 + 0.25 * std::sin(x * (0.05 + 0.02 * c)) * std::cos(y * 0.031) +
                         ((x / 97 + y / 61 + c) % 2 ? 0.1 : -0.1);
        // Quantized to 8 bits, as images decoded from PNG or JPEG files are.
        img.rgb[(std::size_t(y) * w + x) * 3 + c] =
            std::round(float(std::clamp(v + n(rng), 0.0, 1.0)) * 255) / 255;
      }
  return img;
}

struct Pair {
  cv::Image reference = textured(1920, 1080, 0.0, 1), test = textured(1920, 1080, 0.02, 2);
  cv::DisplayModel display = cv::display_model("standard_fhd");
};

const Pair& pair() {
  static const Pair p;
  return p;
}

void BM_CvvdpCold1080p(benchmark::State& state) {
  const Pair& p = pair();
  for (auto _ : state) benchmark::DoNotOptimize(cv::cvvdp(p.reference, p.test, p.display).jod);
}
BENCHMARK(BM_CvvdpCold1080p)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CvvdpCompare1080p(benchmark::State& state) {
  const Pair& p = pair();
  const cv::Reference reference(p.reference, p.display);
  for (auto _ : state) benchmark::DoNotOptimize(reference.compare(p.test).jod);
}
BENCHMARK(BM_CvvdpCompare1080p)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
