// The exponential of MSDM2's Gaussian weights, in a form the compiler vectorises.
//
// The weights exp(-d²/2σ²) are the most frequent transcendental call in MSDM2 (two per
// neighbourhood sample, millions per pair). libm's exp is a scalar call that blocks vectorisation;
// this one is branch-free arithmetic on doubles and 64-bit integers (SSE2 does two at a time) with a
// relative error below 1e-15 against the exact value (tests/metric/msdm2_exp_test.cpp), so a weight
// differs from libm's by at most a few units in the last place.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace jt::metric {

// exp(x) for x <= 0. Below -700 it returns exp(-700) (about 1e-304) instead of a smaller or
// subnormal value: the weights always sum to at least 1 (the centre's), so that changes no sum.
// NaN stays NaN.
inline double gaussian_exp(double x) {
  // Cody-Waite reduction x = k·ln2 + r, |r| <= ln2/2; ln2's high part has trailing zero bits so
  // that k·ln2_hi is exact for |k| < 2^11.
  constexpr double kLog2e = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  // Adding 1.5·2^52 rounds to an integer and leaves it in the low mantissa bits.
  constexpr double kShifter = 6755399441055744.0;
  x = x < -700.0 ? -700.0 : x;
  const double shifted = x * kLog2e + kShifter;
  const double k = shifted - kShifter;
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  // Degree 10, interpolating exp at the Chebyshev nodes of [-ln2/2, ln2/2] (coefficients computed
  // in 60-digit arithmetic, then rounded): 3.2e-16 from exp there, against 4e-18 for the degree-13
  // Taylor series it replaced, which cost three more multiply-adds per weight.
  double p = 2.7626357241447223e-07;
  p = p * r + 2.764018079620985e-06;
  p = p * r + 2.4801504346997686e-05;
  p = p * r + 0.00019841170270440067;
  p = p * r + 0.0013888888932488599;
  p = p * r + 0.008333333385667782;
  p = p * r + 0.04166666666657314;
  p = p * r + 0.16666666666554406;
  p = p * r + 0.5000000000000006;
  p = p * r + 1.0000000000000067;
  p = p * r + 1.0;
  // Multiply by 2^k by adding k to the exponent field: the low 12 bits of `shifted` are k's.
  std::uint64_t k_bits, p_bits;
  std::memcpy(&k_bits, &shifted, sizeof k_bits);
  std::memcpy(&p_bits, &p, sizeof p_bits);
  p_bits += k_bits << 52;
  double out;
  std::memcpy(&out, &p_bits, sizeof out);
  return out;
}

}  // namespace jt::metric
