// Strain-field distance of Bian, Hu & Martin (2009), unweighted variant, as compared in Lavoué &
// Corsini 2010 (eq. 11): the strain energy needed to deform the reference into the test mesh, each
// triangle treated as a thin isotropic elastic plate deformed within its own plane, summed over the
// triangles and divided by the reference's total area S:
//
//   SF(A, B) = (1/S) Σ_i W_i,   W_i = A_i · w(E_i)
//
// For triangle i with reference edge vectors expressed in the triangle's own 2D frame as the columns
// of P (2×2), and test edge vectors e1', e2' (3D, same corners), the deformation's right Cauchy–Green
// tensor is C = P⁻ᵀ G P⁻¹ with G the Gram matrix [e_j'·e_k'] of the test edges. That needs no frame
// on the test triangle, so rigid motions of a triangle give C = I exactly. The Green strain is
// E = (C − I)/2 and the plane-stress energy density
//
//   w(E) = Y / (2(1 − ν²)) · ((1 − ν) tr(E²) + ν (tr E)²)
//
// (= Y/(2(1−ν²)) (ε1² + ε2² + 2ν ε1 ε2) in the principal strains). A_i is the reference triangle's
// area; zero-area reference triangles have no strain defined and contribute nothing.
//
// Material constants: Y = 1 (it only scales SF) and ν = 0.3 by default; Bian et al.'s own values
// were not available to us, so absolute values are this implementation's, which the comparison
// paper also warns about for its own re-implementation. For small strains Green strain equals the
// linear strain the original's small-deformation assumption implies.
//
// Analytic cases the tests check: a rigid motion gives 0; a uniform scaling by s gives
// ε1 = ε2 = (s² − 1)/2 on every triangle, so SF = Y·((s² − 1)/2)² / (1 − ν).
#pragma once

#include <vector>

#include "core/mesh.h"

namespace jt::metric {

struct StrainFieldOptions {
  double young_modulus = 1.0;
  double poisson_ratio = 0.3;  // in [0, 0.5)
  bool want_face_energy = false;
};

struct StrainFieldResult {
  double value = 0.0;         // (1/S) Σ W_i
  double total_energy = 0.0;  // Σ W_i
  double reference_area = 0.0;
  double max_density = 0.0;         // the largest per-triangle energy density w(E_i)
  std::vector<double> face_energy;  // W_i per face, when asked
};

// Requires the same vertex count and face list (std::invalid_argument otherwise, or for a Poisson
// ratio outside [0, 0.5) or a reference of zero area).
StrainFieldResult strain_field(const jt::Mesh& reference, const jt::Mesh& test,
                               const StrainFieldOptions& options = {});

}  // namespace jt::metric
