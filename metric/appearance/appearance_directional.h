// The inner integral of the appearance metric: the mean squared colour difference over the visible
// hemisphere of a sample, between the reference's shading with normal n and the other surface's
// shading with normal m at the projected point.
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "metric/appearance/appearance_shading.h"

namespace jt::metric {

// With the light bound to the camera, both colours depend on ω only through n·ω and m·ω, so the
// integral depends on the angle between n and m alone. It is evaluated in a frame where n is +z and
// m lies in the xz-plane, which makes the metric exactly invariant under rotating both meshes (and
// the camera-bound light with them).
//
// The Lebedev rule is tilted once so that no direction lies on the hemisphere's rim (its axis is a
// generic direction, not one of the rule's symmetry axes): the directions with ω·n > 0 are then
// exactly one of each antipodal pair, and their weights, renormalised to sum 1, give the hemisphere
// mean (dividing by |Ω_p| = 2π in the paper's notation).
class DirectionalError {
 public:
  // Throws std::invalid_argument for a Lebedev point count that has no rule.
  DirectionalError(Shading shading, const ShadingModel& model, int lebedev_points);

  // (1/|Ω|) ∫_Ω ‖R(n, ω) − R'(m, ω)‖² dω for unit normals with |n × m| = sin_nm and n·m = cos_nm.
  // Both are taken because the cosine alone loses the angle between nearly equal normals (a rounding
  // of 1e-16 in n·m is an angle of 1e-8).
  double operator()(double sin_nm, double cos_nm) const;

  // The hemisphere directions in the local frame (z > 0) and their renormalised weights.
  const std::vector<glm::dvec3>& directions() const { return directions_; }
  const std::vector<double>& weights() const { return weights_; }

 private:
  Shading shading_;
  ShadingModel model_;
  std::vector<glm::dvec3> directions_;
  std::vector<double> weights_;
  std::vector<glm::dvec3> reference_colour_;  // R(+z, ω_k), the same for every sample
};

}  // namespace jt::metric
