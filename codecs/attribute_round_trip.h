// One vertex attribute through a codec's quantization and back, measured rather than predicted:
// the values a viewer decodes from the file, in the input's vertex order, so each can be compared
// with the value it came from.
#pragma once

#include "codecs/meshopt_primitive_codec.h"
#include "core/primitive_geometry.h"

namespace jt::codecs {

// A float attribute encoded by Draco (Debian's Draco 1.5.5) alone as a point cloud, sequentially
// (points kept in order), with `bits` of quantization (0: lossless), and decoded. Draco quantizes
// every float attribute but NORMAL this way in meshes too: one range for all components (the
// largest component's extent) from each component's minimum, in 2^bits - 1 steps
// (AttributeQuantizationTransform; the prediction schemes after it are lossless), so the decoded
// values equal what encode_primitive's stream decodes to. Not for NORMAL (octahedral, see
// octahedral_error_deg). Throws std::invalid_argument for an integer attribute or bits outside
// 0-30, std::runtime_error when Draco fails.
VertexAttribute draco_round_trip(const VertexAttribute& a, int bits);

// The attribute encoded by encode_meshopt_primitive (positions exact, no reordering) with `bits`
// and decoded: the accessor values a viewer reads (e.g. int8 normalized for 8-bit normals), as
// floats. Throws what encode_meshopt_primitive throws.
VertexAttribute meshopt_round_trip(const VertexAttribute& a, const MeshoptBits& bits);
// Default MeshoptBits with one kind's bits set (e.g. &MeshoptBits::tangent), for the round trip.
MeshoptBits meshopt_with(int MeshoptBits::*kind, int bits);

}  // namespace jt::codecs
