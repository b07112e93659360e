// Building a LOD table's levels: each QEM level of the source as it would ship, Draco-encoded at a
// qp or uncompressed, with the geometry the judges see (decoded when encoded).
#pragma once

#include <cstddef>

#include "codecs/draco_codec.h"
#include "lod/simplify.h"
#include "tuner/candidate_source.h"

namespace jt::tuner {

struct ShippedLevel {
  // decoded: what the geometric metrics compare; primitives: what the renderer draws for a glTF
  // asset (empty for a bare mesh); glb_bytes: the file's bytes as shipped.
  codecs::Encoded shipped;
  std::size_t index = 0;  // the source's level
  std::size_t faces = 0;  // of the level before encoding (the QEM level's triangle count)
  int qp = 0;             // 0: uncompressed
  std::size_t bytes() const { return shipped.glb_bytes; }
};

// Level `index` of the source's last build_levels() at `qp` (0: uncompressed) with `base`'s other
// settings.
ShippedLevel ship_level(const CandidateSource& source, const lod::LodLevel& level, std::size_t index, int qp,
                        const codecs::EncodeOptions& base);

}  // namespace jt::tuner
