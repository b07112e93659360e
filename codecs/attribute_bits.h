// Quantization bits for the attributes other than positions, chosen from what they feed instead of
// fixed: texture coordinates from the texels they address, normals from the angle Draco's
// octahedral quantization loses. Each rule gives the bits and the largest error they leave, in the
// rule's unit (texels, degrees).
#pragma once

#include "core/primitive_geometry.h"

namespace jt::codecs {

// Draco quantizes a TEXCOORD_n with one range R (the larger of its u and v extents) in 2^b - 1
// steps, so its largest error is R * S / (2^b - 1) / 2 texels on a texture S texels across. The
// smallest b (1..30) that keeps that at or below half a texel: 2^b - 1 >= R * S.
int texcoord_bits_for(double uv_range, double texels);
double texcoord_error_texels(double uv_range, double texels, int bits);
// The larger of the u and v extents of a TEXCOORD_n attribute.
double uv_range(const VertexAttribute& texcoords);

struct NormalBits {
  int bits = 0;
  double max_error_deg = 0.0;  // worst angle between a normal and its decoded value
};
// Worst angle, in degrees, between each normal (or TANGENT's xyz) and what Draco's octahedral
// quantization at `bits` decodes it to (computed with Draco's own octahedron tool box, which is what
// its normal coding applies).
double octahedral_error_deg(const VertexAttribute& normals, int bits);
// The smallest bits (4..30) whose worst angular error is at or below `max_error_deg`.
NormalBits normal_bits_for(const VertexAttribute& normals, double max_error_deg);

}  // namespace jt::codecs
