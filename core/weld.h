// Exact welding of equal positions, shared by the readers whose formats store corners or split
// vertices at attribute seams (STL, glTF).
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh.h"

namespace jt {

// For each input point, the index of its vertex in `unique` (points equal in all three coordinates
// share one vertex; vertices are numbered by first occurrence). Points must be finite.
std::vector<std::uint32_t> weld_exact(const std::vector<Vec3>& points, std::vector<Vec3>& unique);

// The same, merging every point within `tolerance` of another (transitively: a chain of close points
// is one vertex, placed at its first point). Exactly equal points always merge; tolerance 0 is
// weld_exact.
std::vector<std::uint32_t> weld_within(const std::vector<Vec3>& points, double tolerance,
                                       std::vector<Vec3>& unique);

}  // namespace jt
