// The quantization box for positions that the codecs share (Draco's explicit quantization box; the
// meshopt codec's exponent). Primitives quantized on one shared box land on one shared lattice, so
// vertices that coincide in the input (meshes that touch) still coincide decoded.
#pragma once

#include <array>

namespace jt::codecs {

struct PositionGrid {
  std::array<float, 3> origin{};
  float range = 0;  // edge of the cube; every position must lie in [origin, origin + range]
};

}  // namespace jt::codecs
