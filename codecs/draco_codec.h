// Real Draco candidates: a mesh encoded at some position quantization, the bytes it costs in a raw
// .drc and in a .glb with KHR_draco_mesh_compression, and the decoded mesh the metrics score.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "codecs/encode_options.h"
#include "core/mesh.h"
#include "core/primitive_geometry.h"

namespace jt::codecs {

struct Encoded {
  int qp = 0;
  std::vector<std::uint8_t> drc;  // the raw Draco bitstream
  std::size_t drc_bytes = 0;
  std::size_t glb_bytes = 0;  // exact size of make_draco_glb() for the same mesh and options
  // The .drc decoded back, positions welded (core's from_draco_mesh) and cleaned as load_mesh cleans
  // a file: what the metrics compare, and what reading the written file gives.
  jt::Mesh decoded;
  // glTF asset candidates only (tuner/asset_candidates.h): each primitive's decoded geometry, in the
  // asset's primitive order (empty for untuned ones), so the candidate can be rendered with its
  // materials and textures. Empty for a bare mesh, whose `decoded` is all there is to draw.
  std::vector<jt::PrimitiveGeometry> primitives;
  // Faces whose corners quantization welded together (degenerate, dropped from `decoded`), and
  // vertices left unused by that.
  std::size_t collapsed_faces = 0;
  std::size_t collapsed_vertices = 0;
  double encode_seconds = 0.0;  // Draco encoding of the .drc (the GLB's encode is not counted)
  double decode_seconds = 0.0;  // Draco decoding of the .drc, conversion to jt::Mesh, cleaning
};

// Throws std::invalid_argument for options out of range, std::runtime_error when Draco fails (an
// empty mesh, a mesh Draco cannot index).
Encoded encode(const jt::Mesh& mesh, const EncodeOptions& options);

// A glTF 2.0 binary whose one mesh is Draco-compressed (KHR_draco_mesh_compression, written by
// Draco's own glTF encoder) with the same quantization and speed as encode().
std::vector<std::uint8_t> make_draco_glb(const jt::Mesh& mesh, const EncodeOptions& options);

// Size of the same mesh as an uncompressed GLB (float32 positions, uint32 indices): the "no codec"
// baseline.
std::size_t uncompressed_glb_size(const jt::Mesh& mesh);

// Writes the encoded mesh as .glb (Draco-compressed glTF) or .drc by the path's extension, through a
// temporary file renamed into place. Throws std::runtime_error naming the path otherwise.
void write_encoded(const jt::Mesh& mesh, const EncodeOptions& options, const std::string& path);

}  // namespace jt::codecs
