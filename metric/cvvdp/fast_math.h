// Power, log and exponential for the metric's per-pixel loops. std::pow dominated the run time;
// these are branch-free (so loops over rows vectorize) and accurate to a few parts in 1e7, far below
// what moves a JOD (conformance with the reference stays at the 1e-6 JOD level).
#pragma once

#include <cstdint>
#include <cstring>

namespace jt::metric::cvvdp::detail {

inline float bits_to_float(std::int32_t i) {
  float f;
  std::memcpy(&f, &i, sizeof f);
  return f;
}
inline std::int32_t float_to_bits(float f) {
  std::int32_t i;
  std::memcpy(&i, &f, sizeof i);
  return i;
}

// log2 of a positive, finite, normal x.
inline float fast_log2(float x) {
  const std::int32_t bits = float_to_bits(x);
  const std::int32_t mantissa = bits & 0x007fffff;
  // Mantissas above sqrt(2) are halved (the exponent bumped) to centre the series on 1: with
  // t = (m - 1) / (m + 1), |t| < 0.172, five terms reach float precision.
  const std::int32_t high = mantissa > 0x3504f3 ? 1 : 0;
  const float m = bits_to_float(mantissa | ((127 - high) << 23));
  const float e = float(((bits >> 23) & 0xff) - 127 + high);
  const float t = (m - 1.f) / (m + 1.f), t2 = t * t;
  const float series = t * (2.f + t2 * (2.f / 3 + t2 * (2.f / 5 + t2 * (2.f / 7 + t2 * (2.f / 9)))));
  return e + series * 1.44269504f;
}

// 2^y, y clamped to the normal float range.
inline float fast_exp2(float y) {
  y = y < -126.f ? -126.f : y;
  y = y > 127.f ? 127.f : y;
  // Nearest integer without a branch: y + 128.5 > 0, so truncation is the floor.
  const std::int32_t i = std::int32_t(y + 128.5f) - 128;
  const float f = (y - float(i)) * 0.693147181f;  // |f| <= ln2 / 2
  const float p =
      1.f +
      f * (1.f + f * (0.5f +
                      f * (1.f / 6 + f * (1.f / 24 + f * (1.f / 120 + f * (1.f / 720 + f * (1.f / 5040)))))));
  return p * bits_to_float((i + 127) << 23);
}

inline float fast_pow(float x, float p) { return fast_exp2(p * fast_log2(x)); }
inline float fast_exp10(float x) { return fast_exp2(x * 3.32192809f); }
inline float fast_log10(float x) { return fast_log2(x) * 0.301029996f; }

}  // namespace jt::metric::cvvdp::detail
