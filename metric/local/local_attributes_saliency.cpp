#include "metric/local/local_attributes_saliency.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "metric/local/local_map_average.h"

namespace jt::metric {
namespace {

// Rescales s to [0, 1] and applies Lee et al.'s peak suppression in place.
void normalise_and_suppress(const MeshGraph& graph, std::vector<double>& s) {
  const std::size_t n = s.size();
  if (n == 0) return;
  const auto [lo_it, hi_it] = std::minmax_element(s.begin(), s.end());
  const double lo = *lo_it, span = *hi_it - *lo_it;
  const std::size_t global = static_cast<std::size_t>(hi_it - s.begin());
  if (!(span > 0.0)) {
    std::fill(s.begin(), s.end(), 0.0);  // a flat map holds no salient region
    return;
  }
  for (double& x : s) x = (x - lo) / span;
  double peak_sum = 0.0;
  std::size_t peaks = 0;
  for (std::size_t v = 0; v < n; ++v) {
    if (v == global || graph.degree(static_cast<std::uint32_t>(v)) == 0) continue;
    bool is_peak = true;
    for (const Spoke* sp = graph.begin(static_cast<std::uint32_t>(v));
         sp != graph.end(static_cast<std::uint32_t>(v)); ++sp)
      if (s[sp->to] > s[v]) {
        is_peak = false;
        break;
      }
    if (is_peak) {
      peak_sum += s[v];
      ++peaks;
    }
  }
  const double mean_peak = peaks ? peak_sum / static_cast<double>(peaks) : 0.0;
  const double factor = (1.0 - mean_peak) * (1.0 - mean_peak);
  for (double& x : s) x *= factor;
}

}  // namespace

std::vector<double> mesh_saliency(const Mesh& mesh, const MeshGraph& graph,
                                  const std::vector<double>& mean_curvature, double epsilon) {
  // The ten filters need eight distinct radii (2σ and 4σ for σ = 2ε..6ε), one nested walk.
  const std::vector<double> radii = {4 * epsilon,  6 * epsilon,  8 * epsilon,  10 * epsilon,
                                     12 * epsilon, 16 * epsilon, 20 * epsilon, 24 * epsilon};
  const std::vector<std::vector<double>> g = gaussian_averages(mesh, graph, mean_curvature, radii);
  // Index in `radii` of 2σ and 4σ for σ = 2ε, 3ε, 4ε, 5ε, 6ε.
  const int fine[5] = {0, 1, 2, 3, 4};
  const int coarse[5] = {2, 4, 5, 6, 7};
  const std::size_t n = mesh.num_vertices();
  std::vector<double> saliency(n, 0.0);
  std::vector<double> level(n);
  for (int i = 0; i < 5; ++i) {
    const std::vector<double>& a = g[fine[i]];
    const std::vector<double>& b = g[coarse[i]];
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) { level[v] = std::abs(a[v] - b[v]); });
    normalise_and_suppress(graph, level);
    for (std::size_t v = 0; v < n; ++v) saliency[v] += level[v];
  }
  return saliency;
}

}  // namespace jt::metric
