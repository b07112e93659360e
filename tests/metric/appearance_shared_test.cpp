// The paper's observation rebuilt on shared meshes: flat shading hides simplification and exposes
// quantization, glossy Phong shading does the opposite, and the appearance metric sees it.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "core/mesh_io.h"
#include "lod/simplify.h"
#include "metric/appearance/appearance.h"
#include "support/test_support.h"

namespace {

using jt::metric::AppearanceOptions;
using jt::metric::AppearanceReference;
using jt::metric::Shading;

// The paper's quantization: every vertex snapped to the nearest point of a uniform grid with `cells`
// steps along the bounding box's largest side (the same step along the other two).
jt::Mesh quantized(const jt::Mesh& mesh, int cells) {
  const jt::BBox box = mesh.bbox();
  const double step = box.largest_side() / cells;
  jt::Mesh out = mesh.geometry_only();
  for (jt::Vec3& p : out.positions)
    for (int k = 0; k < 3; ++k) p[k] = box.min[k] + step * std::round((p[k] - box.min[k]) / step);
  return out;
}

jt::Mesh simplified(const jt::Mesh& mesh, double ratio) {
  jt::lod::SimplifyOptions o;
  o.ratio = ratio;
  return jt::lod::simplify(mesh.geometry_only(), o).mesh;
}

struct Scores {
  double flat = 0.0, phong = 0.0;
};

Scores score(const AppearanceReference& flat, const AppearanceReference& phong, const jt::Mesh& test) {
  return {flat.compare(test).symmetric, phong.compare(test).symmetric};
}

AppearanceOptions with(Shading s) {
  AppearanceOptions o;
  o.shading = s;
  return o;
}

struct Case {
  const char* mesh;
  double ratio;  // the simplified candidate keeps this fraction of the triangles
  int cells;     // the quantized candidate's grid, along the largest side
};

class AppearanceInversion : public ::testing::TestWithParam<Case> {};

// Distortions picked like the paper's levels (its S1 keeps about half the vertices; its grids run
// from 1536 down to 128 cells): flat shading must rank the simplified copy better, Phong the quantized
// one. The armadillo is a 15K-vertex model, so its grid is coarser, as the paper's was for its
// smaller model.
TEST_P(AppearanceInversion, FlatPrefersSimplificationPhongPrefersQuantization) {
  JT_REQUIRE_SHARED();
  const Case c = GetParam();
  const jt::Mesh ref =
      jt::load_mesh((jt::test::shared_dir() / "meshes" / c.mesh).string()).mesh.geometry_only();
  const AppearanceReference flat(ref, with(Shading::Flat)), phong(ref, with(Shading::Phong));
  const Scores s = score(flat, phong, simplified(ref, c.ratio));
  const Scores q = score(flat, phong, quantized(ref, c.cells));
  std::cout << c.mesh << ": simplified to " << c.ratio << " flat " << s.flat << " phong " << s.phong
            << "; quantized on " << c.cells << " cells flat " << q.flat << " phong " << q.phong << "\n";
  EXPECT_LT(s.flat, q.flat) << "flat shading should hide the simplification better";
  EXPECT_GT(s.phong, q.phong) << "Phong shading should hide the quantization better";
}

INSTANTIATE_TEST_SUITE_P(SharedMeshes, AppearanceInversion,
                         ::testing::Values(Case{"lionstatue.obj", 0.5, 1024},
                                           Case{"armadillo.obj", 0.5, 384}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string name = info.param.mesh;
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
