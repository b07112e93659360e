// Eigenvalues of a symmetric 3×3 matrix in closed form, for the millions of small curvature tensors
// MSDM2 and its relatives decompose. Eigen's iterative SelfAdjointEigenSolver spent about 300 ns on
// each (three quarters of MSDM2's curvature time); this takes a fraction of that.
#pragma once

#include <Eigen/Core>

namespace jt::metric {

// The eigenvalues of the symmetric matrix m (only its upper triangle is read), ascending. Computed
// with the trigonometric solution of the characteristic cubic, then one Newton step per root on
// det(m - λI): an isolated root ends within a few ε·‖m‖ of the exact value, as the iterative
// solvers do; a pair of (nearly) equal roots is within about √ε·‖m‖, where the cubic is flat. Not
// finite when m is not.
Eigen::Vector3d symmetric_eigenvalues_3x3(const Eigen::Matrix3d& m);

}  // namespace jt::metric
