#include "support/frequency_deformation.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace jt {

Mesh add_spectral_noise(const Mesh& mesh, const ManifoldHarmonics& band, double strength_percent,
                        unsigned seed) {
  if (!(strength_percent > 0) || !std::isfinite(strength_percent))
    throw std::invalid_argument("spectral noise: strength must be a positive number of percent");
  const auto n = static_cast<Eigen::Index>(mesh.num_vertices());
  if (band.basis.rows() != n || band.basis.cols() == 0)
    throw std::invalid_argument("spectral noise: the basis does not belong to this mesh");
  const double s = strength_percent / 100.0 * mesh.bbox().diagonal();
  std::mt19937 rng(seed);
  std::bernoulli_distribution coin(0.5);
  // One +-s coefficient per (eigenvector, coordinate): the displacement field is basis * c.
  Eigen::MatrixXd coefficients(band.basis.cols(), 3);
  for (Eigen::Index k = 0; k < coefficients.rows(); ++k)
    for (int axis = 0; axis < 3; ++axis) coefficients(k, axis) = coin(rng) ? s : -s;
  const Eigen::MatrixXd displacement = band.basis * coefficients;
  Mesh out = mesh;
  for (Eigen::Index v = 0; v < n; ++v) out.positions[v] += displacement.row(v).transpose();
  // Stored normals would describe the old shape.
  out.normals.clear();
  out.normal_faces.clear();
  return out;
}

SpectralNoise add_spectral_noise(const Mesh& mesh, const SpectralNoiseOptions& options) {
  if (options.coefficients == 0) throw std::invalid_argument("spectral noise: the band is empty");
  const ManifoldHarmonics band =
      manifold_harmonics(mesh, options.coefficients, options.band, options.weights);
  SpectralNoise result;
  result.mesh = add_spectral_noise(mesh, band, options.strength_percent, options.seed);
  result.max_residual = band.max_residual;
  result.lowest_eigenvalue = band.eigenvalues(0);
  result.highest_eigenvalue = band.eigenvalues(band.eigenvalues.size() - 1);
  return result;
}

}  // namespace jt
