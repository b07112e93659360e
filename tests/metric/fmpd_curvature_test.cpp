// Angle defect, the directed-edge boundary rule and the corner quirks FMPD inherits from the authors.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/primitives.h"
#include "metric/geometry/corner_geometry.h"
#include "metric/geometry/cotan_laplacian.h"
#include "metric/geometry/gaussian_curvature.h"

namespace jt::metric {
namespace {

constexpr double kPi = 3.14159265358979323846;

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

std::vector<std::uint8_t> boundary_of(const Mesh& m) {
  return directed_boundary_vertices(m, build_vertex_corners(m));
}

FmpdVector<double> cosines_of(const Mesh& m) {
  FmpdVector<double> c;
  fmpd_corner_cosines(m, c);
  return c;
}

FmpdVector<double> weights_of(const Mesh& m) {
  FmpdVector<double> w = cosines_of(m);
  fmpd_cosines_to_weights(w);
  return w;
}

Mesh tetrahedron() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};  // outward, consistently wound
  return m;
}

TEST(FmpdCurvature, GaussBonnetOnSphereIs4Pi) {
  for (int level : {0, 2, 4}) {
    const std::vector<double> k = gaussian_curvature(make_icosphere(1.0, level));
    EXPECT_NEAR(sum(k), 4.0 * kPi, 1e-9) << "level " << level;
  }
}

TEST(FmpdCurvature, GaussBonnetOnTetrahedronIs4Pi) {
  const std::vector<double> k = gaussian_curvature(tetrahedron());
  EXPECT_NEAR(sum(k), 4.0 * kPi, 1e-12);
  // The corner at the origin has three right angles.
  EXPECT_NEAR(k[0], 2.0 * kPi - 1.5 * kPi, 1e-12);
}

TEST(FmpdCurvature, GaussBonnetOnTorusIsZero) {
  const std::vector<double> k = gaussian_curvature(make_torus(2.0, 0.7, 48, 24));
  EXPECT_NEAR(sum(k), 0.0, 1e-9);
  // Not trivially zero everywhere: positive outside, negative inside the hole.
  EXPECT_GT(*std::max_element(k.begin(), k.end()), 1e-4);
  EXPECT_LT(*std::min_element(k.begin(), k.end()), -1e-4);
}

TEST(FmpdCurvature, FlatGridInteriorIsZeroAndBoundaryTurnsOnce) {
  const int n = 12;
  const Mesh m = make_grid_plane(n, 3.0);
  const std::vector<double> k = gaussian_curvature(m);
  const std::vector<std::uint8_t> boundary = boundary_of(m);
  std::size_t interior = 0;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const std::size_t v = j * (n + 1) + i;
      const bool on_rim = i == 0 || j == 0 || i == n || j == n;
      EXPECT_EQ(boundary[v], on_rim ? 1 : 0) << "vertex " << v;
      if (!on_rim) {
        EXPECT_NEAR(k[v], 0.0, 1e-12) << "vertex " << v;
        ++interior;
      }
    }
  EXPECT_EQ(interior, std::size_t((n - 1) * (n - 1)));
  // With π at boundary vertices the defects sum to the boundary's total turning, 2π for a disc.
  EXPECT_NEAR(sum(k), 2.0 * kPi, 1e-9);
}

TEST(FmpdCurvature, OpenCylinderHasZeroTotalCurvature) {
  // Euler characteristic 0: interior defects vanish on a developable surface and the two rims'
  // turnings cancel.
  const std::vector<double> k = gaussian_curvature(make_cylinder(1.0, 2.0, 32, 8));
  EXPECT_NEAR(sum(k), 0.0, 1e-9);
}

TEST(FmpdCurvature, ConsistentClosedMeshHasNoBoundary) {
  for (const Mesh& m : {tetrahedron(), make_icosphere(1.0, 2), make_torus(2.0, 0.5, 16, 8)}) {
    const std::vector<std::uint8_t> b = boundary_of(m);
    EXPECT_EQ(std::count(b.begin(), b.end(), 1), 0);
  }
}

TEST(FmpdCurvature, InconsistentlyWoundFaceMakesItsCornersBoundary) {
  // Flipping one face of a closed tetrahedron: each of its edges is now traversed in the same
  // direction as by its neighbour, so no face has the reverse and its three corners count as
  // boundary, while the fourth vertex's edges all stay paired.
  Mesh m = tetrahedron();
  std::swap(m.faces[0][1], m.faces[0][2]);  // face (0, 1, 2) now
  const std::vector<std::uint8_t> b = boundary_of(m);
  EXPECT_EQ(b, (std::vector<std::uint8_t>{1, 1, 1, 0}));

  // And those vertices get π instead of 2π: the total drops by 3π.
  const std::vector<double> k = gaussian_curvature(m);
  EXPECT_NEAR(sum(k), 4.0 * kPi - 3.0 * kPi, 1e-12);
  EXPECT_NEAR(k[3], gaussian_curvature(tetrahedron())[3], 1e-15);
}

TEST(FmpdCurvature, EdgeSharedTwiceTheSameWayIsBoundaryEvenWhenAnotherFacePairsIt) {
  // Closed tetrahedron plus a fin (0, 1, 4): edge 0->1 appears twice and 1->0 once, so 0->1 is
  // still paired and only the fin's free edges 1->4 and 4->0 open vertices up: 0, 1 and 4.
  Mesh m = tetrahedron();
  m.positions.emplace_back(0.5, -1.0, 0.5);
  m.faces.push_back({0, 1, 4});
  EXPECT_EQ(boundary_of(m), (std::vector<std::uint8_t>{1, 1, 0, 0, 1}));
}

