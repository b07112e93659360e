#include "metric/classic/hausdorff.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "metric/classic/surface_sampling.h"

namespace jt::metric {
namespace {

// Subdivision depth limit of the branch and bound: a face's edges shrink by 2^-kMaxDepth, far below
// any tolerance that matters; reaching it means the bound could not be met (e.g. NaN distances).
constexpr int kMaxDepth = 20;

struct SubTriangle {
  std::array<Vec3, 3> p;  // corners
  std::array<Vec3, 3> q;  // their closest points on the other surface
  std::array<double, 3> d;
  int depth;
};

// Two bounds on the distance anywhere in the triangle, the smaller kept. Lipschitz: max d_i + L/√3,
// tight on large triangles. Through the corners' closest points q_i, which lie on the other surface:
// d(x) <= |x − q_i| for each i, and |x − q_i| is convex so its maximum over the triangle is at a
// corner, giving min_i max_j |p_j − q_i|; on small triangles that exceeds the distance only by about
// L²/(2d), so near the maximum it needs far fewer subdivisions.
double upper_bound(const SubTriangle& t) {
  const double longest = std::sqrt(std::max(
      {(t.p[1] - t.p[0]).squaredNorm(), (t.p[2] - t.p[1]).squaredNorm(), (t.p[0] - t.p[2]).squaredNorm()}));
  double through = std::numeric_limits<double>::infinity();
  for (const Vec3& q : t.q)
    through = std::min(through, std::sqrt(std::max({(t.p[0] - q).squaredNorm(), (t.p[1] - q).squaredNorm(),
                                                    (t.p[2] - q).squaredNorm()})));
  return std::min(std::max({t.d[0], t.d[1], t.d[2]}) + longest / std::sqrt(3.0), through);
}

struct Refined {
  double max;
  double upper_bound;  // no point of the surface is farther than this
  std::size_t queries;
};

// Best-first branch and bound over the sub-triangles of every face, in batches: the batch with the
// largest bounds is split and its midpoints are measured in parallel, while the heap itself is
// updated serially in a fixed order, so the result does not depend on thread scheduling. Stops when
// no bound exceeds (1 + tolerance)·max, or after `budget` queries (the bound is then reported as is).
Refined refine_max(const Mesh& from, const std::vector<double>& vd, const std::vector<Vec3>& vq,
                   const SurfaceProjector& to, double best, double tolerance, std::size_t budget) {
  constexpr std::size_t kBatch = 2048;
  std::vector<SubTriangle> pool;
  std::vector<std::size_t> free_slots;               // pool entries no longer in the heap
  std::vector<std::pair<double, std::size_t>> heap;  // (bound, index into pool)
  auto push = [&](const SubTriangle& t) {
    const double bound = upper_bound(t);
    if (bound <= (1.0 + tolerance) * best) return;
    std::size_t slot = pool.size();
    if (free_slots.empty()) {
      pool.push_back(t);
    } else {
      slot = free_slots.back();
      free_slots.pop_back();
      pool[slot] = t;
    }
    heap.emplace_back(bound, slot);
    std::push_heap(heap.begin(), heap.end());
  };
  for (const Tri& tri : from.faces)
    push({{from.positions[tri[0]], from.positions[tri[1]], from.positions[tri[2]]},
          {vq[tri[0]], vq[tri[1]], vq[tri[2]]},
          {vd[tri[0]], vd[tri[1]], vd[tri[2]]},
          0});

  Refined out{best, best, 0};
  std::vector<SubTriangle> batch;
  std::vector<Vec3> points;
  std::vector<Vec3> closest;
  std::vector<double> distances;
  while (!heap.empty() && out.queries < budget) {
    batch.clear();
    while (!heap.empty() && batch.size() < kBatch && heap.front().first > (1.0 + tolerance) * best) {
      std::pop_heap(heap.begin(), heap.end());
      const SubTriangle& t = pool[heap.back().second];
      free_slots.push_back(heap.back().second);
      heap.pop_back();
      // At the depth limit a triangle is kept as is: its bound then stays in the reported upper bound.
      if (t.depth < kMaxDepth)
        batch.push_back(t);
      else
        out.upper_bound = std::max(out.upper_bound, upper_bound(t));
    }
    if (batch.empty()) break;
    points.resize(3 * batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const auto& p = batch[i].p;
      points[3 * i] = 0.5 * (p[0] + p[1]);
      points[3 * i + 1] = 0.5 * (p[1] + p[2]);
      points[3 * i + 2] = 0.5 * (p[2] + p[0]);
    }
    distances.resize(points.size());
    closest.resize(points.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 64), [&](const auto& range) {
      for (std::size_t i = range.begin(); i != range.end(); ++i) {
        const SurfaceProjector::Hit hit = to.closest(points[i]);
        closest[i] = hit.point;
        distances[i] = std::sqrt(hit.squared_distance);
      }
    });
    out.queries += points.size();
    for (double d : distances) best = std::max(best, d);
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const SubTriangle& t = batch[i];
      const Vec3* m = &points[3 * i];
      const Vec3* c = &closest[3 * i];
      const double* dm = &distances[3 * i];
      const int depth = t.depth + 1;
      push({{t.p[0], m[0], m[2]}, {t.q[0], c[0], c[2]}, {t.d[0], dm[0], dm[2]}, depth});
      push({{m[0], t.p[1], m[1]}, {c[0], t.q[1], c[1]}, {dm[0], t.d[1], dm[1]}, depth});
      push({{m[2], m[1], t.p[2]}, {c[2], c[1], t.q[2]}, {dm[2], dm[1], t.d[2]}, depth});
      push({{m[0], m[1], m[2]}, {c[0], c[1], c[2]}, {dm[0], dm[1], dm[2]}, depth});
    }
  }
  out.max = best;
  out.upper_bound =
      std::max({out.upper_bound, best * (1.0 + tolerance), heap.empty() ? 0.0 : heap.front().first});
  return out;
}

}  // namespace

