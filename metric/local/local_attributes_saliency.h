// Mesh saliency (Lee, Varshney & Jacobs 2005) as Guo et al. 2015 use it: a difference of Gaussians
// of the mean-curvature field at five scales, each scale's map rescaled and suppressed where it
// has many comparable peaks, then summed.
#pragma once

#include <vector>

#include "core/mesh.h"
#include "metric/geometry/mesh_graph.h"

namespace jt::metric {

// S_i = |G(H, σ_i) − G(H, 2σ_i)| for σ_i = 2ε, 3ε, 4ε, 5ε, 6ε, where G is the Gaussian-weighted
// average within 2σ (gaussian_averages() at radius 2σ, whose standard deviation is then σ). Each S_i
// is rescaled to [0, 1] and multiplied by (1 − m̄_i)², m̄_i the mean of its local maxima (vertices
// not below any neighbour, the global maximum excluded), which favours maps with a few strong
// peaks; the result is their sum. `epsilon` is a length (Lee et al.: 0.3% of the diagonal).
std::vector<double> mesh_saliency(const jt::Mesh& mesh, const MeshGraph& graph,
                                  const std::vector<double>& mean_curvature, double epsilon);

}  // namespace jt::metric
