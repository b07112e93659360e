#include "metric/msdm2/msdm2_neighbourhood.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "metric/msdm2/msdm2_exp.h"

namespace jt::metric {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Turns exponents into weights in place. On CPUs with AVX2 the clone does four at a time. AVX2 alone
// has no FMA, so both clones perform the same IEEE operations and give the same bits whichever runs;
// an "avx512f" or "fma" clone would contract the polynomial into FMAs and change the last bits from
// machine to machine.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void exponentiate(double* x, std::size_t n) {
  for (std::size_t j = 0; j < n; ++j) x[j] = gaussian_exp(x[j]);
}

// Field by field into the vector's own memory: building the struct on the stack and copying it
// made every push wait on a failed store-to-load forwarding (two 8-byte stores read as one 16-byte
// load), which cost more than the rest of the walk.
inline void push(std::vector<SampleSource>& sources, std::uint32_t p, std::uint32_t w, double t) {
  SampleSource& s = sources.emplace_back();
  s.p = p;
  s.w = w;
  s.t = t;
}

// The fields one sample reads at one scale.
struct FieldAtScale {
  explicit FieldAtScale(const SampleField& f)
      : pts(f.points), curv(f.curvature + f.scale), k(static_cast<std::size_t>(f.num_scales)) {}
  const CurvaturePair& at(std::uint32_t u) const { return curv[u * k]; }
  // C_A and C_B at the sample: (1-t)·C(p) + t·C(w).
  double c1(const SampleSource& s) const { return (1 - s.t) * at(s.p).a + s.t * at(s.w).a; }
  double c2(const SampleSource& s) const { return (1 - s.t) * at(s.p).b + s.t * at(s.w).b; }
  // The sample's position on A and its counterpart on B: p + t·(w - p) with each side's points.
  Vec3 on_a(const SampleSource& s) const { return lerp(pts[s.p].a, pts[s.w].a, s.t); }
  Vec3 on_b(const SampleSource& s) const { return lerp(pts[s.p].b, pts[s.w].b, s.t); }
  static Vec3 lerp(const Vec3& p, const Vec3& w, double t) { return p + t * (w - p); }
  const PointPair* pts;
  const CurvaturePair* curv;
  std::size_t k;
};

// Sums over the samples are kept in four interleaved partial sums (sample j in lane j mod 4), added
// pairwise at the end: with one running sum every addition waited for the previous one, which made
// these short loops latency-bound. The order is fixed, so every machine gets the same bits.
constexpr int kLanes = 4;
inline double lanes_total(const double (&lane)[kLanes]) { return (lane[0] + lane[1]) + (lane[2] + lane[3]); }

// Σw and the weighted mean Σwc/Σw.
struct WeightedMean {
  double sum_w, mean;
};
WeightedMean weighted_mean(const double* w, const double* c, std::size_t count) {
  double sw[kLanes] = {}, swc[kLanes] = {};
  std::size_t j = 0;
  for (; j + kLanes <= count; j += kLanes)
    for (int l = 0; l < kLanes; ++l) {
      sw[l] += w[j + l];
      swc[l] += w[j + l] * c[j + l];
    }
  for (; j < count; ++j) {
    sw[j % kLanes] += w[j];
    swc[j % kLanes] += w[j] * c[j];
  }
  const double total_w = lanes_total(sw);
  return {total_w, lanes_total(swc) / total_w};
}

// Σw(c - μ)².
double weighted_square_deviation(const double* w, const double* c, double mu, std::size_t count) {
  double acc[kLanes] = {};
  std::size_t j = 0;
  for (; j + kLanes <= count; j += kLanes)
    for (int l = 0; l < kLanes; ++l) acc[l] += w[j + l] * (c[j + l] - mu) * (c[j + l] - mu);
  for (; j < count; ++j) acc[j % kLanes] += w[j] * (c[j] - mu) * (c[j] - mu);
  return lanes_total(acc);
}

// Σw·d·(c - μ): the covariance's sum, with d the other side's deviations.
double weighted_co_deviation(const double* w, const double* d, const double* c, double mu,
                             std::size_t count) {
  double acc[kLanes] = {};
  std::size_t j = 0;
  for (; j + kLanes <= count; j += kLanes)
    for (int l = 0; l < kLanes; ++l) acc[l] += w[j + l] * d[j + l] * (c[j + l] - mu);
  for (; j < count; ++j) acc[j % kLanes] += w[j] * d[j] * (c[j] - mu);
  return lanes_total(acc);
}