TEST(FmpdCurvature, ShortEdgeIsNotNormalised) {
  // Vertices 0 and 1 coincide: the authors leave the zero edge unnormalised, so both corners on it
  // see a cosine of 0 (a right angle) and the far corner an angle of 0, not NaN.
  Mesh m;
  m.positions = {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  m.faces = {{0, 1, 2}};
  const FmpdVector<double> c = cosines_of(m);
  EXPECT_EQ(c[0], 0.0);
  EXPECT_EQ(c[1], 0.0);
  EXPECT_EQ(c[2], 1.0);
  for (std::uint32_t corner = 0; corner < 3; ++corner) EXPECT_EQ(fmpd_corner_cosine(m, corner), c[corner]);
  const std::vector<double> k = gaussian_curvature(m);  // all three are boundary: π − angle
  EXPECT_NEAR(k[0], kPi / 2, 1e-15);
  EXPECT_NEAR(k[2], kPi, 1e-15);
  // cot(π/2)/2 = 0 and cot(0)/2 = ∞ land on the clamps.
  const FmpdVector<double> w = weights_of(m);
  EXPECT_EQ(w[0], kFmpdMinCotWeight);
  EXPECT_EQ(w[1], kFmpdMinCotWeight);
  EXPECT_EQ(w[2], kFmpdMaxCotWeight);
}

TEST(FmpdCurvature, NearlyShortEdgeIsStillNormalised) {
  // Just above the threshold the edge is normalised as usual, and the corners see their true angles.
  Mesh m;
  m.positions = {{0, 0, 0}, {0, 2e-10, 0}, {1, 0, 0}};
  m.faces = {{0, 1, 2}};
  const FmpdVector<double> c = cosines_of(m);
  EXPECT_NEAR(c[0], 0.0, 1e-15);  // a true right angle at vertex 0
  EXPECT_NEAR(c[1], 2e-10, 1e-15);
  EXPECT_NEAR(c[2], 1.0, 1e-15);
}

TEST(FmpdCurvature, CotangentWeightsAreHalfCotangentsClampedBelow) {
  Mesh m;  // right angle at 0, 60° at 1, 30° at 2; then an obtuse triangle
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, std::sqrt(3.0), 0}, {3, 0, 0}, {1.5, 0.1, 0}};
  m.faces = {{0, 1, 2}, {0, 3, 4}};
  const FmpdVector<double> w = weights_of(m);
  EXPECT_NEAR(w[0], kFmpdMinCotWeight, 1e-12);  // cot 90° = 0, clamped up
  EXPECT_NEAR(w[1], 0.5 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(w[2], 0.5 * std::sqrt(3.0), 1e-12);
  EXPECT_LT(cosines_of(m)[5], 0.0);    // obtuse at vertex 4
  EXPECT_EQ(w[5], kFmpdMinCotWeight);  // negative cotangent clamped
  EXPECT_EQ(fmpd_half_cot_weight(1.0 - 1e-16), kFmpdMaxCotWeight);
}

TEST(FmpdCurvature, RepeatedCornerFacesAreIgnored) {
  Mesh m = make_icosphere(1.0, 1);
  const std::vector<double> before = gaussian_curvature(m);
  m.faces.push_back({0, 0, 1});
  const std::vector<double> after = gaussian_curvature(m);
  ASSERT_EQ(before.size(), after.size());
  for (std::size_t v = 0; v < before.size(); ++v) EXPECT_EQ(before[v], after[v]);
}

TEST(FmpdCurvature, BadFaceIndexThrows) {
  Mesh m = tetrahedron();
  m.faces.push_back({0, 1, 9});
  EXPECT_THROW(gaussian_curvature(m), std::invalid_argument);
}

TEST(FmpdLaplacian, ConstantFieldMapsToZeroAndLinearFieldToZeroOnFlatInterior) {
  const int n = 6;
  const Mesh m = make_grid_plane(n, 1.0);
  const VertexCorners vc = build_vertex_corners(m);
  const FmpdVector<double> w = weights_of(m);
  const std::vector<double> ones(m.positions.size(), 1.0);
  for (double x : normalized_laplacian(m, vc, w, ones)) EXPECT_NEAR(x, 0.0, 1e-12);
  // The cotangent Laplacian reproduces linear functions at interior vertices of a flat mesh (the
  // right-angle corners' 0.001 floor touches only the diagonals, whose two directions cancel).
  std::vector<double> linear;
  for (const Vec3& p : m.positions) linear.push_back(2.0 * p.x() - 3.0 * p.y());
  const std::vector<double> lap = normalized_laplacian(m, vc, w, linear);
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) EXPECT_NEAR(lap[j * (n + 1) + i], 0.0, 1e-9);
  // A spike is not harmonic: Lap·x / diag = x(v) − weighted mean of the neighbours = 1.
  std::vector<double> spike(m.positions.size(), 0.0);
  spike[3 * (n + 1) + 3] = 1.0;
  EXPECT_NEAR(normalized_laplacian(m, vc, w, spike)[3 * (n + 1) + 3], 1.0, 1e-12);
}

TEST(FmpdLaplacian, WeightsSumOverBothFacesOfAnEdge) {
  // Two right isosceles triangles sharing the diagonal 0–2, both with 90° opposite it: the edge's
  // weight is 2·0.001, the legs' 0.5 each, so at vertex 0: diag = 0.5 + 0.5 + 0.002.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}, {0, 2, 3}};
  const VertexCorners vc = build_vertex_corners(m);
  const FmpdVector<double> w = weights_of(m);
  std::vector<double> x = {0.0, 0.0, 1.0, 0.0};  // only the far end of the diagonal
  EXPECT_NEAR(normalized_laplacian(m, vc, w, x)[0], -0.002 / 1.002, 1e-15);
}

}  // namespace
}  // namespace jt::metric
