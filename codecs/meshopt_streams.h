// The meshoptimizer calls behind EXT_meshopt_compression views, shared by the primitive and the
// animation encoders (internal to codecs/).
// Specification: The Khronos Group, "EXT_meshopt_compression" (attribute codec version 0, triangle
// codec version 1, Appendix B filters).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/meshopt_views.h"

namespace jt::codecs {

// `bytes` (count elements of `stride` bytes, already filtered) through the attribute codec.
MeshoptView attribute_view(const std::vector<std::uint8_t>& bytes, std::size_t count, std::size_t stride,
                           MeshoptFilter filter, int target);
// A triangle list through the triangle codec (version 1), stored as 2- or 4-byte indices.
MeshoptView triangle_view(const std::vector<std::uint32_t>& indices, std::size_t vertices);
// Any index sequence (strips, lines, sparse indices) through the index codec, stored as 2- or
// 4-byte indices (`index_size`).
MeshoptView index_sequence_view(const std::vector<std::uint32_t>& indices, std::size_t vertices,
                                std::size_t index_size);
// A view's stream decoded and unfiltered: the bytes its bufferView holds. Throws MeshIoError.
std::vector<std::uint8_t> decode_view(const MeshoptView& view);

// The exponential filter's word for m · 2^e (e in -100..100, |m| < 2^23).
std::uint32_t exponential_word(int e, std::int32_t m);

}  // namespace jt::codecs
