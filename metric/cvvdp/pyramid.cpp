#include "metric/cvvdp/pyramid.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace jt::metric::cvvdp::detail {

namespace {

constexpr float kA = 0.4f;
constexpr float kK[5] = {0.25f - kA / 2, 0.25f, kA, 0.25f, 0.25f - kA / 2};

struct Tap {
  int index;
  float weight;
};

// The input samples (and weights) of output sample i of a reduction along a line of n samples:
// sum_k K[k] in[2i + k - 2], the samples past the ends mirrored with the edge repeated. `odd` says
// how the far end is mirrored; the reference decides it from the number of ROWS for both passes,
// which differs from the column count only on non-square levels, so it is passed in.
int reduce_taps(int n, int i, bool odd, Tap* taps) {
  int count = 0;
  for (int k = 0; k < 5; ++k) {
    const int j = 2 * i + k - 2;
    if (j >= 0 && j < n) taps[count++] = {j, kK[k]};
  }
  if (i == 0) {
    taps[count++] = {0, kK[1]};
    taps[count++] = {1 < n ? 1 : 0, kK[0]};
  }
  if (i == (n + 1) / 2 - 1) {
    if (odd) {
      taps[count++] = {n - 1, kK[3]};
      taps[count++] = {n >= 2 ? n - 2 : 0, kK[4]};
    } else {
      taps[count++] = {n - 1, kK[4]};
    }
  }
  return count;
}

// The input samples of output sample i of an expansion to n samples from m = ceil(n / 2): the coarse
// samples sit at the even positions 2 + 2j of a zero-filled line of n + 4, whose position 0 repeats
// the first and position n + 2 (n even) or n + 3 (n odd) the last; the line is filtered with 2K.
int expand_taps(int m, int n, int i, Tap* taps) {
  int count = 0;
  const int far_end = (n % 2) ? n + 3 : n + 2;
  for (int k = 0; k < 5; ++k) {
    const int z = i + k;
    int j = -1;
    if (z == 0)
      j = 0;
    else if (z >= 2 && z % 2 == 0 && (z - 2) / 2 < m && z <= n + 1)
      j = (z - 2) / 2;
    else if (z == far_end)
      j = m - 1;
    if (j >= 0) taps[count++] = {j, 2 * kK[k]};
  }
  return count;
}

// dst = sum of weight * row over the taps: whole rows at a time, so the inner loop vectorizes.
void combine_rows(const Plane& in, const Tap* taps, int count, float* dst) {
  const int w = in.width;
  for (int x = 0; x < w; ++x) dst[x] = 0;
  for (int t = 0; t < count; ++t) {
    const float* src = in.row(taps[t].index);
    const float k = taps[t].weight;
    for (int x = 0; x < w; ++x) dst[x] += k * src[x];
  }
}

}  // namespace

Plane reduce(const Plane& in) {
  const int w = in.width, h = in.height, oh = (h + 1) / 2, ow = (w + 1) / 2;
  const bool rows_odd = (h % 2) == 1;
  Plane vert(w, oh);
  tbb::parallel_for(0, oh, [&](int y) {
    Tap taps[9];
    combine_rows(in, taps, reduce_taps(h, y, rows_odd, taps), vert.row(y));
  });
  Plane out(ow, oh);
  // Per column the taps differ only at the two ends, so the interior is a plain strided filter.
  tbb::parallel_for(tbb::blocked_range<int>(0, oh), [&](const tbb::blocked_range<int>& range) {
    std::vector<float> line(std::size_t(w) + 4);
    for (int y = range.begin(); y != range.end(); ++y) {
      const float* src = vert.row(y);
      for (int x = 0; x < w; ++x) line[x + 2] = src[x];
      line[0] = line[1] = line[w + 2] = line[w + 3] = 0;
      float* dst = out.row(y);
      for (int x = 0; x < ow; ++x) {
        const float* p = line.data() + 2 * x;
        dst[x] = kK[0] * p[0] + kK[1] * p[1] + kK[2] * p[2] + kK[3] * p[3] + kK[4] * p[4];
      }
      // The mirrored samples at the two ends, as the reference adds them.
      dst[0] += src[0] * kK[1] + src[w > 1 ? 1 : 0] * kK[0];
      if (rows_odd)
        dst[ow - 1] += src[w - 1] * kK[3] + src[w >= 2 ? w - 2 : 0] * kK[4];
      else
        dst[ow - 1] += src[w - 1] * kK[4];
    }
  });
  return out;
}

Plane expand(const Plane& in, int width, int height) {
  const int m_h = in.height, m_w = in.width;
  Plane vert(m_w, height);
  tbb::parallel_for(0, height, [&](int y) {
    Tap taps[5];
    combine_rows(in, taps, expand_taps(m_h, height, y, taps), vert.row(y));
  });
  Plane out(width, height);
  const int far_end = (width % 2) ? width + 3 : width + 2;
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& range) {
    std::vector<float> line(std::size_t(width) + 4);
    for (int y = range.begin(); y != range.end(); ++y) {
      const float* src = vert.row(y);
      std::fill(line.begin(), line.end(), 0.f);
      for (int j = 0; j < m_w && 2 + 2 * j <= width + 1; ++j) line[2 + 2 * j] = src[j];
      line[0] = src[0];
      line[far_end] = src[m_w - 1];
      float* dst = out.row(y);
      for (int x = 0; x < width; ++x) {
        const float* p = line.data() + x;
        dst[x] = 2 * (kK[0] * p[0] + kK[1] * p[1] + kK[2] * p[2] + kK[3] * p[3] + kK[4] * p[4]);
      }
    }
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
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& range) {
    std::vector<float> line(std::size_t(w) + 2 * half);
    for (int y = range.begin(); y != range.end(); ++y) {
      const float* src = p.row(y);
      for (int x = -half; x < w + half; ++x) line[x + half] = src[mirror(x, w)];
      float* dst = tmp.row(y);
      for (int x = 0; x < w; ++x) dst[x] = 0;
      for (int i = 0; i <= 2 * half; ++i) {
        const float kv = k[i];
        const float* s = line.data() + i;
        for (int x = 0; x < w; ++x) dst[x] += kv * s[x];
      }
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
