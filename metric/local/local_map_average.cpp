#include "metric/local/local_map_average.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "metric/geometry/sphere_walk.h"

namespace jt::metric {

std::vector<std::vector<double>> gaussian_averages(const Mesh& mesh, const MeshGraph& graph,
                                                   const std::vector<double>& values,
                                                   const std::vector<double>& radii) {
  const std::size_t n = mesh.num_vertices();
  if (values.size() != n || graph.num_vertices() != n)
    throw std::invalid_argument("gaussian_averages: " + std::to_string(values.size()) + " values for " +
                                std::to_string(n) + " vertices");
  if (radii.size() > static_cast<std::size_t>(WalkScratch::kMaxRadii))
    throw std::invalid_argument("gaussian_averages: at most " + std::to_string(WalkScratch::kMaxRadii) +
                                " radii");
  std::vector<std::vector<double>> out(radii.size());
  // Radius 0 is the identity; the walk handles the others.
  std::vector<double> walked;
  std::vector<int> slot;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    if (!(radii[i] >= 0.0) || !std::isfinite(radii[i]))
      throw std::invalid_argument("gaussian_averages: radius must be finite and >= 0");
    if (radii[i] == 0.0) {
      out[i] = values;
    } else {
      out[i].assign(n, 0.0);
      slot.push_back(static_cast<int>(i));
      walked.push_back(radii[i]);
    }
  }
  if (walked.empty()) return out;
  const int k = static_cast<int>(walked.size());
  double inv_two_var[WalkScratch::kMaxRadii];
  for (int i = 0; i < k; ++i) inv_two_var[i] = 1.0 / (2.0 * (walked[i] / 2.0) * (walked[i] / 2.0));

  const auto& pos = mesh.positions;
  tbb::enumerable_thread_specific<WalkScratch> scratch;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& range) {
    WalkScratch& s = scratch.local();
    double sum[WalkScratch::kMaxRadii], weight[WalkScratch::kMaxRadii];
    for (std::size_t v = range.begin(); v != range.end(); ++v) {
      const Vec3& o = pos[v];
      for (int i = 0; i < k; ++i) {
        sum[i] = values[v];  // the centre sample, weight exp(0) = 1
        weight[i] = 1.0;
      }
      auto add = [&](int i, const Vec3& p, double value) {
        const double w = std::exp(-(p - o).squaredNorm() * inv_two_var[i]);
        sum[i] += w * value;
        weight[i] += w;
      };
      // Every vertex connected to o inside the sphere joins, whatever the edge's direction (MSDM2's
      // outward-only walk misses vertices on regular grids), and every edge from the region to
      // outside adds its crossing point. One pass grows all radii, each vertex joining each region
      // once, so each such edge is met once per radius.
      const WalkScratch::Mask all = static_cast<WalkScratch::Mask>((1u << k) - 1);
      s.begin(n);
      s.join(static_cast<std::uint32_t>(v), all);
      s.stack.push_back({static_cast<std::uint32_t>(v), all});
      while (!s.stack.empty()) {
        const auto [p, scales] = s.stack.back();
        s.stack.pop_back();
        const Vec3& pp = pos[p];
        const Vec3 from_o = pp - o;
        for (const Spoke* sp = graph.begin(p); sp != graph.end(p); ++sp) {
          // A neighbour already in every region p is growing is inside them: no crossing, nothing
          // new. Most spokes end there, so this test carries the walk's speed.
          if ((s.regions(sp->to) & scales) == scales) continue;
          const Vec3& pw = pos[sp->to];
          const double dist_sq = (pw - o).squaredNorm();
          WalkScratch::Mask entered = 0;
          for (int i = 0; i < k; ++i) {
            if (!(scales >> i & 1)) continue;
            const double r = walked[i];
            if (dist_sq <= r * r) {
              entered |= static_cast<WalkScratch::Mask>(1u << i);
              continue;
            }
            // p is inside and w outside: c <= 0 < a, so the crossing t is real and in [0, 1].
            const Vec3 e = pw - pp;
            const double a = e.squaredNorm(), b = 2.0 * e.dot(from_o), c = from_o.squaredNorm() - r * r;
            const double t =
                std::clamp((-b + std::sqrt(std::max(0.0, b * b - 4.0 * a * c))) / (2.0 * a), 0.0, 1.0);
            add(i, pp + t * e, (1.0 - t) * values[p] + t * values[sp->to]);
          }
          const WalkScratch::Mask fresh = static_cast<WalkScratch::Mask>(entered & ~s.regions(sp->to));
          if (!fresh) continue;
          s.join(sp->to, fresh);
          for (int i = 0; i < k; ++i)
            if (fresh >> i & 1) add(i, pw, values[sp->to]);
          s.stack.push_back({sp->to, fresh});
        }
      }
      for (int i = 0; i < k; ++i) out[slot[i]][v] = sum[i] / weight[i];
    }
  });
  return out;
}

std::vector<double> gaussian_average(const Mesh& mesh, const MeshGraph& graph,
                                     const std::vector<double>& values, double radius) {
  return std::move(gaussian_averages(mesh, graph, values, {radius}).front());
}

}  // namespace jt::metric
