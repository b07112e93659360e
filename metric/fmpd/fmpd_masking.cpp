#include "metric/fmpd/fmpd_masking.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace jt::metric {

namespace {
constexpr double kPower = 0.15;
}

FmpdMasking FmpdMasking::for_pair(double mean_roughness_a, double mean_roughness_b) {
  FmpdMasking m;
  const double smaller = std::min(mean_roughness_a, mean_roughness_b);
  m.upper = std::max(kMinUpper, 5.0 * smaller);
  const double t = std::max(smaller, kEpsilon);
  m.turn = std::pow(t, kPower) - std::pow(kEpsilon, kPower);
  return m;
}

double FmpdMasking::powered(double roughness) const {
  return std::pow(std::clamp(roughness, kEpsilon, upper), kPower) - std::pow(kEpsilon, kPower);
}

void powered_roughness(const FmpdMasking& masking, const FmpdVector<double>& roughness,
                       FmpdVector<double>& out) {
  out.resize(roughness.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v)
                        out[v] = masking.powered(roughness[v]);
                    });
}

double global_roughness(const FmpdMasking& masking, const FmpdVector<double>& powered,
                        const FmpdVector<double>& mass, double area) {
  // A serial sum keeps the score bit-identical from run to run, whatever the thread count.
  double sum = 0.0;
  for (std::size_t v = 0; v < powered.size(); ++v) sum += masking.turned(powered[v]) * mass[v];
  return area > 0.0 ? sum / area : 0.0;
}

}  // namespace jt::metric
