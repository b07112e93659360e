// A glTF primitive encoded as a KHR_draco_mesh_compression stream carrying every attribute, with
// per-attribute quantization, and the stream decoded back: what a viewer will get from the file.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "codecs/position_grid.h"
#include "core/draco_primitive.h"
#include "core/primitive_geometry.h"

namespace jt::codecs {

// Quantization bits per kind of attribute, 0-30; 0 = lossless (no quantization). Integer attributes
// (JOINTS_n, normalized-integer colours or weights, ...) are never quantized: Draco only quantizes
// floats, so they always pass losslessly. Float attributes without a kind of their own (_CUSTOM) are
// lossless too.
struct PrimitiveBits {
  int position = 11;
  int normal = 10;
  int texcoord = 12;
  int color = 8;
  int tangent = 0;
  int weights = 0;
  std::optional<PositionGrid> grid;  // set: positions quantize on this box, not the primitive's bounds
  // Bits for particular semantics ("TEXCOORD_1", "NORMAL"), overriding the kind's setting above.
  std::vector<std::pair<std::string, int>> per_semantic;
  int speed = 3;  // Draco encoder/decoder speed 0-10, as codecs::EncodeOptions
};

struct EncodedPrimitive {
  std::vector<std::uint8_t> stream;  // the Draco bitstream for the bufferView
  DracoAttributeIds attribute_ids;   // for the extension's "attributes" object, in the input's order
  // The stream decoded back (same semantics, order and component types as the input): what the file
  // gives a viewer, and so what the accessors must describe (count = decoded.num_vertices()). Its
  // vertices and triangles are in Draco's order, not the input's; see encode_primitive.
  PrimitiveGeometry decoded;
  double encode_seconds = 0, decode_seconds = 0;
};

// JOINTS_n come back (and so are written) in the smallest unsigned type that holds every index:
// UNSIGNED_BYTE when all are below 256, else UNSIGNED_SHORT; their values are unchanged.
// Throws std::invalid_argument for bits or speed out of range, a grid with a non-positive range or
// not enclosing every position, or a grid without position quantization; MeshIoError for an
// inconsistent primitive; std::runtime_error when Draco fails (e.g. no triangles).
//
// What Draco does to the points (Debian's Draco 1.5.5, checked by tests/codecs/draco_primitive_test):
// with edgebreaker (speed < 10) the decoder rebuilds the points from the connectivity, so `decoded`
// has its vertices in traversal order and triangles in Draco's order, and the count can differ from
// the input's either way: vertices no triangle uses are dropped, triangles with a repeated index are
// dropped, and non-manifold vertices (e.g. a triangle repeated over existing edges) are split into
// extra points. A manifold primitive whose vertices are all used comes back with exactly its vertex
// and triangle count; exact copies of a vertex stay separate points. Sequential encoding (speed 10)
// keeps the points and triangles as given.
EncodedPrimitive encode_primitive(const PrimitiveGeometry& g, const PrimitiveBits& bits);

}  // namespace jt::codecs
