// Gaussian-weighted averages of a per-vertex scalar field over sphere neighbourhoods (Guo et al.
// 2015 eq. 3; also the filter of Lee et al.'s mesh saliency).
#pragma once

#include <vector>

#include "core/mesh.h"
#include "metric/geometry/mesh_graph.h"

namespace jt::metric {

// For each radius h: at every vertex v, the average of `values` over N(v, h) — the vertices
// connected to v through edges inside the sphere of centre v and radius h (every direction, unlike
// MSDM2's outward-only walk), plus the points where edges leaving that set cross the sphere (values
// interpolated along the edge) — weighted by a Gaussian of the distance to v with standard deviation
// h/2, normalised to sum 1. A radius of 0 returns the field unchanged. At most WalkScratch::kMaxRadii radii;
// one walk per vertex serves them all. Throws std::invalid_argument on a field of the wrong length.
std::vector<std::vector<double>> gaussian_averages(const jt::Mesh& mesh, const MeshGraph& graph,
                                                   const std::vector<double>& values,
                                                   const std::vector<double>& radii);
std::vector<double> gaussian_average(const jt::Mesh& mesh, const MeshGraph& graph,
                                     const std::vector<double>& values, double radius);

}  // namespace jt::metric
