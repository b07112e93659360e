// The demo mesh: deterministic, closed, and rough where it should be.
#include "tuner/demo_mesh.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/topology.h"

namespace jt::tuner {
namespace {

// Mean |r(v) − mean r of its neighbours|: the high-frequency part of the radius, per region.
void roughness_by_region(const Mesh& m, double band, double& in_band, double& near_poles) {
  std::vector<double> sum(m.num_vertices(), 0.0);
  std::vector<int> count(m.num_vertices(), 0);
  for (const Tri& f : m.faces)
    for (int k = 0; k < 3; ++k) {
      sum[f[k]] += m.positions[f[(k + 1) % 3]].norm();
      ++count[f[k]];
    }
  double a = 0, b = 0;
  int na = 0, nb = 0;
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    const double r = m.positions[v].norm();
    const double dev = std::fabs(r - sum[v] / count[v]);
    const double z = std::fabs(m.positions[v].z()) / r;
    if (z < 0.5 * band) {
      a += dev;
      ++na;
    } else if (z > 0.8) {
      b += dev;
      ++nb;
    }
  }
  in_band = a / na;
  near_poles = b / nb;
}

TEST(DemoMesh, SizeAndClosedSurface) {
  const Mesh m = make_demo_mesh();
  EXPECT_EQ(m.num_faces(), 20480u);
  EXPECT_EQ(m.num_vertices(), 10242u);
  const TopologyFacts t = topology_facts(m);
  EXPECT_EQ(t.boundary_edges, 0u);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.components, 1u);
  for (const Vec3& p : m.positions) {
    EXPECT_GT(p.norm(), 0.7);
    EXPECT_LT(p.norm(), 1.3);
  }
}

TEST(DemoMesh, DeterministicAndSeeded) {
  const Mesh a = make_demo_mesh(), b = make_demo_mesh();
  DemoMeshOptions other;
  other.seed = 8;
  const Mesh c = make_demo_mesh(other);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  double same = 0, differs = 0;
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    same = std::max(same, (a.positions[i] - b.positions[i]).norm());
    differs = std::max(differs, (a.positions[i] - c.positions[i]).norm());
  }
  EXPECT_EQ(same, 0.0);
  EXPECT_GT(differs, 1e-3);
}

TEST(DemoMesh, BandIsRougherThanThePoles) {
  const DemoMeshOptions o;
  double band = 0, poles = 0;
  roughness_by_region(make_demo_mesh(o), o.band_height, band, poles);
  EXPECT_GT(band, 5.0 * poles);
  DemoMeshOptions smooth = o;
  smooth.roughness = 0.0;
  double band_smooth = 0, poles_smooth = 0;
  roughness_by_region(make_demo_mesh(smooth), o.band_height, band_smooth, poles_smooth);
  EXPECT_LT(band_smooth, 0.2 * band);
}

}  // namespace
}  // namespace jt::tuner
