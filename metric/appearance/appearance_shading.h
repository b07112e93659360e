// The two shading models of the appearance metric, as the paper's appendix shaders compute them, for
// a white point light at infinity bound to the camera: the light direction L and the eye direction E
// are both the viewing direction ω, so a surface's colour depends on its normal and ω only.
#pragma once

#include <glm/vec3.hpp>
#include <string>

namespace jt::metric {

enum class Shading { Flat, Phong };

// "flat" / "phong", as the command line spells them; parse_shading throws std::invalid_argument
// naming the accepted values for anything else.
Shading parse_shading(const std::string& name);
const char* shading_name(Shading shading);

// Colours are linear RGB in [0, 1], as the shaders' uniforms.
struct ShadingModel {
  glm::dvec3 diffuse{0.6};   // front_color
  glm::dvec3 ambient{0.1};   // ambient_color
  glm::dvec3 specular{0.3};  // spec_color (Phong only)
  double spec_coef = 32.0;   // Phong exponent
};

// FLAT fragment shader: ambient + (N·L) front_color with N the face normal. The shader derives N from
// screen-space derivatives, which always face the camera whatever the winding, so the face is lit
// from both sides: |n·ω|. `face_normal` must be unit length (or zero for a degenerate face).
glm::dvec3 flat_radiance(const ShadingModel& m, const glm::dvec3& face_normal, const glm::dvec3& omega);

// PHONG fragment shader: ambient + clamp(N·L, 0, 1) front_color + max(R·E, 0)^spec_coef spec_color
// with N the normalised interpolated normal and R = reflect(−L, N). As in the shader, the specular
// term is not gated by N·L.
glm::dvec3 phong_radiance(const ShadingModel& m, const glm::dvec3& normal, const glm::dvec3& omega);

// Either of the above. Both clamp the result to [0, 1] per channel, as the fixed-point framebuffer
// the shaders write to does.
glm::dvec3 radiance(Shading shading, const ShadingModel& m, const glm::dvec3& normal,
                    const glm::dvec3& omega);

}  // namespace jt::metric
