// One tuned primitive of a glTF asset candidate, encoded by the codec the candidate's options ask
// for: Draco (KHR_draco_mesh_compression, codecs/draco_primitive_codec.h), meshopt
// (EXT_meshopt_compression with KHR_mesh_quantization, codecs/meshopt_primitive_codec.h), or the
// primitive's own encoding as it came in. Under CodecChoice::Auto the one that costs the file
// fewest bytes is kept, and what the judge sees is that encoding's decoded geometry, so the
// candidate is scored as it is written. Both codecs put positions on the asset's grid with the
// same position bits and take the same attribute plan (tuner/attribute_plan.h).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "codecs/draco_primitive_codec.h"
#include "codecs/encode_options.h"
#include "codecs/meshopt_primitive_codec.h"
#include "core/gltf_asset.h"
#include "core/gltf_writer.h"
#include "tuner/attribute_plan.h"
#include "tuner/position_grid.h"

namespace jt::tuner {

enum class PrimitiveCodec { Draco, Meshopt, Input };
std::string to_string(PrimitiveCodec codec);  // "draco", "meshopt", "input"

struct PrimitiveEncoding {
  PrimitiveCodec codec = PrimitiveCodec::Draco;
  codecs::EncodedPrimitive draco;            // when Draco was encoded (kept or compared)
  codecs::MeshoptEncoded meshopt;            // when meshopt was encoded
  const PrimitiveGeometry* input = nullptr;  // the primitive as read (codec Input)
  // What each option costs the file (streams and the JSON that describes them; 0: not tried or
  // not possible), and the chosen one's.
  std::size_t draco_bytes = 0, meshopt_bytes = 0, input_bytes = 0, bytes = 0;
  // Why meshopt (or Draco) could not take the primitive, when one could not; empty otherwise.
  std::string note;

  // What the file gives a viewer for this primitive.
  const PrimitiveGeometry& decoded() const;
  // The same, moved out (copied for Input): for a candidate that keeps only what it draws.
  PrimitiveGeometry release_decoded();
  // The chosen codec's stream bytes alone (the input's geometry bytes for Input).
  std::size_t stream_bytes() const;
  double encode_seconds() const;
  // The library decoder's time for the chosen stream (0 for Input: nothing new was decoded).
  double decode_seconds() const;
  // The writer's replacement for it, held in `storage`; nullptr keeps the primitive as read.
  const DracoReplacement* replacement(DracoReplacement& storage) const;
};

// Estimated JSON bytes each codec adds to the file for one primitive beyond its streams (the views
// and extension objects the writer emits; accessors cost both codecs alike): the choice weighs
// these so that many small primitives do not pick meshopt's one view per attribute for a few
// stream bytes. The whole file's bytes are measured exactly afterwards.
inline constexpr std::size_t kDracoJsonBytes = 140, kMeshoptJsonBytesPerView = 190;

// `g`: the geometry to encode (the level's); `as_read`: the asset's primitive; `grid`: its mesh's
// grid at the candidate's qp (empty for integer positions); `plan`: its attribute bits.
// `input_allowed`: g is the input's own geometry, so the input's encoding is a candidate (Auto).
// Throws what the Draco codec throws when Draco is required (forced, or meshopt failed as well).
PrimitiveEncoding encode_tuned_primitive(const PrimitiveGeometry& g, const AssetPrimitive& as_read,
                                         const PrimitivePlan& plan, const std::optional<MeshGrid>& grid,
                                         const codecs::EncodeOptions& options, bool input_allowed);

}  // namespace jt::tuner