void reserve(SampleScratch& scratch, std::size_t count) {
  if (scratch.c1.size() >= count) return;
  scratch.c1.resize(count);
  scratch.c2.resize(count);
  scratch.exponent.resize(count);
}
}  // namespace

void collect_neighbourhood_sources(const MeshGraph& graph, const Vec3* positions, std::size_t num_vertices,
                                   std::uint32_t v, const double* h, int num_radii, WalkScratch& scratch,
                                   NeighbourhoodSources& out) {
  // The traversal of nested_sphere_walk, written out for this one use: it only needs each crossing's
  // parameter t, which the clip computes anyway, so the clipped edge vector and its length (two more
  // square roots and a division per crossing) are never formed. The clipping rule is the reference
  // implementation's for neighbourhoods, whose degenerate cases differ from the curvature walk's
  // (clip_to_sphere_curvature) on purpose.
  using Mask = WalkScratch::Mask;
  const int k = num_radii;
  const Mask all = static_cast<Mask>((1u << k) - 1);
  double r_sq[WalkScratch::kMaxRadii], surely_inside[WalkScratch::kMaxRadii],
      surely_outside[WalkScratch::kMaxRadii];
  for (int i = 0; i < k; ++i) {
    r_sq[i] = h[i] * h[i];
    surely_inside[i] = r_sq[i] * (1.0 - 1e-6);  // see nested_sphere_walk
    surely_outside[i] = r_sq[i] * (1.0 + 1e-6);
    out.samples[i].assign(1, {v, v, 0.0});
    out.on_sphere[i].clear();
  }
  std::vector<SampleSource>* sources = out.samples;
  const Vec3 origin = positions[v];
  scratch.begin(num_vertices);
  scratch.join(v, all);
  scratch.push(v, all);
  while (!scratch.stack.empty()) {
    const auto [p, scales] = scratch.stack.back();
    scratch.stack.pop_back();
    const Vec3 pp = positions[p];
    const Vec3 from_origin = pp - origin;
    const double c_base = from_origin.dot(from_origin);
    // Radii whose sphere p is well inside: for those an edge whose far end is well outside crosses
    // the sphere once, at a t in (1e-16, 1) by far more than the rounding of t (t >= 5e-7·r/|e|
    // there, and no edge of a mesh is 1e9 radii long), so the quadratic's case analysis is skipped.
    Mask deep = 0;
    for (int i = 0; i < k; ++i) deep |= static_cast<Mask>((c_base < surely_inside[i]) << i);
    deep &= scales;
    const Spoke* begin = graph.begin(p);
    const int degree = static_cast<int>(graph.end(p) - begin);
    // The outward test for every spoke first, without branches, then a loop over the taken ones: a
    // data-dependent branch per spoke mispredicted about half the time.
    std::uint64_t taken = 0;
    if (p == v) {
      taken = degree >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << degree) - 1;
    } else {
      for (int j = 0; j < degree && j < 64; ++j)
        taken |= std::uint64_t((positions[begin[j].to] - pp).dot(from_origin) > 0.0) << j;
    }
    for (int j = 0; j < degree; ++j) {
      if (j < 64 ? !(taken >> j & 1) : (p != v && !((positions[begin[j].to] - pp).dot(from_origin) > 0.0)))
        continue;
      const std::uint32_t w = begin[j].to;
      const Vec3 edge = positions[w] - pp;
      const double a = edge.dot(edge);
      // NaN for a zero-length edge, so that it fails both quick tests below and takes its own case.
      const double far_sq = a > 0.0 ? (positions[w] - origin).squaredNorm() : kNaN;
      const double b = 2.0 * edge.dot(from_origin);
      Mask entered = 0;
      for (int i = 0; i < k; ++i) {
        if (!(scales >> i & 1)) continue;
        if (far_sq < surely_inside[i]) {
          // The radii grow with i, so w is well inside every larger sphere too.
          entered |= static_cast<Mask>(scales & ~((1u << i) - 1));
          break;
        }
        const double c = c_base - r_sq[i];
        if (far_sq > surely_outside[i] && (deep >> i & 1)) {
          push(out.on_sphere[i], p, w, (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a));
          continue;
        }
        // The crossing of p + t·edge with the sphere, |p + t·edge - o|² = r²; the cases in the
        // reference's order.
        if (a == 0.0) {  // a zero-length edge samples its far end each time it is met
          push(sources[i], w, w, 0.0);
          continue;
        }
        const double delta = b * b - 4.0 * a * c;
        double t = delta < 0.0 ? 1.0 : (-b + std::sqrt(delta)) / (2.0 * a);
        if (t < 0.0 || delta < 0.0) {  // the whole edge, kept as "clipped"
          push(sources[i], p, w, 1.0);
        } else if (t >= 1.0) {
          entered |= static_cast<Mask>(1u << i);
        } else if (t < 1e-16) {
          push(sources[i], p, w, 0.01);
        } else {
          push(out.on_sphere[i], p, w, t);
        }
      }
      const Mask fresh = static_cast<Mask>(entered & ~scratch.regions(w));
      if (fresh) {
        scratch.join(w, fresh);
        for (int i = 0; i < k; ++i)
          if (fresh >> i & 1) push(sources[i], w, w, 0.0);
        scratch.push(w, fresh);
      }
    }
  }
  for (int i = 0; i < k; ++i) {
    out.first_on_sphere[i] = static_cast<std::uint32_t>(sources[i].size());
    sources[i].insert(sources[i].end(), out.on_sphere[i].begin(), out.on_sphere[i].end());
  }
}

