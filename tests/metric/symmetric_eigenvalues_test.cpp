// The closed-form 3×3 eigenvalues against Eigen's iterative solver, on random symmetric matrices and
// on the nearly degenerate spectra curvature tensors have (sphere-like pairs, cylinder-like zeros).
#include "metric/geometry/symmetric_eigenvalues.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <cmath>
#include <random>

namespace {

using jt::metric::symmetric_eigenvalues_3x3;

Eigen::Matrix3d with_spectrum(const Eigen::Vector3d& values, std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  const Eigen::Matrix3d random =
      Eigen::Matrix3d::NullaryExpr([&](Eigen::Index, Eigen::Index) { return g(rng); });
  const Eigen::Matrix3d q = Eigen::HouseholderQR<Eigen::Matrix3d>(random).householderQ();
  const Eigen::Matrix3d m = q * values.asDiagonal() * q.transpose();
  return (m + m.transpose()) / 2;
}

// Largest eigenvalue difference relative to the matrix's norm, over many matrices of one kind.
template <class Spectrum>
double worst_difference(Spectrum spectrum) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Matrix3d m = with_spectrum(spectrum(g, rng), rng);
    const Eigen::Vector3d expected =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m, Eigen::EigenvaluesOnly).eigenvalues();
    const Eigen::Vector3d ours = symmetric_eigenvalues_3x3(m);
    EXPECT_LE(ours[0], ours[1]);
    EXPECT_LE(ours[1], ours[2]);
    worst = std::max(worst, (ours - expected).cwiseAbs().maxCoeff() / m.norm());
  }
  return worst;
}

TEST(SymmetricEigenvalues, MatchTheIterativeSolverOnRandomSpectra) {
  EXPECT_LT(worst_difference([](auto& g, auto& rng) { return Eigen::Vector3d(g(rng), g(rng), g(rng)); }),
            1e-12);
}

TEST(SymmetricEigenvalues, IsolatedRootsStayAccurateBesideADoublePair) {
  // Sphere-like tensors: two equal curvatures and a zero normal eigenvalue. The pair is only good to
  // about √ε·‖m‖ (the cubic is flat there), which is far below MSDM2's needs.
  EXPECT_LT(worst_difference(
                [](auto& g, auto& rng) { return Eigen::Vector3d(1, 1 + 1e-9 * g(rng), 1e-6 * g(rng)); }),
            1e-7);
  // Cylinder-like: one curvature, the other and the normal eigenvalue both nearly zero.
  EXPECT_LT(
      worst_difference([](auto& g, auto& rng) { return Eigen::Vector3d(1, 1e-9 * g(rng), 1e-9 * g(rng)); }),
      1e-7);
}

TEST(SymmetricEigenvalues, ExactCases) {
  EXPECT_EQ(symmetric_eigenvalues_3x3(Eigen::Matrix3d::Identity() * 2.5), Eigen::Vector3d::Constant(2.5));
  EXPECT_EQ(symmetric_eigenvalues_3x3(Eigen::Matrix3d::Zero()), Eigen::Vector3d::Zero());
  Eigen::Matrix3d diagonal = Eigen::Vector3d(3, -1, 2).asDiagonal();
  const Eigen::Vector3d values = symmetric_eigenvalues_3x3(diagonal);
  EXPECT_NEAR(values[0], -1, 1e-15);
  EXPECT_NEAR(values[1], 2, 1e-15);
  EXPECT_NEAR(values[2], 3, 1e-15);
  Eigen::Matrix3d poisoned = diagonal;
  poisoned(0, 1) = poisoned(1, 0) = std::nan("");
  EXPECT_FALSE(symmetric_eigenvalues_3x3(poisoned).allFinite());
}

}  // namespace
