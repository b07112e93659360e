// Quantization bits for the attributes other than positions, chosen from what they feed instead of
// fixed: texture coordinates from the texels they address, normals and tangents from the angle the
// codec loses, colours from the display's step, weights from the skinned position error
// (codecs/skin_weight_error.h). Each rule gives the bits and the largest error they leave, in the
// rule's unit (texels, degrees, display steps, world units), measured on decoded values where the
// codec's quantization is not a closed form (codecs/attribute_round_trip.h).
#pragma once

#include <algorithm>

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

// Worst angle, in degrees, between each vector's xyz in `original` (NORMAL, TANGENT) and the same
// vertex's xyz in `decoded`; vectors of zero length in `original` have no direction to lose.
double worst_angle_deg(const VertexAttribute& original, const VertexAttribute& decoded);
// The largest |w' - w| of a TANGENT's handedness after decoding (0 for VEC3 attributes).
double worst_handedness_error(const VertexAttribute& original, const VertexAttribute& decoded);

// The largest change of a colour as the display shows it, in steps of 1/255 of the sRGB-encoded
// value (IEC 61966-2-1's transfer function; glTF's COLOR_n are linear): red, green and blue
// through the sRGB encoding, alpha as it is (it blends linearly). Values are clamped to [0, 1]
// first, as the display clamps them.
double srgb_step_error(const VertexAttribute& original, const VertexAttribute& decoded);

// The fewest bits in [lo, hi] whose measured error (`error(bits)`) is at or below `bound`,
// searched upward so that the next fewer bits are known to exceed it; when none does, hi with
// its error and met = false.
struct MeasuredBits {
  int bits = 0;
  double max_error = 0.0;
  bool met = false;
};
template <class ErrorOf>
MeasuredBits fewest_bits_within(int lo, int hi, double bound, ErrorOf error) {
  MeasuredBits out;
  for (int b = lo; b <= hi; ++b) {
    out.bits = b;
    out.max_error = error(b);
    if (out.max_error <= bound) {
      out.met = true;
      break;
    }
  }
  return out;
}

// The rules, per codec, each measured on the codec's decoded values (codecs/attribute_round_trip.h).
// TANGENT: the fewest bits whose worst angle between each tangent's xyz and its decoded xyz is
// within `max_error_deg`. Draco quantizes the four components uniformly on one range (4-24 bits);
// meshopt stores them octahedrally (4-16 bits, the handedness w passing through).
MeasuredBits draco_tangent_bits(const VertexAttribute& tangents, double max_error_deg);
MeasuredBits meshopt_tangent_bits(const VertexAttribute& tangents, double max_error_deg);
// NORMAL through meshopt's octahedral filter (4-16 bits); Draco's is normal_bits_for.
MeasuredBits meshopt_normal_bits(const VertexAttribute& normals, double max_error_deg);
// COLOR_n: the fewest bits from `min_bits` up whose srgb_step_error is within `max_steps`.
// Draco: 1-30 bits; meshopt: 1-16, for colours in [0, 1] (others it keeps exactly: bits 0, met).
MeasuredBits draco_color_bits(const VertexAttribute& colors, int min_bits, double max_steps);
MeasuredBits meshopt_color_bits(const VertexAttribute& colors, int min_bits, double max_steps);

}  // namespace jt::codecs
