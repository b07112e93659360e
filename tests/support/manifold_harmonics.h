// Manifold harmonics (Vallet & Levy 2008): eigenfunctions of the cotangent Laplace-Beltrami operator,
// the mesh's analogue of a Fourier basis. Only one end of the spectrum is computed (the k lowest or
// the k highest frequencies), by Lanczos on a shift-inverted operator, so meshes of tens of
// thousands of vertices need seconds rather than the hours of a dense eigendecomposition.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "core/mesh.h"

namespace jt {

enum class SpectrumEnd { Lowest, Highest };

// Cotangent: the Laplace-Beltrami operator with lumped areas (manifold harmonics proper).
// Uniform: the combinatorial graph Laplacian D - A with unit mass per vertex (Karni & Gotsman's
// spectral basis), which ignores the triangles' shapes and sizes.
enum class LaplacianWeights { Cotangent, Uniform };

struct ManifoldHarmonics {
  // Eigenvalues of Q phi = lambda M phi (Q the cotangent stiffness matrix, M the lumped
  // barycentric mass), ascending.
  Eigen::VectorXd eigenvalues;
  // One column per eigenvalue, one row per vertex: the eigenvectors y = M^1/2 phi of the symmetric
  // form B = M^-1/2 Q M^-1/2 (same eigenvalues), orthogonal over the vertices and scaled to a vertex
  // RMS of 1, so a unit coefficient moves the vertices by 1 in the RMS sense whatever the mesh's size.
  // The M-orthonormal phi would be the textbook choice, but at the top of the spectrum phi piles up
  // on the smallest triangles and no longer has a size-independent RMS (see frequency_deformation.h).
  Eigen::MatrixXd basis;
  // Largest residual |B y - lambda y| / |y| over the pairs (B = M^-1/2 Q M^-1/2, y = M^1/2 phi),
  // relative to the largest |lambda| computed, for the caller to judge convergence.
  double max_residual = 0.0;
};

// The `count` eigenpairs at `end` of the spectrum. Throws std::invalid_argument when the mesh has
// fewer vertices than `count` or no faces, std::runtime_error when the factorisation or the
// iteration fails (message names the reason).
ManifoldHarmonics manifold_harmonics(const Mesh& mesh, std::size_t count, SpectrumEnd end,
                                     LaplacianWeights weights = LaplacianWeights::Cotangent);

}  // namespace jt