NeighbourhoodScale::NeighbourhoodScale(double h) {
  const double sigma = h / 2;
  inv_two_var = 1.0 / (2.0 * sigma * sigma);
  on_sphere_weight = gaussian_exp(-(h * h) * inv_two_var);
}

ASideMoments a_side_moments(const SampleSource* sources, std::size_t count, std::size_t first_on_sphere,
                            std::uint32_t v, const NeighbourhoodScale& scale, const SampleField& field,
                            SampleScratch& scratch) {
  reserve(scratch, count);
  double* c1 = scratch.c1.data();
  double* e = scratch.exponent.data();
  const FieldAtScale f(field);
  const Vec3& origin = f.pts[v].a;
  for (std::size_t j = 0; j < first_on_sphere; ++j) {
    c1[j] = f.c1(sources[j]);
    e[j] = -(f.on_a(sources[j]) - origin).squaredNorm() * scale.inv_two_var;
  }
  exponentiate(e, first_on_sphere);
  for (std::size_t j = first_on_sphere; j < count; ++j) {
    c1[j] = f.c1(sources[j]);
    e[j] = scale.on_sphere_weight;
  }
  const auto [sw1, mu1] = weighted_mean(e, c1, count);
  return {sw1, mu1, std::sqrt(weighted_square_deviation(e, c1, mu1, count) / sw1)};
}

double local_distortion(const SampleSource* sources, std::size_t count, std::uint32_t v,
                        const ASideMoments& a, const NeighbourhoodScale& scale, const SampleField& field,
                        SampleScratch& scratch, bool c1_in_scratch) {
  reserve(scratch, count);
  double* d1 = scratch.c1.data();  // c₁ - μ₁
  double* c2 = scratch.c2.data();
  double* e = scratch.exponent.data();
  const FieldAtScale f(field);
  const Vec3& origin_b = f.pts[v].b;
  // Exponents first, then the exponentials in a loop of their own (which vectorises), then the sums.
  for (std::size_t j = 0; j < count; ++j) {
    const SampleSource& s = sources[j];
    d1[j] = (c1_in_scratch ? d1[j] : f.c1(s)) - a.mu1;
    c2[j] = f.c2(s);
    e[j] = -(f.on_b(s) - origin_b).squaredNorm() * scale.inv_two_var;
  }
  exponentiate(e, count);
  const auto [sw2, mu2] = weighted_mean(e, c2, count);
  const double sigma2 = std::sqrt(weighted_square_deviation(e, c2, mu2, count) / sw2);
  // Normalised by Σw₁, as the reference does, kept for agreement.
  const double cov = weighted_co_deviation(e, d1, c2, mu2, count) / a.sw1;
  const double mu1 = a.mu1, sigma1 = a.sigma1;
  const double lum = std::abs(mu1 - mu2) / (std::max(mu1, mu2) + 1);
  const double con = std::abs(sigma1 - sigma2) / (std::max(sigma1, sigma2) + 1);
  const double str = std::abs(sigma1 * sigma2 - cov) / (sigma1 * sigma2 + 1);
  return (lum + con + 0.5 * str) / 2.5;
}

}  // namespace jt::metric
