// GL1/GL2 (Karni–Gotsman geometric Laplacian) and the strain-field distance on analytic cases.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/primitives.h"
#include "metric/classic/geometric_laplacian.h"
#include "metric/classic/strain_field.h"
#include "support/test_support.h"

namespace {

using jt::metric::geometric_laplacian;
using jt::metric::geometric_laplacian_distance;
using jt::metric::kGl1Alpha;
using jt::metric::kGl2Alpha;
using jt::metric::strain_field;

constexpr int kGridN = 20;
constexpr std::uint32_t kCentre = 10 * (kGridN + 1) + 10;

double rms_norm(const std::vector<jt::Vec3>& v) {
  double s = 0.0;
  for (const auto& x : v) s += x.squaredNorm();
  return std::sqrt(s / static_cast<double>(v.size()));
}

TEST(GeometricLaplacian, IcosahedronVertexPointsOutwardBy1MinusInvSqrt5) {
  // The five neighbours of an icosahedron vertex are equidistant and their centroid lies on the
  // vertex's axis at height 1/√5 (the cosine between adjacent vertices), so GL(v) = (1 − 1/√5)·v.
  const jt::Mesh m = jt::make_icosphere(1.0, 0);
  const auto gl = geometric_laplacian(m);
  ASSERT_EQ(gl.size(), 12u);
  for (std::size_t v = 0; v < 12; ++v)
    EXPECT_NEAR((gl[v] - (1.0 - 1.0 / std::sqrt(5.0)) * m.positions[v]).norm(), 0.0, 1e-12) << v;
}

TEST(GeometricLaplacian, FlatRegularGridHasZeroLaplacianInside) {
  // Interior neighbours come in opposite pairs at equal distances, so their weighted mean is v.
  const jt::Mesh m = jt::make_grid_plane(kGridN, 1.0);
  const auto gl = geometric_laplacian(m);
  EXPECT_NEAR(gl[kCentre].norm(), 0.0, 1e-15);
  // A corner vertex's neighbours all lie on one side of it: non-zero.
  EXPECT_GT(gl[0].norm(), 0.01);
}

TEST(GeometricLaplacianDistance, IdenticalIsZero) {
  const jt::Mesh m = jt::make_torus(1.0, 0.3, 48, 24);
  for (double alpha : {kGl1Alpha, kGl2Alpha}) EXPECT_EQ(geometric_laplacian_distance(m, m, alpha).value, 0.0);
}

TEST(GeometricLaplacianDistance, TranslationLeavesOnlyThePositionTerm) {
  const jt::Mesh a = jt::make_torus(1.0, 0.3, 48, 24);
  jt::Mesh b = a;
  const jt::Vec3 t(0.01, -0.02, 0.03);
  for (auto& p : b.positions) p += t;
  for (double alpha : {kGl1Alpha, kGl2Alpha}) {
    const auto r = geometric_laplacian_distance(a, b, alpha);
    EXPECT_NEAR(r.laplacian_rms, 0.0, 1e-12);
    EXPECT_NEAR(r.rms, t.norm(), 1e-12);
    EXPECT_NEAR(r.value, alpha * t.norm(), 1e-12);
  }
}

TEST(GeometricLaplacianDistance, UniformScalingScalesBothTerms) {
  // Inverse-length weights are normalised, so GL(s·A) = s·GL(A) and both differences are (s − 1)
  // times the originals.
  const jt::Mesh a = jt::make_torus(1.0, 0.3, 48, 24);
  jt::Mesh b = a;
  const double s = 1.1;
  for (auto& p : b.positions) p *= s;
  const double pos = rms_norm(a.positions), lap = rms_norm(geometric_laplacian(a));
  EXPECT_GT(lap, 0.0);
  for (double alpha : {kGl1Alpha, kGl2Alpha}) {
    const auto r = geometric_laplacian_distance(a, b, alpha);
    EXPECT_NEAR(r.rms, (s - 1.0) * pos, 1e-12);
    EXPECT_NEAR(r.laplacian_rms, (s - 1.0) * lap, 1e-12);
    EXPECT_NEAR(r.value, (s - 1.0) * (alpha * pos + (1.0 - alpha) * lap), 1e-12);
  }
}

TEST(GeometricLaplacianDistance, SingleDisplacedVertex) {
  // Lifting an interior grid vertex by d keeps its neighbours' weighted mean in the plane (their
  // pairs stay symmetric), so GL(v) changes by exactly d·z. Each neighbour u sees one neighbour
  // lifted: its GL changes by −d·w_uv/Σw_u along z, to first order in d (the in-plane change of the
  // weights is of order d²).
  const jt::Mesh a = jt::make_grid_plane(kGridN, 1.0);
  jt::Mesh b = a;
  const double d = 1e-5;
  b.positions[kCentre].z() += d;
  const auto ga = geometric_laplacian(a), gb = geometric_laplacian(b);
  EXPECT_NEAR((gb[kCentre] - ga[kCentre]).z(), d, 1e-15);

  double expected_sq = d * d;
  // Neighbours of the centre and their own neighbour sets, from the faces.
  std::vector<std::vector<std::uint32_t>> nbr(a.num_vertices());
  for (const auto& t : a.faces)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (i != j) {
          auto& list = nbr[t[i]];
          if (std::find(list.begin(), list.end(), t[j]) == list.end()) list.push_back(t[j]);
        }
  for (std::uint32_t u : nbr[kCentre]) {
    double total = 0.0;
    for (std::uint32_t w : nbr[u]) total += 1.0 / (a.positions[w] - a.positions[u]).norm();
    const double share = (1.0 / (a.positions[kCentre] - a.positions[u]).norm()) / total;
    expected_sq += d * d * share * share;
  }
  const double n = static_cast<double>(a.num_vertices());
  for (double alpha : {kGl1Alpha, kGl2Alpha}) {
    const auto r = geometric_laplacian_distance(a, b, alpha);
    EXPECT_NEAR(r.rms, d / std::sqrt(n), 1e-18);
    EXPECT_NEAR(r.laplacian_rms, std::sqrt(expected_sq / n), 1e-3 * std::sqrt(expected_sq / n));
  }
  // GL2 weighs the Laplacian more: on a bump whose Laplacian change exceeds the displacement, GL2 > GL1.
  EXPECT_GT(geometric_laplacian_distance(a, b, kGl2Alpha).value,
            geometric_laplacian_distance(a, b, kGl1Alpha).value);
}

TEST(GeometricLaplacianDistance, RejectsDifferentConnectivity) {
  EXPECT_THROW(geometric_laplacian_distance(jt::make_icosphere(1.0, 2), jt::make_icosphere(1.0, 1), 0.5),
               std::invalid_argument);
}

TEST(StrainField, IdenticalAndRigidMotionsAreZero) {
  const jt::Mesh a = jt::make_torus(1.0, 0.3, 48, 24);
  EXPECT_NEAR(strain_field(a, a).value, 0.0, 1e-25);  // rounding in the inverse of P only
  jt::Mesh b = a;
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, jt::Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (auto& p : b.positions) p = rot * p + jt::Vec3(0.3, -1.0, 2.0);
  EXPECT_NEAR(strain_field(a, b).value, 0.0, 1e-25);
}

TEST(StrainField, UniformScalingGivesEqualPrincipalStrains) {
  const jt::Mesh a = jt::make_torus(1.0, 0.3, 48, 24);
  for (double nu : {0.0, 0.3, 0.45}) {
    for (double s : {1.01, 1.2}) {
      jt::Mesh b = a;
      for (auto& p : b.positions) p *= s;
      jt::metric::StrainFieldOptions o;
      o.poisson_ratio = nu;
      const double e = 0.5 * (s * s - 1.0);
      const auto r = strain_field(a, b, o);
      EXPECT_NEAR(r.value, e * e / (1.0 - nu), 1e-12 * e * e) << nu << " " << s;
      EXPECT_NEAR(r.reference_area, jt::surface_area(a), 1e-12);
    }
  }
}

TEST(StrainField, StretchAlongOneAxisGivesOnePrincipalStrain) {
  // x' = s·x on a flat grid: E = diag((s² − 1)/2, 0), so w = Y·e²/(2(1 − ν²)).
  const jt::Mesh a = jt::make_grid_plane(kGridN, 1.0);
  jt::Mesh b = a;
  const double s = 1.05;
  for (auto& p : b.positions) p.x() *= s;
  jt::metric::StrainFieldOptions o;
  o.poisson_ratio = 0.3;
  o.young_modulus = 2.0;
  const double e = 0.5 * (s * s - 1.0);
  EXPECT_NEAR(strain_field(a, b, o).value, 2.0 * e * e / (2.0 * (1.0 - 0.09)), 1e-14);
}

TEST(StrainField, SingleDisplacedVertexStrainsOnlyItsRingQuadratically) {
  const jt::Mesh a = jt::make_grid_plane(kGridN, 1.0);
  auto displaced = [&](double d) {
    jt::Mesh b = a;
    b.positions[kCentre].x() += d;  // in the plane: strain of order d
    return b;
  };
  jt::metric::StrainFieldOptions o;
  o.want_face_energy = true;
  const auto r1 = strain_field(a, displaced(1e-4), o);
  const auto r2 = strain_field(a, displaced(2e-4), o);
  EXPECT_GT(r1.value, 0.0);
  EXPECT_NEAR(r2.value / r1.value, 4.0, 0.01);
  ASSERT_EQ(r1.face_energy.size(), a.num_faces());
  for (std::size_t f = 0; f < a.num_faces(); ++f) {
    const auto& t = a.faces[f];
    const bool in_ring = t[0] == kCentre || t[1] == kCentre || t[2] == kCentre;
    if (in_ring) {
      EXPECT_GT(r1.face_energy[f], 0.0) << f;
    } else {
      EXPECT_LT(r1.face_energy[f], 1e-25) << f;  // rounding only
    }
  }
  // Lifting the vertex out of the plane by d stretches the ring's edges by about d²/(2h): strain of
  // order d², energy of order d⁴, far below the in-plane case.
  jt::Mesh lifted = a;
  lifted.positions[kCentre].z() += 1e-4;
  EXPECT_LT(strain_field(a, lifted).value, 1e-3 * r1.value);
}

TEST(StrainField, RejectsDifferentConnectivityAndBadPoissonRatio) {
  EXPECT_THROW(strain_field(jt::make_icosphere(1.0, 2), jt::make_icosphere(1.0, 1)), std::invalid_argument);
  jt::metric::StrainFieldOptions o;
  o.poisson_ratio = 0.5;
  const jt::Mesh m = jt::make_icosphere(1.0, 1);
  EXPECT_THROW(strain_field(m, m, o), std::invalid_argument);
}

}  // namespace
