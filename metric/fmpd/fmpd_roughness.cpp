#include "metric/fmpd/fmpd_roughness.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <Eigen/Geometry>
#include <cmath>

#include "metric/fmpd/fmpd_scratch.h"
#include "metric/geometry/corner_geometry.h"
#include "metric/geometry/cotan_laplacian.h"
#include "metric/geometry/gaussian_curvature.h"

namespace jt::metric {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The lumped mass: a third of the area of every face around v.
double vertex_mass(const Mesh& mesh, const VertexCorners& vc, std::size_t v) {
  const Vec3& pv = mesh.positions[v];
  double twice_area = 0.0;
  for (std::uint32_t k = vc.begin(v); k < vc.end(v); ++k) {
    const std::uint32_t c = vc.corners[k];
    twice_area +=
        (mesh.positions[next_vertex(mesh, c)] - pv).cross(mesh.positions[prev_vertex(mesh, c)] - pv).norm();
  }
  return twice_area / 6.0;
}

template <typename Body>
void for_each_vertex(std::size_t n, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v) body(v);
                    });
}

}  // namespace

void compute_roughness(const Mesh& mesh, RoughnessField& out, FmpdScratch& scratch) {
  const std::size_t nv = mesh.positions.size();
  VertexCorners& vc = scratch.corners;
  FmpdVector<double>& cosines = scratch.cosines;
  check_face_indices(mesh);
  // The incidence build is serial; the cosine pass fills the other core meanwhile.
  tbb::parallel_invoke([&] { build_checked_vertex_corners(mesh, vc); },
                       [&] { fmpd_corner_cosines(mesh, cosines); });
  FmpdVector<double>& abs_k = scratch.abs_curvature;
  abs_k.resize(nv);
  out.mass.resize(nv);
  out.roughness.resize(nv);

  for_each_vertex(nv, [&](std::size_t v) {
    if (vc.begin(v) == vc.end(v)) {
      abs_k[v] = out.mass[v] = 0.0;
      return;
    }
    const double full_turn = is_directed_boundary(mesh, vc, v) ? kPi : 2.0 * kPi;
    abs_k[v] = std::abs(full_turn - vertex_angle_sum(vc, cosines.data(), v));
    out.mass[v] = vertex_mass(mesh, vc, v);
  });
  FmpdVector<double>& weights = cosines;  // the cosines are not needed any more
  fmpd_cosines_to_weights(weights);
  for_each_vertex(nv, [&](std::size_t v) {
    out.roughness[v] = std::abs(normalized_laplacian_at(mesh, vc, weights.data(), abs_k.data(), v));
  });

  // Serial sums: the score stays bit-identical from run to run, whatever the thread count.
  double weighted = 0.0, area = 0.0;
  for (std::size_t v = 0; v < nv; ++v) {
    weighted += out.roughness[v] * out.mass[v];
    area += out.mass[v];
  }
  out.area = area;
  out.mean_roughness = area > 0.0 ? weighted / area : 0.0;
}

RoughnessField compute_roughness(const Mesh& mesh) {
  RoughnessField field;
  FmpdScratchLease scratch;
  compute_roughness(mesh, field, *scratch);
  return field;
}

}  // namespace jt::metric
