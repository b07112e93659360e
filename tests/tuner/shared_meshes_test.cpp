// Real meshes (../shared): smart search picks what exhaustive picks, and the choice is the
// cheapest within budget of the whole grid, with the rendered JOD (the default) and with the
// geometric metrics. The small meshes only, to keep the suite quick; the
// report lists the full-corpus comparison done with `jodtune tune-all`.
#include <gtest/gtest.h>

#include "core/mesh_io.h"
#include "support/test_support.h"
#include "tuner/tune.h"

namespace jt::tuner {
namespace {

TEST(TuneSharedMeshes, SmartPicksWhatExhaustivePicks) {
  JT_REQUIRE_SHARED();
  for (MetricChoice metric : {kDefaultMetric, MetricChoice::Both})
    for (const char* name : {"suzanne.obj", "spot.obj", "teapot.obj", "fandisk.obj"}) {
      SCOPED_TRACE(to_string(metric));
      const Mesh mesh = load_mesh((test::shared_dir() / "meshes" / name).string()).mesh;
      TuneOptions o;
      o.grid.metric = metric;
      o.rendered.views = 3;  // half the default's views: the search, not the view count, is under test
      o.search.mode = SearchMode::Exhaustive;
      const TuneRun full = tune(mesh, o);
      o.search.mode = SearchMode::Smart;
      const TuneRun smart = tune(mesh, o);
      ASSERT_EQ(full.result.within_budget, smart.result.within_budget) << name;
      ASSERT_TRUE(full.result.chosen && smart.result.chosen) << name;
      const CandidateRecord& a = smart.result.candidates[*smart.result.chosen];
      const CandidateRecord& b = full.result.candidates[*full.result.chosen];
      EXPECT_EQ(a.level, b.level) << name;
      EXPECT_EQ(a.qp, b.qp) << name;
      EXPECT_EQ(a.bytes, b.bytes) << name;
      for (const CandidateRecord& c : full.result.candidates) {
        if (c.within_budget) {
          EXPECT_GE(c.bytes, b.bytes) << name;
        }
      }
      EXPECT_LT(smart.result.candidates.size(), full.result.candidates.size()) << name;
    }
}

}  // namespace
}  // namespace jt::tuner
