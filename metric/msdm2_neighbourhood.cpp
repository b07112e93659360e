#include "metric/msdm2_neighbourhood.h"

#include <algorithm>
#include <cmath>

namespace jt::metric {

void gather_neighbourhoods(const NeighbourhoodInputs& in, std::uint32_t v, const double* h,
                           WalkScratch& scratch, std::vector<NeighbourhoodSample>* samples,
                           std::vector<SampleSource>* sources) {
  const PointPair* pts = in.points;
  const int k = in.num_scales;
  auto curv = [&](std::uint32_t u, int i) -> const CurvaturePair& {
    return in.curvature[std::size_t(u) * k + i];
  };
  const Vec3& origin = pts[v].a;
  const Vec3& origin_b = pts[v].b;
  double inv_two_var[WalkScratch::kMaxRadii], h_sq[WalkScratch::kMaxRadii], on_sphere[WalkScratch::kMaxRadii];
  for (int i = 0; i < k; ++i) {
    const double sigma = h[i] / 2;
    inv_two_var[i] = 1.0 / (2.0 * sigma * sigma);
    h_sq[i] = h[i] * h[i];
    on_sphere[i] = std::exp(-h_sq[i] * inv_two_var[i]);
    samples[i].clear();
    samples[i].push_back({curv(v, i).a, curv(v, i).b, 1.0, 1.0});
    if (sources) sources[i].assign(1, {v, v, 0.0});
  }
  // Crossings lie on the sphere, where the weight on A is the same for all: one exp per scale
  // instead of one per crossing (the value differs from the per-sample exp by rounding only).
  auto weight_a = [&](int i, double d_sq) {
    return std::abs(d_sq - h_sq[i]) <= 1e-12 * h_sq[i] ? on_sphere[i] : std::exp(-d_sq * inv_two_var[i]);
  };
  auto add = [&](int i, double c1, double c2, const Vec3& at_a, const Vec3& at_b, SampleSource source) {
    const double w1 = weight_a(i, (at_a - origin).squaredNorm());
    if (in.a_side_only)
      samples[i].push_back({c1, 0.0, w1, 0.0});
    else
      samples[i].push_back({c1, c2, w1, std::exp(-(at_b - origin_b).squaredNorm() * inv_two_var[i])});
    if (sources) sources[i].push_back(source);
  };
  auto position = [pts](std::uint32_t u) -> const Vec3& { return pts[u].a; };
  auto on_edge = [&](std::uint32_t p, const Spoke& s, const Vec3& edge, WalkScratch::Mask scales,
                     const Vec3* clipped, const bool* was_clipped) {
    const std::uint32_t w = s.to;
    const double full = std::sqrt(edge.dot(edge));
    for (int i = 0; i < k; ++i) {
      if (!(scales >> i & 1) || !was_clipped[i]) continue;  // unclipped: sampled when w joins
      if (full == 0.0) {
        add(i, curv(w, i).a, curv(w, i).b, pts[w].a, pts[w].b, {w, w, 0.0});
        continue;
      }
      const double t = std::sqrt(clipped[i].dot(clipped[i])) / full;
      add(i, (1 - t) * curv(p, i).a + t * curv(w, i).a, (1 - t) * curv(p, i).b + t * curv(w, i).b,
          pts[p].a + clipped[i], pts[p].b + t * (pts[w].b - pts[p].b), {p, w, t});
    }
  };
  auto on_join = [&](std::uint32_t w, WalkScratch::Mask scales) {
    for (int i = 0; i < k; ++i)
      if (scales >> i & 1) add(i, curv(w, i).a, curv(w, i).b, pts[w].a, pts[w].b, {w, w, 0.0});
  };
  nested_sphere_walk(*in.graph, in.num_vertices, position, v, h, k, scratch, clip_to_sphere_neighbourhood,
                     on_edge, on_join);
}

double local_distortion(const std::vector<NeighbourhoodSample>& samples) {
  double sw1 = 0, sw2 = 0, sc1 = 0, sc2 = 0;
  for (const auto& s : samples) {
    sw1 += s.w1;
    sw2 += s.w2;
    sc1 += s.w1 * s.c1;
    sc2 += s.w2 * s.c2;
  }
  const double mu1 = sc1 / sw1, mu2 = sc2 / sw2;
  double var1 = 0, var2 = 0, cov = 0;
  for (const auto& s : samples) {
    var1 += s.w1 * (s.c1 - mu1) * (s.c1 - mu1);
    var2 += s.w2 * (s.c2 - mu2) * (s.c2 - mu2);
    cov += s.w2 * (s.c1 - mu1) * (s.c2 - mu2);
  }
  const double sigma1 = std::sqrt(var1 / sw1), sigma2 = std::sqrt(var2 / sw2);
  cov /= sw1;  // the reference's normalisation, kept for agreement
  return local_distortion_from_moments(mu1, mu2, sigma1, sigma2, cov);
}

double local_distortion_from_moments(double mu1, double mu2, double sigma1, double sigma2, double cov) {
  const double lum = std::abs(mu1 - mu2) / (std::max(mu1, mu2) + 1);
  const double con = std::abs(sigma1 - sigma2) / (std::max(sigma1, sigma2) + 1);
  const double str = std::abs(sigma1 * sigma2 - cov) / (sigma1 * sigma2 + 1);
  return (lum + con + 0.5 * str) / 2.5;
}

}  // namespace jt::metric
