// A glTF primitive encoded as EXT_meshopt_compression buffer views: every attribute quantized to
// the bits the caller chooses and compressed with meshoptimizer's attribute codec (version 0), the
// triangles with its triangle codec (version 1), and the views decoded back: what a viewer gets.
// Specification: The Khronos Group, "EXT_meshopt_compression" (Appendix A bitstreams, Appendix B
// octahedral and exponential filters) and "KHR_mesh_quantization" (integer normals and tangents).
//
// Positions stay FLOAT accessors, so no node transform has to change (that would touch skinned
// meshes, GPU instances and every other node that uses the mesh): they are rounded to a uniform
// grid whose step is a power of two, 2^e, and stored with the exponential filter with that one
// exponent for every component, which the specification decodes exactly to m · 2^e. The attribute
// codec then sees small integers in the mantissa bytes and a constant exponent byte.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "codecs/position_grid.h"
#include "core/meshopt_views.h"
#include "core/primitive_geometry.h"

namespace jt::codecs {

// Bits per kind of attribute; 0 keeps the attribute exactly as given (its own component type).
// Integer attributes (JOINTS_n, integer colours or texture coordinates) are always kept exactly;
// joints are stored in the smallest unsigned type that holds them.
struct MeshoptBits {
  // 1-24: positions on the grid of step 2^e, the largest power of two at or below
  // range / (2^bits - 1), range being the grid's or else the primitive's largest extent; the
  // error is at most half a step per coordinate (at most Draco's at the same bits). When a
  // coordinate's size needs more than 24 bits of that grid, the step doubles until it fits (a
  // float holds no finer values there).
  int position = 14;
  int normal = 8;   // 4-16 octahedral bits per axis (8 or fewer: int8 storage, else int16)
  int tangent = 8;  // the same; the handedness w passes through
  // Float texture coordinates: 1-16 on a grid of 65536 / 2^bits steps of unorm16 when they lie in
  // [0, 1]; otherwise (tiling) 1-24 as positions are (floats on a power-of-two grid).
  int texcoord = 12;
  int color = 8;    // float colours in [0, 1]: 1-16 bits, stored unorm8 (8 or fewer) or unorm16
  int weights = 8;  // 1-16 bits, unorm8 (8 or fewer) or unorm16, renormalized to sum to exactly 1
  std::optional<PositionGrid> grid;  // set: positions share this box's grid (seams stay closed)
  // Reorder triangles for the vertex cache and vertices by first use (meshoptimizer's
  // optimizeVertexCache and optimizeVertexFetch), all attributes alike; vertices no triangle uses
  // are dropped. Off: the order and the vertices as given.
  bool reorder = true;
};

struct MeshoptEncoded {
  MeshoptPrimitive views;  // one per attribute of `decoded`, then the indices
  // What the views decode to, read as core's reader reads accessors: same semantics and order as
  // the input, component types as stored (e.g. NORMAL int8 normalized).
  PrimitiveGeometry decoded;
  double position_step = 0;  // the grid step (0: positions kept exactly)
  double encode_seconds = 0, decode_seconds = 0;
  std::size_t stream_bytes() const;  // every view's stream together
};

// Throws std::invalid_argument for bits out of range or positions outside `grid`; MeshIoError
// for an inconsistent primitive (no POSITION first, attribute counts that differ, indices out of
// range).
MeshoptEncoded encode_meshopt_primitive(const PrimitiveGeometry& g, const MeshoptBits& bits);

// Decodes views as encode_meshopt_primitive wrote them; `shapes` gives each attribute's semantic,
// components, component type and normalization (values unused). Throws MeshIoError (naming
// "meshopt primitive") when a stream does not decode.
PrimitiveGeometry decode_meshopt_primitive(const MeshoptPrimitive& views,
                                           const std::vector<VertexAttribute>& shapes);

// An animation sampler's keyframes as EXT_meshopt_compression views (the specification's
// "Compressing animation data"): the input times unfiltered and exact; the output by path:
// "rotation" as int16 quaternions with the quaternion filter at `bits` (4-16), "translation" and
// "scale" with the exponential filter at `bits` mantissa bits (1-24) sharing each vector's
// exponent, anything else ("weights") as exact floats.
struct MeshoptSampler {
  MeshoptView input, output;
  int output_components = 0;
  ComponentType output_type = ComponentType::Float;  // Int16 normalized for quaternions
  bool output_normalized = false;
  std::vector<float> decoded_output;  // what the output view decodes to, as floats
};
// Each xyzw quaternion divided by its length (a zero one becomes the identity), as the quaternion
// filter needs its input.
std::vector<float> unit_quaternions(const std::vector<float>& xyzw);

MeshoptSampler encode_meshopt_sampler(const std::vector<float>& times, const std::vector<float>& values,
                                      int components, const std::string& path, int bits);

}  // namespace jt::codecs
