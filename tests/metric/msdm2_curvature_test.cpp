#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/primitives.h"
#include "metric/geometry/curvature_tensor.h"
#include "metric/geometry/mesh_graph.h"

namespace {

using namespace jt::metric;

// The vertex of `mesh` closest to `target`.
std::uint32_t nearest_vertex(const jt::Mesh& mesh, const jt::Vec3& target) {
  std::uint32_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::uint32_t v = 0; v < mesh.num_vertices(); ++v) {
    const double d = (mesh.positions[v] - target).squaredNorm();
    if (d < best_d) best_d = d, best = v;
  }
  return best;
}

PrincipalCurvatures curvatures_at(const jt::Mesh& mesh, std::uint32_t v, double r) {
  const MeshGraph graph(mesh);
  const auto normals = unit_face_normals_or_nan(mesh);
  WalkScratch scratch;
  return principal_curvatures(normal_cycle_tensor(mesh, graph, normals, v, r, scratch));
}

// The estimator only integrates edges met going outward from the centre, so edges running
// tangentially are missed and it converges to the true curvature from below as the tessellation
// gets finer relative to r (about 0.74, 0.88, 0.96 of 1/R at levels 5, 6, 7 with r = 0.1R-0.2R):
// the analytic checks therefore use fine meshes.
TEST(Msdm2Curvature, SphereHasBothPrincipalCurvaturesOneOverR) {
  const double R = 2.0;
  const jt::Mesh sphere = jt::make_icosphere(R, 7);
  for (const jt::Vec3& dir :
       {jt::Vec3(0, 0, 1), jt::Vec3(1, 1, 0).normalized(), jt::Vec3(0.3, -0.5, 0.8).normalized()}) {
    const auto k = curvatures_at(sphere, nearest_vertex(sphere, R * dir), 0.2 * R);
    ASSERT_TRUE(k.valid);
    EXPECT_NEAR(std::abs(k.k1), 1 / R, 0.08 / R);
    EXPECT_NEAR(std::abs(k.k2), 1 / R, 0.08 / R);
    EXPECT_LT(std::abs(k.k3), 0.05 / R);
  }
}

TEST(Msdm2Curvature, SphereEstimateConvergesWithTessellation) {
  double previous_error = 1.0;
  for (int level : {4, 6, 7}) {
    const jt::Mesh sphere = jt::make_icosphere(1.0, level);
    const auto k = curvatures_at(sphere, nearest_vertex(sphere, jt::Vec3(0, 0, 1)), 0.2);
    const double error = std::abs(1.0 - std::abs(k.k1));
    EXPECT_LT(error, previous_error) << "level " << level;
    previous_error = error;
  }
}

TEST(Msdm2Curvature, PlaneIsFlat) {
  const jt::Mesh plane = jt::make_grid_plane(40, 1.0);
  const auto k = curvatures_at(plane, nearest_vertex(plane, jt::Vec3(0.5, 0.5, 0)), 0.1);
  ASSERT_TRUE(k.valid);
  EXPECT_NEAR(k.k1, 0.0, 1e-12);
  EXPECT_NEAR(k.k2, 0.0, 1e-12);
}

