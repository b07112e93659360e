#include "metric/fmpd/fmpd.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

#include "metric/fmpd/fmpd_masking.h"
#include "metric/fmpd/fmpd_scratch.h"

namespace jt::metric {

namespace {
constexpr double kFmpdScale = 8.0;
}

// What maps need: the geometry to interpolate in and the tree to project with, the latter built on
// the first map request unless the caller handed one over.
struct FmpdReference::Lazy {
  std::once_flag once;
  bool maps = false;
  bool own_geometry = false;  // false when a projector was supplied: its copy serves
  Mesh geometry;
  std::shared_ptr<const SurfaceProjector> projector;
};

FmpdReference::FmpdReference(const Mesh& reference, FmpdMapSupport maps)
    : field_(compute_roughness(reference)), lazy_(std::make_unique<Lazy>()) {
  powered_roughness(FmpdMasking{}, field_.roughness, powered_);
  if (maps == FmpdMapSupport::Keep) {
    lazy_->maps = lazy_->own_geometry = true;
    lazy_->geometry.positions = reference.positions;
    lazy_->geometry.faces = reference.faces;
  }
}

FmpdReference::FmpdReference(const Mesh& reference, std::shared_ptr<const SurfaceProjector> projector)
    : FmpdReference(reference, FmpdMapSupport::None) {
  if (!projector || projector->mesh().positions.size() != reference.positions.size() ||
      projector->mesh().faces.size() != reference.faces.size())
    throw std::invalid_argument("FmpdReference: the projector was not built over this reference mesh");
  lazy_->maps = true;
  lazy_->projector = std::move(projector);
}

FmpdReference::~FmpdReference() = default;
FmpdReference::FmpdReference(FmpdReference&&) noexcept = default;
FmpdReference& FmpdReference::operator=(FmpdReference&&) noexcept = default;

bool FmpdReference::supports_maps() const { return lazy_->maps; }

const Mesh& FmpdReference::geometry() const {
  if (!lazy_->maps) throw std::logic_error("FmpdReference was built without map support");
  // A supplied projector is set in the constructor and never changes, so this needs no lock.
  return lazy_->own_geometry ? lazy_->geometry : lazy_->projector->mesh();
}

const SurfaceProjector& FmpdReference::projector() const {
  if (!lazy_->maps) throw std::logic_error("FmpdReference was built without map support");
  std::call_once(lazy_->once, [this] {
    if (!lazy_->projector) lazy_->projector = std::make_shared<SurfaceProjector>(lazy_->geometry);
  });
  return *lazy_->projector;
}

namespace {

struct Scored {
  FmpdResult result;
  FmpdMasking masking;
  const FmpdVector<double>* powered_ref = nullptr;
  const FmpdVector<double>* powered_test = nullptr;
};

// Scores the reference field `r` against `test`; `cached` is r's powered roughness at the usual
// upper clamp, or null. The test's powered roughness is left in the scratch for the map.
Scored score(const RoughnessField& r, const FmpdVector<double>* cached, const Mesh& test,
             FmpdScratch& scratch) {
  compute_roughness(test, scratch.test, scratch);
  RoughnessField& t = scratch.test;
  Scored s;
  s.masking = FmpdMasking::for_pair(r.mean_roughness, t.mean_roughness);
  if (cached && s.masking.upper == FmpdMasking::kMinUpper) {
    s.powered_ref = cached;
  } else {
    powered_roughness(s.masking, r.roughness, scratch.powered_ref);
    s.powered_ref = &scratch.powered_ref;
  }
  powered_roughness(s.masking, t.roughness, t.roughness);
  s.powered_test = &t.roughness;
  s.result.global_roughness_ref = global_roughness(s.masking, *s.powered_ref, r.mass, r.area);
  s.result.global_roughness_test = global_roughness(s.masking, t.roughness, t.mass, t.area);
  s.result.value =
      std::min(1.0, kFmpdScale * std::abs(s.result.global_roughness_ref - s.result.global_roughness_test));
  return s;
}

Scored score(const FmpdReference& ref, const Mesh& test, FmpdScratch& scratch) {
  return score(ref.roughness(), &ref.powered_at_min_upper(), test, scratch);
}

// |R'_test(v) − R'_ref(hit)|, the reference's R' interpolated inside the hit face.
template <typename HitOf>
std::vector<double> local_map(const FmpdReference& ref, const Scored& s, HitOf hit_of) {
  const Mesh& target = ref.geometry();
  const FmpdVector<double>& pref = *s.powered_ref;
  const FmpdVector<double>& ptest = *s.powered_test;
  std::vector<double> map(ptest.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, map.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v) {
                        const SurfaceProjector::Hit h = hit_of(v);
                        const Tri& t = target.faces[h.face];
                        const auto w = barycentric_weights(target, h.face, h.point);
                        double at_ref = 0.0;
                        for (int i = 0; i < 3; ++i) at_ref += w[i] * s.masking.turned(pref[t[i]]);
                        map[v] = std::abs(s.masking.turned(ptest[v]) - at_ref);
                      }
                    });
  return map;
}

}  // namespace

FmpdResult fmpd(const FmpdReference& ref, const Mesh& test, bool want_map) {
  const SurfaceProjector* projector = want_map ? &ref.projector() : nullptr;  // throws before any work
  FmpdScratchLease scratch;
  Scored s = score(ref, test, *scratch);
  if (projector)
    s.result.test_map =
        local_map(ref, s, [&](std::size_t v) { return projector->closest(test.positions[v]); });
  return std::move(s.result);
}

FmpdResult fmpd(const Mesh& ref, const Mesh& test, bool want_map) {
  if (want_map) return fmpd(FmpdReference(ref), test, true);
  // Scored once, so nothing is cached: the reference's field shares the test's scratch tables.
  FmpdScratchLease scratch;
  RoughnessField r;
  compute_roughness(ref, r, *scratch);
  return std::move(score(r, nullptr, test, *scratch).result);
}

FmpdResult fmpd(const FmpdReference& ref, const Mesh& test, const std::vector<SurfaceProjector::Hit>& hits) {
  if (hits.size() != test.positions.size())
    throw std::invalid_argument("fmpd: " + std::to_string(hits.size()) + " projections for " +
                                std::to_string(test.positions.size()) + " test vertices");
  const std::size_t faces = ref.geometry().faces.size();
  for (const SurfaceProjector::Hit& h : hits)
    if (h.face >= faces)
      throw std::invalid_argument("fmpd: a projection names face " + std::to_string(h.face) + " of a " +
                                  std::to_string(faces) + "-face reference");
  FmpdScratchLease scratch;
  Scored s = score(ref, test, *scratch);
  s.result.test_map = local_map(ref, s, [&](std::size_t v) { return hits[v]; });
  return std::move(s.result);
}

}  // namespace jt::metric
