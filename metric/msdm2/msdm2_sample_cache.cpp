#include "metric/msdm2/msdm2_sample_cache.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace jt::metric {

namespace {
struct BuildScratch {
  WalkScratch walk;
  NeighbourhoodSources sources;
  SampleScratch samples;
};
}  // namespace

std::unique_ptr<const Msdm2SampleCache> Msdm2SampleCache::build(
    const MeshGraph& graph, const std::vector<Vec3>& positions,
    const std::vector<const std::vector<double>*>& fields, const double* h, int scales,
    std::size_t max_bytes) {
  if (max_bytes == 0) return nullptr;
  const std::size_t n = positions.size();
  const int k = scales;
  // Only the A side is evaluated here; the B half of `points` and `curvature` is never read.
  std::vector<PointPair> points(n);
  std::vector<CurvaturePair> curvature(n * k);
  for (std::size_t v = 0; v < n; ++v) {
    points[v] = {positions[v], positions[v]};
    for (int i = 0; i < k; ++i) curvature[v * k + i] = {(*fields[i])[v], 0.0};
  }

  // Estimate the size from ~256 evenly spread vertices before committing the memory.
  const std::size_t stride = std::max<std::size_t>(1, n / 256);
  BuildScratch probe;
  std::size_t probed = 0, probed_samples = 0;
  for (std::size_t v = 0; v < n; v += stride, ++probed) {
    collect_neighbourhood_sources(graph, positions.data(), n, static_cast<std::uint32_t>(v), h, k, probe.walk,
                                  probe.sources);
    for (int i = 0; i < k; ++i) probed_samples += probe.sources.samples[i].size();
  }
  const double per_vertex = probed ? double(probed_samples) / double(probed) : 0.0;
  const double estimate = per_vertex * double(n) * sizeof(Sample) + double(n * k) * sizeof(Slot);
  if (estimate > double(max_bytes)) return nullptr;

  std::unique_ptr<Msdm2SampleCache> cache(new Msdm2SampleCache());
  cache->scales_ = k;
  for (int i = 0; i < k; ++i) cache->radii_.emplace_back(h[i]);
  cache->slots_.resize(n * k);
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  cache->chunks_.resize(chunks);
  tbb::enumerable_thread_specific<BuildScratch> scratches;
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    BuildScratch& s = scratches.local();
    std::vector<Sample>& out = cache->chunks_[c];
    out.reserve(static_cast<std::size_t>(per_vertex * 1.1 * kChunk));  // mostly no regrowth
    for (std::size_t v = c * kChunk; v < std::min(n, (c + 1) * kChunk); ++v) {
      collect_neighbourhood_sources(graph, positions.data(), n, static_cast<std::uint32_t>(v), h, k, s.walk,
                                    s.sources);
      for (int i = 0; i < k; ++i) {
        const auto& src = s.sources.samples[i];
        const SampleField field{points.data(), curvature.data(), k, i};
        const ASideMoments moments =
            a_side_moments(src.data(), src.size(), s.sources.first_on_sphere[i],
                           static_cast<std::uint32_t>(v), cache->radii_[i], field, s.samples);
        cache->slots_[v * k + i] = {moments, static_cast<std::uint32_t>(out.size()),
                                    static_cast<std::uint32_t>(src.size())};
        out.insert(out.end(), src.begin(), src.end());
      }
    }
  });
  for (const auto& chunk : cache->chunks_) cache->num_samples_ += chunk.size();
  return cache;
}

std::size_t Msdm2SampleCache::bytes() const {
  return num_samples_ * sizeof(Sample) + slots_.size() * sizeof(Slot);
}

double Msdm2SampleCache::local_distortion(std::uint32_t v, int i, const PointPair* points,
                                          const CurvaturePair* curvature, SampleScratch& scratch) const {
  const Slot& slot = slots_[std::size_t(v) * scales_ + i];
  const Sample* begin = chunks_[v / kChunk].data() + slot.begin;
  return metric::local_distortion(begin, slot.count, v, slot.a, radii_[i], {points, curvature, scales_, i},
                                  scratch);
}

}  // namespace jt::metric
