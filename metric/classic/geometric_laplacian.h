// Karni–Gotsman geometric Laplacian and the GL1 / GL2 visual distances built on it
// (Karni & Gotsman 2000; Sorkine et al. 2003; as compared in Lavoué & Corsini 2010, eqs. 5–6).
//
//   GL(v) = v − Σ_{i∈n(v)} l_i⁻¹ v_i / Σ_{i∈n(v)} l_i⁻¹,   l_i = |v − v_i|
//
// the step a Laplacian smoothing with inverse-edge-length weights would move v by: zero where the
// surface is locally flat and evenly spaced, large on bumps. The distance mixes position and
// smoothness error,
//
//   GL(A, B) = α · RMS(A, B) + (1 − α) · RMS_GL(A, B)
//
// with α = 0.5 (GL1, Karni–Gotsman) or α = 0.15 (GL2, Sorkine et al.), where RMS is the vertex RMS
// and RMS_GL the same over GL(a_i) − GL(b_i), each computed with its own mesh's edge lengths. Both
// terms are root-MEAN-square (divided by n), whereas the paper prints eq. 6 as square roots of plain
// sums; the factor √n is the same for every pair of one object, so orderings are unaffected, and
// with it the values are lengths comparable across objects.
//
// What follows from the definition, and what the tests check: a translation leaves GL unchanged, so
// only the position term remains (GL = α·t); a uniform scaling by s about the origin scales both
// positions and GL vectors, so GL(A, sA) = |s − 1| · (α·RMS(0, A) + (1 − α)·RMS(0, GL(A))).
#pragma once

#include <vector>

#include "core/mesh.h"

namespace jt::metric {

inline constexpr double kGl1Alpha = 0.5;
inline constexpr double kGl2Alpha = 0.15;

// GL(v) for every vertex (neighbours are the vertices sharing an edge with v, each counted once); 0
// for a vertex without neighbours. A zero-length edge's weight is capped (its length is floored at
// 1e-12 of the bounding-box diagonal) so that coincident neighbours dominate instead of dividing by 0.
std::vector<jt::Vec3> geometric_laplacian(const jt::Mesh& mesh);

struct GeometricLaplacianResult {
  double value = 0.0;          // α·rms + (1 − α)·laplacian_rms
  double rms = 0.0;            // vertex RMS
  double laplacian_rms = 0.0;  // RMS of GL(a_i) − GL(b_i)
  double alpha = 0.0;
  double diagonal = 0.0;  // the reference's bounding-box diagonal, for relative values
};

// Requires the same vertex count and face list (std::invalid_argument otherwise): vertex i of one
// mesh corresponds to vertex i of the other and both have the same neighbours.
GeometricLaplacianResult geometric_laplacian_distance(const jt::Mesh& reference, const jt::Mesh& test,
                                                      double alpha);

}  // namespace jt::metric
