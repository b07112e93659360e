// QEM levels of detail of a glTF primitive that keep every vertex attribute intact.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/primitive_geometry.h"
#include "lod/simplify.h"

namespace jt::lod {

struct PrimitiveLevel {
  double ratio = 1;  // requested fraction of the input triangles
  PrimitiveGeometry geometry;
  std::size_t faces = 0, target_faces = 0;
  bool reached_target = false;
  std::string limit_reason;
  double max_quadric_error = 0;  // as LodLevel::max_quadric_error
};

// QEM levels of `g`, from one decimation pass of lod's engine (simplify_chain: levels in descending
// ratio order, same stopping rules, the locking options apply). Every output vertex is an input glTF
// vertex copied whole (all attributes exactly), so skin weights still sum to 1, joints stay in range
// and tangents stay unit with w = +-1. Attribute seams (any two glTF vertices at one position whose
// attributes differ: UV, normal, colour, skin-weight, tangent borders) and boundaries are locked with
// the default options. Output vertices are compacted in first-use order; the ratio-1 level is `g`
// itself (same vertices and triangles in the same order). Throws std::invalid_argument for a
// primitive whose first attribute is not a float VEC3 POSITION, whose attributes disagree on the
// vertex count, or whose indices are out of range or not a triangle list.
std::vector<PrimitiveLevel> simplify_primitive_chain(const PrimitiveGeometry& g,
                                                     const std::vector<double>& ratios,
                                                     const SimplifyOptions& options = {});

}  // namespace jt::lod
