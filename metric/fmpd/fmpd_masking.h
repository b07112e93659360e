// FMPD's masking (power model) and global roughness, which depend on both meshes of a pair.
#pragma once

#include "metric/geometry/corner_geometry.h"

namespace jt::metric {

struct FmpdMasking {
  static constexpr double kEpsilon = 0.0005;
  static constexpr double kMinUpper = 0.20;
  double upper = kMinUpper;  // max(0.20, 5·min(R̄1, R̄2))
  double turn = 0.0;         // t^0.15 − ε^0.15 with t = max(min(R̄1, R̄2), ε)

  // From the two meshes' mean roughness R̄.
  static FmpdMasking for_pair(double mean_roughness_a, double mean_roughness_b);
  // R clamped to [ε, upper] and compressed by the 0.15 power: R^0.15 − ε^0.15.
  double powered(double roughness) const;
  // The second stage: values above `turn` are halved beyond it.
  double turned(double powered_roughness) const {
    return powered_roughness > turn ? (powered_roughness - turn) * 0.5 + turn : powered_roughness;
  }
  // R' of one vertex.
  double apply(double roughness) const { return turned(powered(roughness)); }
};

// powered() of every vertex, in parallel, into `out` (resized).
void powered_roughness(const FmpdMasking& masking, const FmpdVector<double>& roughness,
                       FmpdVector<double>& out);
// G = Σ turned(powered)·mass / S (0 when S is 0).
double global_roughness(const FmpdMasking& masking, const FmpdVector<double>& powered,
                        const FmpdVector<double>& mass, double area);

}  // namespace jt::metric
