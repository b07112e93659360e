// Generated glTF primitives with every kind of vertex attribute, shared by the codecs and lod tests.
#pragma once

#include <cstddef>

#include "core/primitive_geometry.h"

namespace jt::test {

// A UV sphere cut open below the pole at the bottom (so its last ring is a boundary), split the way a
// glTF exporter splits it: the u = 0 / u = 1 column is doubled, every pole vertex is its own glTF
// vertex (one per segment, different UV and tangent), and the ring at `rings / 2` is doubled with a
// different COLOR_0, TEXCOORD_1 and tangent handedness on each side (a mirrored-UV seam). Attributes:
// POSITION, NORMAL, TANGENT (vec4, w = +1 above the seam ring, -1 below), TEXCOORD_0, TEXCOORD_1,
// COLOR_0 (normalized uint8 vec4), JOINTS_0 (uint8 vec4), WEIGHTS_0 (float vec4 summing to 1). Joints
// and weights depend on position only, so they are continuous across the seams.
PrimitiveGeometry seamed_sphere(int rings = 16, int segments = 24);

// An open height field over [x0, x1] x [0, 1] (columns at x0 + i * step), POSITION and NORMAL only.
PrimitiveGeometry height_field(double x0, double x1, double step);

}  // namespace jt::test
