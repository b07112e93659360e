#include "support/manifold_harmonics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/primitives.h"
#include "support/frequency_deformation.h"
#include "support/test_support.h"

namespace {

// Laplace-Beltrami eigenvalues of the unit sphere are l(l+1), 2l+1 times each: 0, 2 (x3), 6 (x5),
// 12 (x7). The cotangent discretisation converges to them as the sphere is refined.
void expect_sphere_spectrum(const jt::ManifoldHarmonics& h, double tolerance) {
  ASSERT_EQ(h.eigenvalues.size(), 16);
  const double expected[16] = {0, 2, 2, 2, 6, 6, 6, 6, 6, 12, 12, 12, 12, 12, 12, 12};
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(h.eigenvalues(i), expected[i], tolerance * (1 + expected[i])) << i;
}

TEST(ManifoldHarmonics, DenseSphereSpectrum) {
  const jt::Mesh sphere = jt::make_icosphere(1.0, 3);  // 642 vertices: the dense path
  const jt::ManifoldHarmonics h = jt::manifold_harmonics(sphere, 16, jt::SpectrumEnd::Lowest);
  expect_sphere_spectrum(h, 0.02);
  EXPECT_LT(h.max_residual, 1e-8);
}

TEST(ManifoldHarmonics, LanczosSphereSpectrumMatchesDense) {
  const jt::Mesh sphere = jt::make_icosphere(1.0, 4);  // 2562 vertices: shift-invert Lanczos
  const jt::ManifoldHarmonics h = jt::manifold_harmonics(sphere, 16, jt::SpectrumEnd::Lowest);
  expect_sphere_spectrum(h, 0.01);
  EXPECT_LT(h.max_residual, 1e-6);
}

TEST(ManifoldHarmonics, BasisHasUnitRmsOverTheSurface) {
  // Noise breaks the icosphere's symmetry, whose repeated eigenvalues converge slowly at a band's edge.
  const jt::Mesh sphere = jt::test::with_uniform_noise(jt::make_icosphere(2.0, 4), 0.01, 3);
  const jt::ManifoldHarmonics h = jt::manifold_harmonics(sphere, 40, jt::SpectrumEnd::Highest);
  EXPECT_LT(h.max_residual, 1e-6);
  const double n = static_cast<double>(sphere.num_vertices());
  const Eigen::MatrixXd gram = h.basis.transpose() * h.basis / n;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(40, 40)).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(ManifoldHarmonics, HighBandLiesAboveLowBand) {
  const jt::Mesh torus = jt::make_torus(2.0, 0.7, 64, 24);
  const jt::ManifoldHarmonics low = jt::manifold_harmonics(torus, 30, jt::SpectrumEnd::Lowest);
  const jt::ManifoldHarmonics high = jt::manifold_harmonics(torus, 30, jt::SpectrumEnd::Highest);
  EXPECT_NEAR(low.eigenvalues(0), 0.0, 1e-6);
  for (int i = 1; i < 30; ++i) {
    EXPECT_GE(low.eigenvalues(i), low.eigenvalues(i - 1) - 1e-9);
    EXPECT_GE(high.eigenvalues(i), high.eigenvalues(i - 1) - 1e-9);
  }
  EXPECT_GT(high.eigenvalues(0), 10 * low.eigenvalues(29));
}

TEST(ManifoldHarmonics, UniformWeightsGiveTheGraphLaplacianOfATorus) {
  // Every vertex of this torus has six neighbours on a periodic grid; the graph Laplacian's spectrum
  // is 6 - 2 cos a - 2 cos b - 2 cos(a - b) over the grid frequencies, 0 to 9 (at a = -b = 2 pi / 3,
  // present because both grid sizes divide by 3).
  const jt::Mesh torus = jt::make_torus(2.0, 0.7, 48, 24);  // 1152 vertices: the Lanczos path
  const auto low = jt::manifold_harmonics(torus, 10, jt::SpectrumEnd::Lowest, jt::LaplacianWeights::Uniform);
  const auto high =
      jt::manifold_harmonics(torus, 10, jt::SpectrumEnd::Highest, jt::LaplacianWeights::Uniform);
  EXPECT_NEAR(low.eigenvalues(0), 0.0, 1e-9);
  EXPECT_NEAR(high.eigenvalues(9), 9.0, 1e-8);
  EXPECT_LE(high.eigenvalues(0), 9.0 + 1e-8);
  // The smallest non-zero frequency runs once around the 48 segments: 6 - 4 cos(2 pi / 48) - 2.
  EXPECT_NEAR(low.eigenvalues(1), 4.0 - 4.0 * std::cos(2.0 * M_PI / 48.0), 1e-8);
}

TEST(ManifoldHarmonics, RejectsImpossibleRequests) {
  const jt::Mesh sphere = jt::make_icosphere(1.0, 1);
  EXPECT_THROW(jt::manifold_harmonics(sphere, 1000, jt::SpectrumEnd::Lowest), std::invalid_argument);
  EXPECT_THROW(jt::manifold_harmonics(jt::Mesh{}, 1, jt::SpectrumEnd::Lowest), std::invalid_argument);
}

TEST(SpectralNoise, RmsDisplacementFollowsStrength) {
  const jt::Mesh sphere = jt::make_icosphere(1.0, 4);
  const double diagonal = sphere.bbox().diagonal();
  for (const jt::SpectrumEnd band : {jt::SpectrumEnd::Lowest, jt::SpectrumEnd::Highest}) {
    jt::SpectralNoiseOptions o;
    o.band = band;
    o.strength_percent = 0.02;
    const jt::SpectralNoise noisy = jt::add_spectral_noise(sphere, o);
    ASSERT_EQ(noisy.mesh.faces, sphere.faces);
    double sum = 0;
    for (std::size_t v = 0; v < sphere.num_vertices(); ++v)
      sum += (noisy.mesh.positions[v] - sphere.positions[v]).squaredNorm();
    const double rms = std::sqrt(sum / static_cast<double>(sphere.num_vertices()));
    // sqrt(3 coefficients-per-mode * 100 modes) * 0.02% of the diagonal, as in Table 1 of paper 001.
    EXPECT_NEAR(rms / diagonal, std::sqrt(300.0) * 0.0002, 1e-6 * std::sqrt(300.0) * 0.0002);
  }
  jt::SpectralNoiseOptions bad;
  bad.strength_percent = -1;
  EXPECT_THROW(jt::add_spectral_noise(sphere, bad), std::invalid_argument);
}

}  // namespace
