#include "metric/geometry/symmetric_eigenvalues.h"

#include <algorithm>
#include <cmath>

namespace jt::metric {

namespace {
// det(m - x·I) and its derivative in x, evaluated on the shifted matrix rather than through the
// expanded cubic's coefficients, which lose the small roots to cancellation.
void characteristic(double a, double b, double c, double d, double e, double f, double x, double& value,
                    double& slope) {
  // m = [a d e; d b f; e f c]
  const double p = a - x, q = b - x, r = c - x;
  const double qr = q * r - f * f, pr = p * r - e * e, pq = p * q - d * d;
  value = p * qr - d * (d * r - e * f) + e * (d * f - e * q);
  slope = -(qr + pr + pq);
}
}  // namespace

Eigen::Vector3d symmetric_eigenvalues_3x3(const Eigen::Matrix3d& m) {
  const double a = m(0, 0), b = m(1, 1), c = m(2, 2), d = m(0, 1), e = m(0, 2), f = m(1, 2);
  // Shift by the mean eigenvalue and scale, so the cubic is x³ - 3x - 2·det(B) with roots in [-2, 2].
  const double mean = (a + b + c) / 3;
  const double ba = a - mean, bb = b - mean, bc = c - mean;
  const double off = d * d + e * e + f * f;
  const double spread_sq = (ba * ba + bb * bb + bc * bc + 2 * off) / 6;
  if (!(spread_sq > 0)) {
    if (spread_sq == 0) return Eigen::Vector3d::Constant(mean);  // a multiple of the identity
    return Eigen::Vector3d::Constant(spread_sq);                 // NaN in, NaN out
  }
  const double spread = std::sqrt(spread_sq);
  const double s = 1 / spread;
  const double pa = ba * s, pb = bb * s, pc = bc * s, pd = d * s, pe = e * s, pf = f * s;
  const double half_det =
      (pa * (pb * pc - pf * pf) - pd * (pd * pc - pe * pf) + pe * (pd * pf - pb * pe)) / 2;
  const double angle = std::acos(std::clamp(half_det, -1.0, 1.0)) / 3;
  // cos(angle + 2π/3) from cos and sin of angle (angle is in [0, π/3], so its sine is positive).
  const double cos_angle = std::cos(angle);
  const double sin_angle = std::sqrt(std::max(0.0, 1 - cos_angle * cos_angle));
  constexpr double kHalfSqrt3 = 0.86602540378443864676;
  double roots[3] = {mean + 2 * spread * (-0.5 * cos_angle - kHalfSqrt3 * sin_angle), 0.0,
                     mean + 2 * spread * cos_angle};
  roots[1] = 3 * mean - roots[0] - roots[2];
  for (double& x : roots) {
    double value, slope;
    characteristic(a, b, c, d, e, f, x, value, slope);
    // Where the slope vanishes (a double root) the step is meaningless; the closed form is kept.
    if (std::abs(slope) > 1e-8 * spread_sq) {
      const double step = value / slope;
      if (std::abs(step) < spread) x -= step;
    }
  }
  std::sort(roots, roots + 3);
  return {roots[0], roots[1], roots[2]};
}

}  // namespace jt::metric
