// The band-limited noise of Lavoue & Corsini's frequency experiment (paper 001, section 3): binary
// uniform random noise added to the first or the last `coefficients` manifold-harmonic coefficients
// of each coordinate, then the shape reconstructed. Low bands move the surface in broad smooth
// waves, high bands in vertex-scale ripples; at equal strength both move it by the same RMS.
//
// What the paper leaves open and is guessed here: "binary uniform random noise" is read as +s or -s
// with equal probability on every (eigenvector, coordinate) coefficient; "strength ... % of the
// square bounding box length" as s = strength_percent / 100 times the bounding-box diagonal; the
// basis is orthonormal over the vertices and scaled to a vertex RMS of 1 (manifold_harmonics()),
// which makes the vertex RMS of the displacement exactly sqrt(3 * coefficients) * s. That is what the
// RMS column of Table 1 shows (0.35, 0.17, 0.09 percent for strengths 0.02, 0.01, 0.005, the same
// for low and high bands and for both models), which an area-orthonormal basis would not give. The
// lowest band includes the constant eigenvector, as "the first 100 coefficients" does, so it also
// translates the shape a little.
#pragma once

#include <cstddef>
#include <vector>

#include "core/mesh.h"
#include "support/manifold_harmonics.h"

namespace jt {

struct SpectralNoiseOptions {
  SpectrumEnd band = SpectrumEnd::Lowest;
  std::size_t coefficients = 100;
  double strength_percent = 0.02;  // the paper's LF_0.02 / HF_0.005 labels
  unsigned seed = 1;
  // The paper names manifold harmonics (cotangent weights). On irregular meshes their top modes
  // pile up on a few badly shaped triangles (a few percent of the vertices move), so "high
  // frequency" becomes a handful of spikes; the graph Laplacian's top modes spread further.
  LaplacianWeights weights = LaplacianWeights::Cotangent;
};

struct SpectralNoise {
  Mesh mesh;                       // the input with moved positions, same connectivity
  double max_residual = 0.0;       // of the eigenpairs used (ManifoldHarmonics::max_residual)
  double lowest_eigenvalue = 0.0;  // the band's eigenvalue range, to show which band was moved
  double highest_eigenvalue = 0.0;
};

// Throws std::invalid_argument on a non-positive strength, an empty band or a mesh with fewer
// vertices than `coefficients`.
SpectralNoise add_spectral_noise(const Mesh& mesh, const SpectralNoiseOptions& options);

// Adds the noise to an already computed basis (for several strengths or seeds on one band).
Mesh add_spectral_noise(const Mesh& mesh, const ManifoldHarmonics& band, double strength_percent,
                        unsigned seed);

}  // namespace jt
