// The two roughness-based watermarking perceptual metrics of Corsini, Drelie Gelasca et al. as
// paper 001 (Lavoué & Corsini 2010, section 2.3, eq. 10) states them:
//   3DWPM(A, B) = log((ρ(B) − ρ(A)) / ρ(A) + k) − log(k),
// ρ the total roughness of the reference A and of the test B. They compare global roughness only, so
// the meshes need not share connectivity.
//
// Paper 001 describes the two roughness measures in words only; jodtune's reading of them:
// - 3DWPM1 (multi-scale dihedral-angle roughness, after Wu et al.): each face gets the mean dihedral
//   angle (between the face normals, in radians) over its interior edges; a vertex's roughness at
//   ring size r is the variance of that face value over the faces of its r-ring (r = 1 .. rings);
//   ρ is the per-vertex roughness summed over the ring sizes and averaged over the vertices.
// - 3DWPM2 (roughness against a smoothed copy, after Drelie Gelasca et al.): Taubin λ|μ smoothing
//   (uniform weights, boundary vertices fixed); ρ is the variance over the vertices of the signed
//   distance from each vertex to its smoothed position along the vertex normal, divided by the
//   squared largest bounding-box side so that a uniformly scaled copy has the same roughness.
// The paper says "sum over vertices"; jodtune averages instead, which is the same relative change
// for same-connectivity pairs and does not make a simplified mesh look smoother for having fewer
// vertices. Paper 001 gives neither k nor the mapping to the 0–10 subjective range its Table 1
// reports, so the score here is eq. 10 itself with k an option (default below, jodtune's choice).
//
// A smoother test mesh gives ρ(B) < ρ(A), where eq. 10 turns negative and is undefined once the
// relative change falls to −k. jodtune applies eq. 10 to the magnitude of the relative change, so
// `value` is >= 0 and grows with any roughness change, and keeps the direction in `signed_value` and
// `relative_change`.
#pragma once

#include "core/mesh.h"

namespace jt::metric {

struct WpmOptions {
  double k = 1e-3;                // eq. 10's stabilising constant (not given by paper 001)
  int rings = 2;                  // 3DWPM1: ring sizes 1 .. rings
  int smoothing_iterations = 10;  // 3DWPM2: Taubin λ|μ passes
};

struct WpmResult {
  double value = 0.0;            // log(|x| + k) − log(k), x the relative roughness change
  double signed_value = 0.0;     // value with the sign of x (negative: the test mesh is smoother)
  double relative_change = 0.0;  // x = (ρ(B) − ρ(A)) / ρ(A)
  double roughness_ref = 0.0;    // ρ(A)
  double roughness_test = 0.0;   // ρ(B)
};

// ρ of one mesh; 0 for a mesh without interior edges (3DWPM1) or without vertices.
double dihedral_roughness(const jt::Mesh& mesh, int rings);
double smoothing_roughness(const jt::Mesh& mesh, int iterations);

// Eq. 10 on two roughness values as described above. Throws std::domain_error when ρ(A) is 0 and
// ρ(B) is not (a relative change from a perfectly smooth reference is undefined); 0 when both are.
WpmResult wpm_from_roughness(double roughness_ref, double roughness_test, double k);

WpmResult wpm1(const jt::Mesh& reference, const jt::Mesh& test, const WpmOptions& options = {});
WpmResult wpm2(const jt::Mesh& reference, const jt::Mesh& test, const WpmOptions& options = {});

}  // namespace jt::metric
