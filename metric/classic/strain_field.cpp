#include "metric/classic/strain_field.h"

#include <tbb/parallel_for.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace jt::metric {
namespace {

// The reference triangle's edges b − a and c − a in an orthonormal frame of its plane (first axis
// along b − a), as the columns of an upper-triangular 2×2 matrix. Returns false when degenerate.
bool planar_edges(const Vec3& a, const Vec3& b, const Vec3& c, Eigen::Matrix2d& p) {
  const Vec3 u = b - a, v = c - a;
  const double lu = u.norm();
  const double twice_area = u.cross(v).norm();
  if (!(lu > 0.0) || !(twice_area > 0.0)) return false;
  p << lu, u.dot(v) / lu, 0.0, twice_area / lu;
  return true;
}

}  // namespace

StrainFieldResult strain_field(const Mesh& reference, const Mesh& test, const StrainFieldOptions& options) {
  if (reference.num_vertices() != test.num_vertices() || reference.faces != test.faces)
    throw std::invalid_argument("strain field needs two meshes with the same connectivity");
  const double nu = options.poisson_ratio;
  if (!(nu >= 0.0 && nu < 0.5))
    throw std::invalid_argument("strain field: Poisson ratio must be in [0, 0.5)");
  const double k = options.young_modulus / (2.0 * (1.0 - nu * nu));

  const std::size_t nf = reference.num_faces();
  std::vector<double> energy(nf, 0.0), area(nf, 0.0), density(nf, 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nf, 4096), [&](const auto& range) {
    for (std::size_t f = range.begin(); f != range.end(); ++f) {
      const Tri& t = reference.faces[f];
      Eigen::Matrix2d p;
      if (!planar_edges(reference.positions[t[0]], reference.positions[t[1]], reference.positions[t[2]], p))
        continue;
      const Vec3 e1 = test.positions[t[1]] - test.positions[t[0]];
      const Vec3 e2 = test.positions[t[2]] - test.positions[t[0]];
      Eigen::Matrix2d gram;
      gram << e1.dot(e1), e1.dot(e2), e1.dot(e2), e2.dot(e2);
      const Eigen::Matrix2d p_inv = p.inverse();
      const Eigen::Matrix2d strain = 0.5 * (p_inv.transpose() * gram * p_inv - Eigen::Matrix2d::Identity());
      const double trace = strain.trace();
      const double w = k * ((1.0 - nu) * (strain * strain).trace() + nu * trace * trace);
      area[f] = 0.5 * p(0, 0) * p(1, 1);
      density[f] = w;
      energy[f] = w * area[f];
    }
  });

  StrainFieldResult r;
  for (std::size_t f = 0; f < nf; ++f) {
    r.total_energy += energy[f];
    r.reference_area += area[f];
    r.max_density = std::max(r.max_density, density[f]);
  }
  if (!(r.reference_area > 0.0)) throw std::invalid_argument("strain field: the reference has zero area");
  r.value = r.total_energy / r.reference_area;
  if (options.want_face_energy) r.face_energy = std::move(energy);
  return r;
}

}  // namespace jt::metric
