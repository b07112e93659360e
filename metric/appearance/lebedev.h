// Lebedev–Laikov quadrature on the unit sphere: the direction integrals of the appearance metric.
#pragma once

#include <vector>

#include "core/mesh.h"

namespace jt::metric {

// A rule of `points` directions with weights summing to 1, so Σ w_i f(ω_i) approximates the mean of
// f over the sphere; it is exact for every polynomial in (x, y, z) of total degree <= `degree`.
struct SphereRule {
  int points = 0;
  int degree = 0;
  std::vector<jt::Vec3> directions;  // unit vectors
  std::vector<double> weights;
};

// The point counts available: 6, 14, 26, 38, 50, 74, 86, 110, 146, 170, 194 (degrees 3, 5, ..., 23).
std::vector<int> lebedev_point_counts();

// The rule with exactly `points` directions, built on first use and cached (thread-safe). Throws
// std::invalid_argument naming the available counts for any other value.
const SphereRule& lebedev_rule(int points);

}  // namespace jt::metric
