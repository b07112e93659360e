// gaussian_exp replaces libm's exp in MSDM2's Gaussian weights, so its accuracy bounds how far the
// metric's values move: it must stay within 1e-15 relative of the exact exponential everywhere the
// weights can land, and keep the exact values the sums rely on.
#include "metric/msdm2/msdm2_exp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using jt::metric::gaussian_exp;

// Relative error against the long double exp, whose own error is far below a double's ulp.
double relative_error(double x) {
  const long double exact = std::exp(static_cast<long double>(x));
  return static_cast<double>(std::fabs((static_cast<long double>(gaussian_exp(x)) - exact) / exact));
}

TEST(Msdm2Exp, WithinOneInAQuadrillionOfTheExactValue) {
  std::mt19937_64 rng(7);
  // Weights' exponents are -d²/2σ² >= -2 inside the neighbourhood; B-side ones can be far lower.
  std::uniform_real_distribution<double> near(-4.0, 0.0), far(-700.0, 0.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    worst = std::max(worst, relative_error(near(rng)));
    worst = std::max(worst, relative_error(far(rng)));
  }
  // Around the reduction's boundaries (x near k·ln2/2) and tiny arguments.
  for (int k = 0; k < 1000; ++k)
    for (double offset : {-1e-12, 0.0, 1e-12})
      worst = std::max(worst, relative_error(-k * M_LN2 / 2 + offset));
  for (double x : {-1e-300, -1e-17, -1e-9, -0.5, -1.0, -2.0}) worst = std::max(worst, relative_error(x));
  EXPECT_LT(worst, 1e-15);
  EXPECT_GT(worst, 0.0);  // it is not libm's exp of long double in disguise
}

TEST(Msdm2Exp, ExactAndSpecialValues) {
  EXPECT_EQ(gaussian_exp(0.0), 1.0);  // the centre sample's weight
  EXPECT_EQ(gaussian_exp(-0.0), 1.0);
  EXPECT_TRUE(std::isnan(gaussian_exp(std::numeric_limits<double>::quiet_NaN())));
  // Below -700 the value stays at exp(-700), positive and normal.
  const double floor = gaussian_exp(-700.0);
  EXPECT_EQ(gaussian_exp(-1e6), floor);
  EXPECT_EQ(gaussian_exp(-std::numeric_limits<double>::infinity()), floor);
  EXPECT_TRUE(std::isnormal(floor));
  EXPECT_LT(floor, 1e-300);
}

}  // namespace
