// Lossless vertex merging for glTF primitives: glTF vertices equal in every attribute (bit for bit)
// become one. Exporters often write each triangle corner as its own vertex (CesiumMan: 12,005
// vertices, 3,273 distinct), and Draco keeps exact copies as separate points, so merging them first
// changes nothing a viewer sees and shrinks the stream several times.
#pragma once

#include "core/primitive_geometry.h"

namespace jt {

// The same primitive over its distinct vertices, numbered by first use; triangles unchanged.
PrimitiveGeometry merge_identical_vertices(const PrimitiveGeometry& g);

}  // namespace jt
