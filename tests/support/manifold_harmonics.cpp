#include "support/manifold_harmonics.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace jt {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Operator = std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>;

// Below this many vertices a dense eigendecomposition is cheap and exact.
constexpr Eigen::Index kDenseLimit = 900;

struct Discretisation {
  SparseMatrix stiffness;  // Q: positive semi-definite, rows sum to zero
  Eigen::VectorXd mass;    // lumped barycentric areas
};

Discretisation discretise(const Mesh& mesh, LaplacianWeights weights) {
  const auto n = static_cast<Eigen::Index>(mesh.num_vertices());
  Discretisation d;
  d.mass = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(mesh.num_faces() * 12);
  const double diagonal = mesh.bbox().diagonal();
  // A face this thin has no usable cotangents; it adds nothing to the surface either.
  const double min_double_area = 1e-14 * diagonal * diagonal;
  for (const Tri& f : mesh.faces) {
    const Vec3& a = mesh.positions[f[0]];
    const Vec3& b = mesh.positions[f[1]];
    const Vec3& c = mesh.positions[f[2]];
    const double double_area = (b - a).cross(c - a).norm();
    // The graph Laplacian needs only the edges, whatever the face's shape.
    const bool usable = double_area > min_double_area;
    if (!usable && weights == LaplacianWeights::Cotangent) continue;
    for (int corner = 0; corner < 3; ++corner) {
      const std::uint32_t i = f[corner], j = f[(corner + 1) % 3], k = f[(corner + 2) % 3];
      const Vec3 u = mesh.positions[j] - mesh.positions[i];
      const Vec3 v = mesh.positions[k] - mesh.positions[i];
      // Half the cotangent of the angle at i weighs the opposite edge jk (uniform weights replace it).
      const double w = usable ? 0.5 * u.dot(v) / double_area : 1.0;
      triplets.emplace_back(j, k, -w);
      triplets.emplace_back(k, j, -w);
      triplets.emplace_back(j, j, w);
      triplets.emplace_back(k, k, w);
      if (usable) d.mass(i) += double_area / 6.0;
    }
  }
  d.stiffness.resize(n, n);
  d.stiffness.setFromTriplets(triplets.begin(), triplets.end());
  if (weights == LaplacianWeights::Uniform) {
    // Same sparsity, every edge weighted 1 (boundary edges, seen from one face, included).
    for (Eigen::Index col = 0; col < n; ++col) {
      double degree = 0;
      for (SparseMatrix::InnerIterator it(d.stiffness, col); it; ++it)
        if (it.row() != col) {
          it.valueRef() = -1.0;
          degree += 1.0;
        }
      d.stiffness.coeffRef(col, col) = degree;
    }
    d.mass.setOnes();
    return d;
  }
  if (!(d.mass.sum() > 0))
    throw std::invalid_argument("manifold harmonics: the mesh has no non-degenerate face");
  // A vertex on degenerate faces only gets a tiny mass rather than a division by zero; its row of Q
  // is empty, so it only adds a harmless zero mode.
  const double floor = 1e-9 * d.mass.mean();
  for (Eigen::Index i = 0; i < n; ++i) d.mass(i) = std::max(d.mass(i), floor);
  return d;
}

struct Ritz {
  Eigen::VectorXd values;   // descending
  Eigen::MatrixXd vectors;  // unit columns
};

// Lanczos with full reorthogonalisation for the `k` largest eigenvalues of a symmetric positive
// operator. Shift-inversion makes the wanted ones the largest and well separated, so a Krylov space
// a few times k wide is enough; convergence is checked on the Ritz residual estimates.
Ritz lanczos_largest(const Operator& op, Eigen::Index n, Eigen::Index k, Eigen::Index max_steps) {
  max_steps = std::min(max_steps, n);
  Eigen::MatrixXd basis(n, max_steps + 1);
  std::vector<double> alpha, beta;
  std::mt19937 rng(12345);
  std::normal_distribution<double> normal;
  auto random_unit_orthogonal = [&](Eigen::Index filled) {
    Eigen::VectorXd v(n);
    for (Eigen::Index i = 0; i < n; ++i) v(i) = normal(rng);
    for (int pass = 0; pass < 2 && filled > 0; ++pass)
      v -= basis.leftCols(filled) * (basis.leftCols(filled).transpose() * v);
    return Eigen::VectorXd(v / v.norm());
  };
  basis.col(0) = random_unit_orthogonal(0);
  Eigen::VectorXd w(n);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> tri;
  for (Eigen::Index j = 0; j < max_steps; ++j) {
    op(basis.col(j), w);
    alpha.push_back(basis.col(j).dot(w));
    // Twice is enough (Kahan's "twice is enough") to keep the basis orthogonal to working precision.
    for (int pass = 0; pass < 2; ++pass) w -= basis.leftCols(j + 1) * (basis.leftCols(j + 1).transpose() * w);
    const double b = w.norm();
    beta.push_back(b);
    const Eigen::Index m = j + 1;
    const bool breakdown = !(b > 1e-12 * std::abs(alpha.front()) + 1e-300);
    const bool check = m >= k + 20 && (m % 20 == 0 || m == max_steps || breakdown);
    if (check || m == max_steps) {
      Eigen::VectorXd diag = Eigen::Map<Eigen::VectorXd>(alpha.data(), m);
      Eigen::VectorXd sub = Eigen::Map<Eigen::VectorXd>(beta.data(), m - 1);
      tri.computeFromTridiagonal(diag, sub, Eigen::ComputeEigenvectors);
      const Eigen::VectorXd& theta = tri.eigenvalues();  // ascending
      double worst = 0;
      for (Eigen::Index i = 0; i < std::min(k, m); ++i) {
        const Eigen::Index col = m - 1 - i;
        worst = std::max(worst, std::abs(b * tri.eigenvectors()(m - 1, col)) / std::abs(theta(col)));
      }
      if ((m >= k && worst < 1e-9) || m == max_steps) {
        const Eigen::Index got = std::min(k, m);
        Ritz r;
        r.values.resize(got);
        r.vectors.resize(n, got);
        for (Eigen::Index i = 0; i < got; ++i) {
          const Eigen::Index col = m - 1 - i;
          r.values(i) = theta(col);
          r.vectors.col(i) = basis.leftCols(m) * tri.eigenvectors().col(col);
        }
        return r;
      }
    }
    // An invariant subspace: continue from a fresh direction, the tridiagonal matrix decouples.
    basis.col(j + 1) = breakdown ? random_unit_orthogonal(j + 1) : Eigen::VectorXd(w / b);
    if (breakdown) beta.back() = 0.0;
  }
  throw std::logic_error("lanczos: unreachable");
}

}  // namespace

