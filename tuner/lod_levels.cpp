#include "tuner/lod_levels.h"

namespace jt::tuner {

ShippedLevel ship_level(const CandidateSource& source, const lod::LodLevel& level, std::size_t index, int qp,
                        const codecs::EncodeOptions& base) {
  ShippedLevel s;
  s.index = index;
  s.faces = level.faces;
  if (qp <= 0) {
    s.shipped.decoded = level.mesh;
    s.shipped.primitives = source.level_primitives(index);
    s.shipped.glb_bytes = source.uncompressed_level_bytes(index);
    return s;
  }
  codecs::EncodeOptions e = base;
  e.qp = qp;
  s.shipped = source.encode(index, e);
  s.qp = qp;
  return s;
}

}  // namespace jt::tuner
