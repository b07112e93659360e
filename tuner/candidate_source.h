// Where the tuner's candidates come from. A bare mesh is simplified and encoded as one mesh; a glTF
// asset (tuner/asset_candidates.h) simplifies and encodes each tuned primitive and writes the whole
// asset back. Either way a candidate is a level of detail at some Draco settings, its bytes, and the
// decoded geometry the metrics compare.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "codecs/draco_codec.h"
#include "core/gltf_asset.h"
#include "lod/simplify.h"

namespace jt::tuner {

class CandidateSource {
 public:
  virtual ~CandidateSource() = default;
  // The levels in the order of `ratios` (one decimation pass; stops when a level cannot shrink).
  // LodLevel::mesh is the level's geometry as the metrics see it.
  virtual const std::vector<lod::LodLevel>& build_levels(const std::vector<double>& ratios,
                                                         const lod::SimplifyOptions& options) = 0;
  // Level `level` of the last build_levels() encoded with `options`; level 0 of ratio 1 is the input.
  // Encoded::glb_bytes is what the written file costs; drc_bytes the geometry alone.
  virtual codecs::Encoded encode(std::size_t level, const codecs::EncodeOptions& options) const = 0;
  // The input itself at `options` (for baselines outside the grid).
  virtual codecs::Encoded encode_input(const codecs::EncodeOptions& options) const = 0;
  // Writes the candidate (re-encoded with the same settings, so the bytes are the ones reported);
  // returns the bytes written (every file of a .gltf together).
  virtual std::size_t write(std::size_t level, const codecs::EncodeOptions& options,
                            const std::string& path) const = 0;
  // Level `level` written with uncompressed geometry; returns the bytes written.
  virtual std::size_t write_uncompressed(std::size_t level, const std::string& path) const = 0;
  // What that file costs.
  virtual std::size_t uncompressed_level_bytes(std::size_t level) const = 0;
  // The "no codec" baseline: the input with uncompressed geometry.
  virtual std::size_t uncompressed_bytes() const = 0;
  // The geometry's share of that (all of it for a bare mesh).
  virtual std::size_t uncompressed_geometry_bytes() const = 0;
  // Each primitive's geometry at `level`, uncompressed, in the asset's primitive order (empty for
  // untuned ones): what an uncompressed level draws with its materials. Empty for a bare mesh.
  virtual std::vector<PrimitiveGeometry> level_primitives(std::size_t /*level*/) const { return {}; }
  // The glTF asset the candidates are written back into (nullptr for a bare mesh): what the
  // rendered JOD draws, with its materials and textures.
  virtual std::shared_ptr<const GltfAsset> gltf_asset() const { return nullptr; }
};

// Today's bare-mesh source: codecs::encode of one mesh, .glb or .drc by the output's extension.
std::unique_ptr<CandidateSource> mesh_source(const Mesh& mesh);

}  // namespace jt::tuner
