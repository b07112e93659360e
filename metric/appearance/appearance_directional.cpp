#include "metric/appearance/appearance_directional.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "metric/appearance/lebedev.h"

namespace jt::metric {

namespace {

// Rows of a rotation taking the generic axis to +z. The axis has irrational, unequal direction
// cosines, so no direction of any Lebedev rule (built from 0, ±1/√2, ±1/√3 and the published
// orbit parameters) is orthogonal to it.
struct Tilt {
  glm::dvec3 x, y, z;
};

Tilt make_tilt() {
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1.0, std::sqrt(2.0), std::sqrt(5.0)));
  const glm::dvec3 x = glm::normalize(glm::cross(axis, glm::dvec3(0.0, 0.0, 1.0)));
  return {x, glm::cross(axis, x), axis};
}

}  // namespace

DirectionalError::DirectionalError(Shading shading, const ShadingModel& model, int lebedev_points)
    : shading_(shading), model_(model) {
  const SphereRule& rule = lebedev_rule(lebedev_points);
  const Tilt t = make_tilt();
  double total = 0.0;
  for (std::size_t k = 0; k < rule.directions.size(); ++k) {
    const glm::dvec3 w(rule.directions[k].x(), rule.directions[k].y(), rule.directions[k].z());
    const glm::dvec3 local(glm::dot(t.x, w), glm::dot(t.y, w), glm::dot(t.z, w));
    if (!(local.z > 0.0)) continue;
    directions_.push_back(local);
    weights_.push_back(rule.weights[k]);
    total += rule.weights[k];
  }
  for (double& w : weights_) w /= total;
  const glm::dvec3 up(0.0, 0.0, 1.0);
  for (const glm::dvec3& w : directions_) reference_colour_.push_back(radiance(shading_, model_, up, w));
}

double DirectionalError::operator()(double sin_nm, double cos_nm) const {
  const double len = std::hypot(sin_nm, cos_nm);
  const glm::dvec3 m =
      len > 0.0 ? glm::dvec3(std::abs(sin_nm) / len, 0.0, cos_nm / len) : glm::dvec3(0.0, 0.0, 1.0);
  double sum = 0.0;
  for (std::size_t k = 0; k < directions_.size(); ++k) {
    const glm::dvec3 d = reference_colour_[k] - radiance(shading_, model_, m, directions_[k]);
    sum += weights_[k] * glm::dot(d, d);
  }
  return sum;
}

}  // namespace jt::metric
