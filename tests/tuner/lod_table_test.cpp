// LOD swap distances: level 0 at 0, never decreasing, consistent with the model at the swap.
#include "tuner/lod_table.h"

#include <gtest/gtest.h>

#include "tuner/demo_mesh.h"

namespace jt::tuner {
namespace {

TEST(LodTable, SwapDistancesAreMonotoneAndHoldTheBudget) {
  DemoMeshOptions d;
  d.subdivisions = 4;
  const Mesh mesh = make_demo_mesh(d);
  for (SwapCriterion criterion : {SwapCriterion::Cumulative, SwapCriterion::Step})
    for (std::optional<int> qp : {std::optional<int>(), std::optional<int>(11)}) {
      LodTableOptions o;
      o.criterion = criterion;
      o.qp = qp;
      const LodTable t = build_lod_table(mesh, o);
      ASSERT_GE(t.levels.size(), 4u);
      EXPECT_EQ(t.levels[0].swap_distance, 0.0);
      for (std::size_t i = 1; i < t.levels.size(); ++i) {
        const LodRow& r = t.levels[i];
        EXPECT_GE(r.swap_distance, t.levels[i - 1].swap_distance);
        EXPECT_LT(r.faces, t.levels[i - 1].faces);
        if (r.swap_distance > 0.0) {
          ASSERT_TRUE(r.jod_at_swap);
          // At its own swap distance the level is within its budget (up to the inverse's rounding).
          EXPECT_GE(*r.jod_at_swap, -r.budget - 1e-6) << "level " << i;
          ASSERT_TRUE(r.screen_fraction);
          EXPECT_LE(r.unity_transition_height, 1.0);
          EXPECT_GT(r.unreal_screen_size, r.unity_transition_height * 0.99);
        }
      }
      // The coarsest level needs distance: the demo mesh's 1/16 level is visibly different.
      EXPECT_GT(t.levels.back().swap_distance, 0.0);
    }
}

TEST(LodTable, QpAutoPicksAQpPerLevel) {
  DemoMeshOptions d;
  d.subdivisions = 4;
  LodTableOptions o;
  o.qp_auto = true;
  o.ratios = {1, 0.5, 0.25};
  const LodTable t = build_lod_table(make_demo_mesh(d), o);
  double previous = 0.0;
  for (const LodRow& r : t.levels) {
    EXPECT_GE(r.qp, 6);
    EXPECT_LE(r.qp, 16);
    EXPECT_GE(r.swap_distance, previous);
    previous = r.swap_distance;
  }
}

TEST(LodTable, BadOptions) {
  LodTableOptions o;
  o.threshold = 0.0;
  EXPECT_THROW(build_lod_table(make_demo_mesh(), o), std::runtime_error);
  EXPECT_THROW(parse_swap_criterion("linear"), std::runtime_error);
}

}  // namespace
}  // namespace jt::tuner
