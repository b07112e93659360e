#include "metric/appearance/appearance_shading.h"

#include <cmath>
#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <stdexcept>

namespace jt::metric {

Shading parse_shading(const std::string& name) {
  if (name == "flat") return Shading::Flat;
  if (name == "phong") return Shading::Phong;
  throw std::invalid_argument("unknown shading '" + name + "' (flat, phong)");
}

const char* shading_name(Shading shading) { return shading == Shading::Flat ? "flat" : "phong"; }

namespace {

// x^e for x in (0, 1]. The metric evaluates the highlight millions of times and glossiness
// exponents are usually whole numbers, for which squaring is several times faster than std::pow
// and equal to it up to rounding.
double specular_power(double x, double e) {
  if (e >= 0.0 && e <= 4096.0 && e == std::floor(e)) {
    auto n = static_cast<unsigned>(e);
    double result = 1.0;
    for (double base = x; n; n >>= 1, base *= base)
      if (n & 1u) result *= base;
    return result;
  }
  return std::pow(x, e);
}

}  // namespace

glm::dvec3 flat_radiance(const ShadingModel& m, const glm::dvec3& face_normal, const glm::dvec3& omega) {
  const double lambert = std::abs(glm::dot(face_normal, omega));
  return glm::clamp(m.ambient + lambert * m.diffuse, 0.0, 1.0);
}

glm::dvec3 phong_radiance(const ShadingModel& m, const glm::dvec3& normal, const glm::dvec3& omega) {
  const double len = glm::length(normal);
  // A zero normal (vertex normals cancelling out) has no direction: the shader's normalize() is
  // undefined there; it gets the unlit colour.
  if (!(len > 0.0)) return glm::clamp(m.ambient, 0.0, 1.0);
  const glm::dvec3 n = normal / len;
  const glm::dvec3& l = omega;  // light bound to the camera, at infinity
  const glm::dvec3& e = omega;
  glm::dvec3 colour = m.ambient + m.diffuse * glm::clamp(glm::dot(n, l), 0.0, 1.0);
  const double r_dot_e = glm::dot(glm::reflect(-l, n), e);
  if (r_dot_e > 0.0) colour += m.specular * specular_power(r_dot_e, m.spec_coef);
  return glm::clamp(colour, 0.0, 1.0);
}

glm::dvec3 radiance(Shading shading, const ShadingModel& m, const glm::dvec3& normal,
                    const glm::dvec3& omega) {
  return shading == Shading::Flat ? flat_radiance(m, normal, omega) : phong_radiance(m, normal, omega);
}

}  // namespace jt::metric