// A cylinder with staggered, jittered rows: on make_cylinder's regular quad grid the outward rule
// skips most axial edges (an artefact of the reference estimator on perfectly regular grids).
jt::Mesh staggered_cylinder(double R, double height, int around) {
  const int along = around / 2;
  jt::Mesh m;
  std::uint32_t state = 12345;
  auto jitter = [&state] {  // deterministic, in [-0.3, 0.3]
    state = state * 1664525u + 1013904223u;
    return 0.6 * (state >> 8) / double(1u << 24) - 0.3;
  };
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i < around; ++i) {
      const double a = 2 * M_PI * (i + 0.5 * (j % 2) + jitter()) / around;
      const double z = height * (j + 0.5 * jitter()) / along;
      m.positions.emplace_back(R * std::cos(a), R * std::sin(a), z);
    }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * around + i % around); };
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i) {
      if (j % 2 == 0) {
        m.faces.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        m.faces.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  return m;
}

TEST(Msdm2Curvature, CylinderHasOneOverRAndZero) {
  const double R = 1.0;
  const jt::Mesh cylinder = staggered_cylinder(R, 4.0, 256);
  for (double angle : {0.0, 1.0, 2.5}) {
    const auto k = curvatures_at(
        cylinder, nearest_vertex(cylinder, jt::Vec3(R * std::cos(angle), R * std::sin(angle), 2.0)), 0.3);
    ASSERT_TRUE(k.valid);
    EXPECT_NEAR(std::abs(k.k1), 1 / R, 0.12 / R);
    EXPECT_LT(std::abs(k.k2), 0.03 / R);
  }
}

TEST(Msdm2Curvature, FieldIsScaledMeanOfPrincipalMagnitudes) {
  const double R = 1.5, L = 3.0;
  const jt::Mesh sphere = jt::make_icosphere(R, 4);
  const MeshGraph graph(sphere);
  const auto field = msdm2_curvature_field(sphere, graph, unit_face_normals_or_nan(sphere), 0.3, L);
  ASSERT_EQ(field.size(), sphere.num_vertices());
  for (std::uint32_t v = 0; v < sphere.num_vertices(); v += 97) {
    const auto k = curvatures_at(sphere, v, 0.3);
    EXPECT_NEAR(field[v], L * (std::abs(k.k1) + std::abs(k.k2)) / 2, 1e-12);
    EXPECT_GT(field[v], 0.6 * L / R);
    EXPECT_LT(field[v], 1.05 * L / R);
  }
}

TEST(Msdm2Curvature, ZeroAreaFaceInTheRegionGivesZero) {
  jt::Mesh plane = jt::make_grid_plane(10, 1.0);
  const std::uint32_t centre = nearest_vertex(plane, jt::Vec3(0.5, 0.5, 0));
  // Collapse one face next to the centre onto a line: it keeps its edges but loses its normal.
  std::uint32_t face = 0;
  for (std::uint32_t f = 0; f < plane.num_faces(); ++f)
    if (plane.faces[f][0] == centre || plane.faces[f][1] == centre || plane.faces[f][2] == centre) face = f;
  const auto& t = plane.faces[face];
  std::uint32_t other = t[0] == centre ? t[1] : t[0];
  std::uint32_t third = t[2] == centre || t[2] == other ? t[1] : t[2];
  plane.positions[third] = 0.5 * (plane.positions[centre] + plane.positions[other]);
  const MeshGraph graph(plane);
  const auto normals = unit_face_normals_or_nan(plane);
  EXPECT_TRUE(std::isnan(normals[face].x()));
  const auto field = msdm2_curvature_field(plane, graph, normals, 0.15, 1.0);
  EXPECT_EQ(field[centre], 0.0);
}

TEST(MeshGraph, SpokesKnowBothFacesAndBorders) {
  jt::Mesh quad;
  quad.positions = {jt::Vec3(0, 0, 0), jt::Vec3(1, 0, 0), jt::Vec3(1, 1, 0), jt::Vec3(0, 1, 0)};
  quad.faces = {{0, 1, 2}, {0, 2, 3}};
  const MeshGraph graph(quad);
  EXPECT_EQ(graph.degree(0), 3u);
  EXPECT_EQ(graph.degree(1), 2u);
  for (const Spoke* s = graph.begin(0); s != graph.end(0); ++s) {
    if (s->to == 2) {
      // Halfedge 2 -> 0 is in face 0, 0 -> 2 in face 1.
      EXPECT_EQ(s->face_in, 0);
      EXPECT_EQ(s->face_out, 1);
      EXPECT_FALSE(s->is_border());
    } else {
      EXPECT_TRUE(s->is_border());
    }
  }
}

}  // namespace
