// The appearance metric of Nehmé et al. ("Visual Quality Assessment of 3D Models: On the Influence of
// Light-Material Interaction"): the mean squared difference of the light the two surfaces send out,
//
//   E²(R → R') = (1/Area(M)) ∫_M (1/|Ω_p|) ∫_{Ω_p} ‖R(p, ω) − R'(πp, ω)‖² dω dp,
//
// π the closest-point projection onto the other mesh, Ω_p the hemisphere around p's shading normal,
// R the colour under flat or Phong shading with a white point light at infinity bound to the camera
// (the paper's first scenario). Colours are RGB in [0, 1], so values are squared colour distances.
//
// Rotations: with the light bound to the camera, R depends only on the angle between the normal and
// the viewing direction. Rotating both meshes together (the camera and its light orbit with them)
// leaves every value unchanged, exactly. A test mesh that is a rotated copy of the reference is a
// different placement, not a different appearance: bring it into the reference's frame first (apply
// the inverse rotation to its positions), which is the same as rotating the viewing directions with
// it, and the error is 0. Left in its own frame, π pairs the wrong points and the error is large.
#pragma once

#include <memory>

#include "core/mesh.h"
#include "metric/appearance/appearance_shading.h"

namespace jt::metric {

struct AppearanceOptions {
  Shading shading = Shading::Phong;
  // Directions per full sphere (6, 14, 26, 38, 50, 74, 86, 110, 146, 170, 194); about half of them
  // fall in each sample's hemisphere.
  int lebedev_points = 50;
  // The shaders' uniforms. The paper gives the shader code but not the values it rendered with;
  // these keep ambient + diffuse + specular <= 1, so nothing saturates head-on.
  jt::Vec3 diffuse = jt::Vec3::Constant(0.6);
  jt::Vec3 ambient = jt::Vec3::Constant(0.1);
  jt::Vec3 specular = jt::Vec3::Constant(0.3);  // Phong only
  double spec_coef = 32.0;                      // Phong exponent (glossiness)
};

// Throws std::invalid_argument naming the first bad option (no such Lebedev rule, negative or
// non-finite exponent, non-finite colour).
void check_options(const AppearanceOptions& options);
ShadingModel shading_model(const AppearanceOptions& options);

struct AppearanceResult {
  double ref_to_test = 0.0;  // E²(R → R'): sampled on the reference, projected onto the test
  double test_to_ref = 0.0;  // E²(R' → R)
  double symmetric = 0.0;    // their mean
};

// The reference side prepared once (closest-point tree, normals, the hemisphere rule and the
// reference colours per direction) and scored against any number of test meshes; all const member
// use is thread-safe.
class AppearanceReference {
 public:
  // Throws std::invalid_argument for bad options or a reference without a face of non-zero area.
  AppearanceReference(const jt::Mesh& ref, const AppearanceOptions& options);
  ~AppearanceReference();
  AppearanceReference(AppearanceReference&&) noexcept;
  AppearanceReference& operator=(AppearanceReference&&) noexcept;

  const AppearanceOptions& options() const;
  AppearanceResult compare(const jt::Mesh& test) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Throws std::invalid_argument for a test mesh without a face of non-zero area.
AppearanceResult appearance_error(const AppearanceReference& ref, const jt::Mesh& test);
AppearanceResult appearance_error(const jt::Mesh& ref, const jt::Mesh& test,
                                  const AppearanceOptions& options);

}  // namespace jt::metric