OneSidedDistance one_sided_distance(const Mesh& from, const SurfaceProjector& to, std::size_t samples,
                                    std::uint64_t seed, double max_tolerance,
                                    std::vector<double>* vertex_distances) {
  const SurfaceSampler sampler(from, samples, seed);
  const std::size_t nf = from.num_faces();

  std::vector<char> on_surface(from.num_vertices(), 0);
  for (const Tri& t : from.faces)
    for (std::uint32_t v : t) on_surface[v] = 1;
  std::vector<double> local;
  std::vector<double>& vd = vertex_distances ? *vertex_distances : local;
  vd.assign(from.num_vertices(), 0.0);
  std::vector<Vec3> vq = from.positions;  // closest points; a vertex off the surface keeps its own
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vd.size(), 1024), [&](const auto& range) {
    for (std::size_t v = range.begin(); v != range.end(); ++v)
      if (on_surface[v]) {
        const SurfaceProjector::Hit hit = to.closest(from.positions[v]);
        vq[v] = hit.point;
        vd[v] = std::sqrt(hit.squared_distance);
      }
  });

  // Per-face partial results, summed serially afterwards so the total does not depend on how TBB
  // split the work. Each face's entries are its area times its sample means (see SurfaceSampler).
  std::vector<double> face_sum(nf, 0.0), face_sum_sq(nf, 0.0), face_max(nf, 0.0);
  auto measure_face = [&](std::size_t f, std::size_t n) {
    double sum = 0.0, sum_sq = 0.0, max = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double d2 = to.closest(sampler.sample(f, k)).squared_distance;
      const double d = std::sqrt(d2);
      sum += d;
      sum_sq += d2;
      max = std::max(max, d);
    }
    const double weight = n > 0 ? sampler.area(f) / static_cast<double>(n) : 0.0;
    face_sum[f] = weight * sum;
    face_sum_sq[f] = weight * sum_sq;
    face_max[f] = max;
  };
  // Neyman-style allocation: where a few faces carry most of the squared distance (a heavy tail, e.g.
  // bunny against its qem_50 level, whose MRMS moved by 1% between seeds at 456k samples) those
  // faces get kBoost times their samples. Heaviness is judged from the corners' distances, known
  // before any sample is drawn: choosing faces from their own samples and re-measuring only those
  // would bias the estimate low (the faces left alone are those whose samples happened to be low).
  // Faces above kHeavy times the mean of A_f·(max corner distance)² qualify, the threshold doubling
  // until the extra samples stay within half the base count.
  constexpr double kHeavy = 8.0;
  constexpr std::size_t kBoost = 8;
  std::vector<double> proxy(nf, 0.0);
  double proxy_sum = 0.0;
  for (std::size_t f = 0; f < nf; ++f) {
    const Tri& t = from.faces[f];
    const double d = std::max({vd[t[0]], vd[t[1]], vd[t[2]]});
    proxy[f] = sampler.area(f) * d * d;
    proxy_sum += proxy[f];
  }
  std::vector<char> boosted(nf, 0);
  if (proxy_sum > 0.0) {
    double threshold = kHeavy * proxy_sum / static_cast<double>(nf);
    for (int round = 0; round < 64; ++round, threshold *= 2.0) {
      std::size_t extra = 0;
      for (std::size_t f = 0; f < nf; ++f) {
        boosted[f] = proxy[f] > threshold;
        if (boosted[f]) extra += (kBoost - 1) * sampler.count(f);
      }
      if (extra <= sampler.total() / 2) break;
    }
  }
  auto face_count = [&](std::size_t f) { return (boosted[f] ? kBoost : 1) * sampler.count(f); };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nf, 256), [&](const auto& range) {
    for (std::size_t f = range.begin(); f != range.end(); ++f) measure_face(f, face_count(f));
  });

  OneSidedDistance out;
  for (std::size_t f = 0; f < nf; ++f) out.samples += face_count(f);
  double sum = 0.0, sum_sq = 0.0;
  for (std::size_t f = 0; f < nf; ++f) {
    sum += face_sum[f];
    sum_sq += face_sum_sq[f];
    out.max = std::max(out.max, face_max[f]);
  }
  for (double d : vd) out.max = std::max(out.max, d);

  out.max_upper_bound = std::numeric_limits<double>::infinity();
  if (max_tolerance > 0.0) {
    // 64 queries per face certified every shared pair measured (armadillo/qem_50 needed 48); the cap
    // keeps an uncertifiable pair (nearly constant distance) from costing more than 3× the sampling
    // in time, and the heap within about 250 bytes per query in memory; the floor lets a mesh of a
    // few large faces be refined as deep as it needs.
    const std::size_t budget = std::max(
        {out.samples / 2, std::min<std::size_t>(64 * from.num_faces(), 3 * out.samples), std::size_t{20000}});
    const Refined r = refine_max(from, vd, vq, to, out.max, max_tolerance, budget);
    out.max = r.max;
    out.max_upper_bound = r.upper_bound;
    out.refine_queries = r.queries;
  }

  // Every face with area has a sample, so the weights cover the whole surface.
  out.mean = sum / sampler.total_area();
  out.rms = std::sqrt(sum_sq / sampler.total_area());
  return out;
}

SurfaceDistanceResult surface_distance(const Mesh& reference, const Mesh& test,
                                       const SurfaceDistanceOptions& options) {
  const std::size_t ref_samples = options.samples ? options.samples : default_surface_samples(reference);
  const std::size_t test_samples = options.samples ? options.samples : default_surface_samples(test);
  SurfaceDistanceResult r;
  r.diagonal = reference.bbox().diagonal();
  {
    const SurfaceProjector onto_test(test);
    r.ref_to_test =
        one_sided_distance(reference, onto_test, ref_samples, options.seed, options.max_tolerance);
  }
  {
    const SurfaceProjector onto_ref(reference);
    // A different stream for the other surface, so two identical meshes are not sampled at the
    // same points (which would make their distance exactly 0 by construction rather than by measure).
    r.test_to_ref = one_sided_distance(test, onto_ref, test_samples, options.seed ^ 0x5bd1e995u,
                                       options.max_tolerance, options.want_test_map ? &r.test_map : nullptr);
  }
  r.hausdorff = std::max(r.ref_to_test.max, r.test_to_ref.max);
  r.mrms = std::max(r.ref_to_test.rms, r.test_to_ref.rms);
  return r;
}

}  // namespace jt::metric
