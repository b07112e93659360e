#include "metric/appearance/appearance.h"

#include <tbb/parallel_invoke.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "metric/appearance/appearance_directional.h"
#include "metric/appearance/appearance_surface.h"
#include "metric/appearance/lebedev.h"

namespace jt::metric {

namespace {

glm::dvec3 to_glm(const jt::Vec3& v) { return {v.x(), v.y(), v.z()}; }

// The closest point is on the face, so its weights are in [0, 1] up to rounding; clamping keeps the
// interpolated normal inside the face's normal cone.
std::array<double, 3> clamped_weights(const jt::Mesh& mesh, std::uint32_t f, const jt::Vec3& p) {
  std::array<double, 3> b = barycentric_weights(mesh, f, p);
  for (double& x : b) x = std::max(0.0, x);
  const double sum = b[0] + b[1] + b[2];
  if (!(sum > 0.0)) return {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
  for (double& x : b) x /= sum;
  return b;
}

// E²(from → to): the area-weighted mean over `from`'s samples of the hemisphere error against the
// shading of `to` at the projected point.
double directed(const AppearanceSurface& from, const AppearanceSurface& to,
                const DirectionalError& directional) {
  const jt::Mesh& target = to.mesh();
  const double sum = from.integrate([&](const jt::Vec3& p, const jt::Vec3& n) {
    const SurfaceProjector::Hit hit = to.projector().closest(p);
    // Flat shading needs only the face; Phong interpolates at the hit's barycentric position.
    const jt::Vec3 m = to.shading() == Shading::Flat
                           ? to.shading_normal(hit.face, {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0})
                           : to.shading_normal(hit.face, clamped_weights(target, hit.face, hit.point));
    return directional(n.cross(m).norm(), n.dot(m));
  });
  return sum / from.area();
}

AppearanceResult compare_surfaces(const AppearanceSurface& ref, const AppearanceSurface& test,
                                  const DirectionalError& directional) {
  AppearanceResult r;
  r.ref_to_test = directed(ref, test, directional);
  r.test_to_ref = directed(test, ref, directional);
  r.symmetric = 0.5 * (r.ref_to_test + r.test_to_ref);
  return r;
}

}  // namespace

void check_options(const AppearanceOptions& options) {
  lebedev_rule(options.lebedev_points);  // throws naming the available counts
  if (!std::isfinite(options.spec_coef) || options.spec_coef < 0.0)
    throw std::invalid_argument("appearance: spec_coef must be a finite number >= 0, got " +
                                std::to_string(options.spec_coef));
  for (const jt::Vec3* c : {&options.diffuse, &options.ambient, &options.specular})
    if (!c->allFinite()) throw std::invalid_argument("appearance: colours must be finite");
}

ShadingModel shading_model(const AppearanceOptions& options) {
  ShadingModel m;
  m.diffuse = to_glm(options.diffuse);
  m.ambient = to_glm(options.ambient);
  m.specular = to_glm(options.specular);
  m.spec_coef = options.spec_coef;
  return m;
}

struct AppearanceReference::Impl {
  // The options are checked before the (costly) surface is built.
  Impl(const jt::Mesh& ref, const AppearanceOptions& o)
      : options(o),
        surface((check_options(o), ref), "reference", o.shading),
        directional(o.shading, shading_model(o), o.lebedev_points) {}
  AppearanceOptions options;
  AppearanceSurface surface;
  DirectionalError directional;
};

AppearanceReference::AppearanceReference(const jt::Mesh& ref, const AppearanceOptions& options)
    : impl_(std::make_unique<Impl>(ref, options)) {}
AppearanceReference::~AppearanceReference() = default;
AppearanceReference::AppearanceReference(AppearanceReference&&) noexcept = default;
AppearanceReference& AppearanceReference::operator=(AppearanceReference&&) noexcept = default;

const AppearanceOptions& AppearanceReference::options() const { return impl_->options; }

AppearanceResult AppearanceReference::compare(const jt::Mesh& test) const {
  const AppearanceSurface other(test, "test", impl_->options.shading);
  return compare_surfaces(impl_->surface, other, impl_->directional);
}

AppearanceResult appearance_error(const AppearanceReference& ref, const jt::Mesh& test) {
  return ref.compare(test);
}

AppearanceResult appearance_error(const jt::Mesh& ref, const jt::Mesh& test,
                                  const AppearanceOptions& options) {
  check_options(options);
  // Building a surface (its closest-point trees) is serial work: with no reference to reuse, the two
  // are built side by side.
  std::optional<AppearanceSurface> ref_surface, test_surface;
  tbb::parallel_invoke([&] { ref_surface.emplace(ref, "reference", options.shading); },
                       [&] { test_surface.emplace(test, "test", options.shading); });
  const DirectionalError directional(options.shading, shading_model(options), options.lebedev_points);
  return compare_surfaces(*ref_surface, *test_surface, directional);
}

}  // namespace jt::metric
