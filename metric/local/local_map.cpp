#include "metric/local/local_map.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "metric/local/local_map_average.h"

namespace jt::metric {

const char* difference_name(AttributeDifference d) {
  return d == AttributeDifference::simple ? "simple" : "normalized";
}

std::optional<AttributeDifference> parse_difference(std::string_view name) {
  if (name == "simple") return AttributeDifference::simple;
  if (name == "normalized") return AttributeDifference::normalized;
  return std::nullopt;
}

double averaging_radius(int scale, double largest_side) {
  switch (scale) {
    case 0:
      return 0.0;
    case 1:
      return 0.012 * largest_side;
    case 2:
      return 0.036 * largest_side;
  }
  throw std::invalid_argument("averaging scale must be 0, 1 or 2 (got " + std::to_string(scale) + ")");
}

SurfaceCorrespondence project_vertices(const SurfaceProjector& reference, const Mesh& test) {
  const std::size_t n = test.num_vertices();
  SurfaceCorrespondence c;
  c.point.resize(n);
  c.face.resize(n);
  c.weights.resize(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) {
    const SurfaceProjector::Hit hit = reference.closest(test.positions[v]);
    c.point[v] = hit.point;
    c.face[v] = hit.face;
    c.weights[v] = barycentric_weights(reference.mesh(), hit.face, hit.point);
  });
  return c;
}

LocalMapper::LocalMapper(const Mesh& reference, const Mesh& test, LocalMapOptions options)
    : reference_(reference),
      test_(test),
      options_(options),
      scale_(AttributeScale::of(reference)),
      projector_(reference),
      correspondence_(project_vertices(projector_, test)),
      reference_attributes_(reference, scale_, options.attributes),
      test_attributes_(test, scale_, options.attributes) {}

LocalMapper::~LocalMapper() = default;

std::vector<double> LocalMapper::average(const std::vector<double>& map, int scale) const {
  const double radius = averaging_radius(scale, scale_.largest_side);
  if (map.size() != test_.num_vertices())
    throw std::invalid_argument("local map: " + std::to_string(map.size()) + " values for " +
                                std::to_string(test_.num_vertices()) + " test vertices");
  if (radius == 0.0) return map;
  return gaussian_average(test_, test_attributes_.graph(), map, radius);
}

std::vector<double> LocalMapper::attribute_map(LocalAttribute attribute, AttributeDifference difference,
                                               int scale) {
  averaging_radius(scale, 1.0);  // reject a bad scale before the work
  const std::size_t n = test_.num_vertices();
  const SurfaceCorrespondence& c = correspondence_;
  std::vector<double> f(n, 0.0);
  const AttributeField& test_field = test_attributes_.get(attribute);

  if (attribute == LocalAttribute::position) {
    // The interpolated reference position is the projected point.
    const double divide = difference == AttributeDifference::normalized ? scale_.largest_side : 1.0;
    tbb::parallel_for(std::size_t(0), n,
                      [&](std::size_t v) { f[v] = (test_.positions[v] - c.point[v]).norm() / divide; });
    return average(f, scale);
  }

  const AttributeField& ref_field = reference_attributes_.get(attribute);
  const bool renormalise = attribute == LocalAttribute::normal;
  if (ref_field.dims == 3) {
    // Eq. 2 drops the denominator for vector attributes: both differences are the same.
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) {
      const Tri& t = reference_.faces[c.face[v]];
      Vec3 interpolated = Vec3::Zero();
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d) interpolated[d] += c.weights[v][k] * ref_field.at(t[k], d);
      if (renormalise && interpolated.norm() > 0.0) interpolated.normalize();
      const Vec3 a(test_field.at(v, 0), test_field.at(v, 1), test_field.at(v, 2));
      f[v] = (a - interpolated).norm();
    });
    return average(f, scale);
  }

  double floor = 0.0;
  if (difference == AttributeDifference::normalized) {
    double sum = 0.0;
    for (double x : ref_field.values) sum += std::abs(x);
    floor = options_.normalization_floor * sum /
            static_cast<double>(std::max<std::size_t>(1, ref_field.values.size()));
  }
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) {
    const Tri& t = reference_.faces[c.face[v]];
    double interpolated = 0.0;
    for (int k = 0; k < 3; ++k) interpolated += c.weights[v][k] * ref_field.at(t[k]);
    const double a = test_field.at(v);
    const double diff = std::abs(a - interpolated);
    if (difference == AttributeDifference::simple) {
      f[v] = diff;
    } else {
      const double denominator = std::max(std::abs(a), std::abs(interpolated)) + floor;
      // Both zero (a flat reference has K = 0 too): nothing differs.
      f[v] = denominator > 0.0 ? diff / denominator : 0.0;
    }
  });
  return average(f, scale);
}

}  // namespace jt::metric
