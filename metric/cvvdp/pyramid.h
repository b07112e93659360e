// The decimated Gaussian/Laplacian pyramid of the reference (lpyr_dec, 5-tap kernel a = 0.4, the
// edges padded symmetrically) and the Gaussian blur of its phase-uncertainty step.
#pragma once

#include <vector>

namespace jt::metric::cvvdp::detail {

struct Plane {
  int width = 0, height = 0;
  std::vector<float> v;
  Plane() = default;
  Plane(int w, int h) : width(w), height(h), v(std::size_t(w) * h) {}
  float* row(int y) { return v.data() + std::size_t(y) * width; }
  const float* row(int y) const { return v.data() + std::size_t(y) * width; }
};

// Half-size low-passed copy (ceil of each dimension halved).
Plane reduce(const Plane& in);
// Up-sampled copy of `in` at width x height (the size of the level `in` was reduced from).
Plane expand(const Plane& in, int width, int height);
// Gaussian blur (sigma pixels, kernel of 4 sigma + 1 taps) with mirrored edges, in place.
void gaussian_blur(Plane& p, double sigma);

}  // namespace jt::metric::cvvdp::detail