ManifoldHarmonics manifold_harmonics(const Mesh& mesh, std::size_t count, SpectrumEnd end,
                                     LaplacianWeights weights) {
  const auto n = static_cast<Eigen::Index>(mesh.num_vertices());
  const auto k = static_cast<Eigen::Index>(count);
  if (mesh.num_faces() == 0) throw std::invalid_argument("manifold harmonics: the mesh has no faces");
  if (k < 1 || k > n)
    throw std::invalid_argument("manifold harmonics: " + std::to_string(count) +
                                " eigenpairs asked of a mesh of " + std::to_string(n) + " vertices");
  const Discretisation d = discretise(mesh, weights);
  const Eigen::VectorXd inv_sqrt_mass = d.mass.cwiseSqrt().cwiseInverse();
  // The symmetric standard form B = M^-1/2 Q M^-1/2 shares the eigenvalues; y = M^1/2 phi.
  const SparseMatrix b = inv_sqrt_mass.asDiagonal() * d.stiffness * inv_sqrt_mass.asDiagonal();

  Eigen::VectorXd lambda(k);
  Eigen::MatrixXd y(n, k);
  if (n <= kDenseLimit) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dense(Eigen::MatrixXd(b), Eigen::ComputeEigenvectors);
    if (dense.info() != Eigen::Success)
      throw std::runtime_error("manifold harmonics: dense eigensolver failed");
    const Eigen::Index first = end == SpectrumEnd::Lowest ? 0 : n - k;
    lambda = dense.eigenvalues().segment(first, k);
    y = dense.eigenvectors().middleCols(first, k);
  } else {
    // Shift sigma outside the spectrum on the wanted side, so sign * (Q - sigma M) is positive
    // definite and (B - sigma I)^-1 has the wanted eigenvalues as its largest in magnitude.
    double sigma = 0, sign = 1;
    if (end == SpectrumEnd::Lowest) {
      sigma = -1e-8 * b.diagonal().mean();
    } else {
      const Operator plain = [&b](const Eigen::VectorXd& x, Eigen::VectorXd& out) { out = b * x; };
      const Ritz top = lanczos_largest(plain, n, 1, 60);
      sigma = 1.05 * top.values(0);
      sign = -1;
    }
    Eigen::SimplicialLLT<SparseMatrix> factor;
    for (int attempt = 0;; ++attempt) {
      const SparseMatrix shifted = sign * (d.stiffness - sigma * SparseMatrix(d.mass.asDiagonal()));
      factor.compute(shifted);
      if (factor.info() == Eigen::Success) break;
      // The estimate of the top eigenvalue was short of it; move the shift further out.
      if (end == SpectrumEnd::Lowest || attempt == 5)
        throw std::runtime_error("manifold harmonics: the shifted Laplacian could not be factorised");
      sigma *= 1.25;
    }
    const Eigen::VectorXd sqrt_mass = d.mass.cwiseSqrt();
    const Operator inverted = [&](const Eigen::VectorXd& x, Eigen::VectorXd& out) {
      out = sqrt_mass.cwiseProduct(factor.solve(Eigen::VectorXd(sqrt_mass.cwiseProduct(x))));
    };
    // Where eigenvalues crowd at a band's edge (the top of an irregular mesh's spectrum) the last
    // pairs may stop short of full convergence; max_residual says how far.
    const Ritz r = lanczos_largest(inverted, n, k, 4 * k + 200);
    if (r.values.size() < k) throw std::runtime_error("manifold harmonics: too few eigenpairs found");
    // theta = sign / (lambda - sigma); listed from the end of the spectrum inwards.
    for (Eigen::Index i = 0; i < k; ++i) {
      const Eigen::Index at = end == SpectrumEnd::Lowest ? i : k - 1 - i;
      lambda(at) = sigma + sign / r.values(i);
      y.col(at) = r.vectors.col(i);
    }
  }

  ManifoldHarmonics h;
  h.eigenvalues = lambda;
  const double scale_lambda = std::max(lambda.cwiseAbs().maxCoeff(), 1e-300);
  for (Eigen::Index i = 0; i < k; ++i)
    h.max_residual = std::max(h.max_residual,
                              (b * y.col(i) - lambda(i) * y.col(i)).norm() / y.col(i).norm() / scale_lambda);
  // Unit columns of y are orthonormal over the vertices; sqrt(n) makes each one's vertex RMS 1.
  h.basis = std::sqrt(static_cast<double>(n)) * y;
  return h;
}

}  // namespace jt
