#include "metric/cvvdp/pyramid.h"

#include <tbb/parallel_for.h>

#include <cmath>

namespace jt::metric::cvvdp::detail {

namespace {

constexpr float kA = 0.4f;
constexpr float kK[5] = {0.25f - kA / 2, 0.25f, kA, 0.25f, 0.25f - kA / 2};

// One dimension of the reduction: out[i] = sum_k K[k] in[2i + k - 2], the samples past the ends
// mirrored with the edge sample repeated. `odd` says how the far end is mirrored; the reference
// decides it from the number of ROWS for both passes, which differs from the column count only on
// non-square levels, so it is passed in rather than derived from n.
inline float reduce_at(const float* in, std::size_t stride, int n, int i, bool odd) {
  const int c = 2 * i;
  float s = 0;
  for (int k = 0; k < 5; ++k) {
    const int j = c + k - 2;
    if (j >= 0 && j < n) s += kK[k] * in[std::size_t(j) * stride];
  }
  if (i == 0) s += in[0] * kK[1] + in[stride] * kK[0];
  const int last = (n + 1) / 2 - 1;
  if (i == last) {
    if (odd)
      s += in[std::size_t(n - 1) * stride] * kK[3] + in[std::size_t(n - 2) * stride] * kK[4];
    else
      s += in[std::size_t(n - 1) * stride] * kK[4];
  }
  return s;
}

}  // namespace

Plane reduce(const Plane& in) {
  const int w = in.width, h = in.height, oh = (h + 1) / 2, ow = (w + 1) / 2;
  const bool rows_odd = (h % 2) == 1;
  Plane vert(w, oh);
  tbb::parallel_for(0, oh, [&](int y) {
    float* out = vert.row(y);
    for (int x = 0; x < w; ++x) out[x] = reduce_at(in.v.data() + x, std::size_t(w), h, y, rows_odd);
  });
  Plane out(ow, oh);
  tbb::parallel_for(0, oh, [&](int y) {
    const float* src = vert.row(y);
    float* dst = out.row(y);
    for (int x = 0; x < ow; ++x) dst[x] = reduce_at(src, 1, w, x, rows_odd);
  });
  return out;
}

namespace {

// One dimension of the expansion: the coarse samples placed at the even positions of a zero-filled
// line of n + 4 samples, whose two ends repeat the first and last coarse sample, filtered with 2K.
inline float expand_at(const float* in, std::size_t stride, int m, int n, int i) {
  // z[2 + 2j] = in[j]; z[0] = in[0]; z[n + 2] (n even) or z[n + 3] (n odd) = in[m - 1].
  float s = 0;
  for (int k = 0; k < 5; ++k) {
    const int z = i + k;
    float v = 0;
    if (z == 0) {
      v = in[0];
    } else if (z >= 2 && (z % 2) == 0 && (z - 2) / 2 < m && z <= n + 1) {
      v = in[std::size_t((z - 2) / 2) * stride];
    } else if (z == ((n % 2) ? n + 3 : n + 2)) {
      v = in[std::size_t(m - 1) * stride];
    }
    s += 2 * kK[k] * v;
  }
  return s;
}

}  // namespace

Plane expand(const Plane& in, int width, int height) {
  const int m_h = in.height, m_w = in.width;
  Plane vert(m_w, height);
  tbb::parallel_for(0, height, [&](int y) {
    float* out = vert.row(y);
    for (int x = 0; x < m_w; ++x) out[x] = expand_at(in.v.data() + x, std::size_t(m_w), m_h, height, y);
  });
  Plane out(width, height);
  tbb::parallel_for(0, height, [&](int y) {
    const float* src = vert.row(y);
    float* dst = out.row(y);
    for (int x = 0; x < width; ++x) dst[x] = expand_at(src, 1, m_w, width, x);
  });
  return out;
}

void gaussian_blur(Plane& p, double sigma) {
  const int half = int(sigma * 4) / 2;  // kernel of int(4 sigma) + 1 taps
  std::vector<float> k(2 * half + 1);
  double sum = 0;
  for (int i = -half; i <= half; ++i) sum += k[i + half] = float(std::exp(-0.5 * (i / sigma) * (i / sigma)));
  for (float& v : k) v = float(v / sum);
  const int w = p.width, h = p.height;
  // Mirror without repeating the edge sample (the reference pads with 'reflect').
  const auto mirror = [](int i, int n) { return i < 0 ? -i : (i >= n ? 2 * (n - 1) - i : i); };
  Plane tmp(w, h);
  tbb::parallel_for(0, h, [&](int y) {
    const float* src = p.row(y);
    float* dst = tmp.row(y);
    for (int x = 0; x < w; ++x) {
      float s = 0;
      if (x >= half && x < w - half) {
        for (int i = -half; i <= half; ++i) s += k[i + half] * src[x + i];
      } else {
        for (int i = -half; i <= half; ++i) s += k[i + half] * src[mirror(x + i, w)];
      }
      dst[x] = s;
    }
  });
  tbb::parallel_for(0, h, [&](int y) {
    float* dst = p.row(y);
    for (int x = 0; x < w; ++x) dst[x] = 0;
    for (int i = -half; i <= half; ++i) {
      const float* src = tmp.row(mirror(y + i, h));
      const float kv = k[i + half];
      for (int x = 0; x < w; ++x) dst[x] += kv * src[x];
    }
  });
}

}  // namespace jt::metric::cvvdp::detail
