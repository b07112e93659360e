// The rendered JOD (ColorVideoVDP on rendered views) as a scorer, as tune's check and inner loop, in
// `metric`, and as the target `calibrate` fits the geometric metrics to. Small meshes, 1-2 views and
// a few degrees of visual angle keep the images around 150 pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "codecs/draco_codec.h"
#include "core/mesh_writers.h"
#include "core/primitives.h"
#include "lod/simplify.h"
#include "support/gltf_test_assets.h"
#include "support/test_support.h"
#include "tuner/candidate_grid.h"
#include "tuner/rendered_scorer.h"
#include "tuner/tune.h"

namespace {

using nlohmann::json;

// The camera where a unit-radius object's bounding box spans 4 degrees (tune's runs below set the
// same visual angle through their viewing).
jt::tuner::RenderedOptions small_views(int views) {
  jt::tuner::RenderedOptions o;
  o.viewing.distance = o.viewing.distance_for_visual_angle(4, 1.0);
  o.views = views;
  return o;
}

json run_json(const std::vector<std::string>& args) {
  const jt::test::CliResult r = jt::test::run_jodtune(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? json::parse(r.out) : json();
}

TEST(RenderedScorer, IdenticalIsInvisibleAndCoarserIsWorse) {
  const jt::Mesh sphere = jt::make_icosphere(1.0, 4);
  const jt::tuner::RenderedScorer scorer(sphere, small_views(2));
  ASSERT_EQ(scorer.cameras().size(), 2u);
  const jt::tuner::RenderedScore same = scorer.score_mesh(sphere);
  ASSERT_EQ(same.view_cvvdp.size(), 2u);
  // Identical renders: ColorVideoVDP's top of scale (the raw value, which the tuner's clamp at 0 would
  // hide), on every view.
  for (double v : same.view_cvvdp) EXPECT_NEAR(v, 10.0, 1e-6);
  EXPECT_NEAR(same.jod, 0.0, 1e-6);

  jt::codecs::EncodeOptions e;
  e.qp = 5;
  const jt::Mesh coarse = jt::codecs::encode(jt::make_icosphere(1.0, 1), e).decoded;
  const jt::tuner::RenderedScore worse = scorer.score_mesh(coarse);
  EXPECT_LT(worse.jod, same.jod - 0.1);
  EXPECT_DOUBLE_EQ(worse.jod, worse.cvvdp_jod - 10.0);
  // The aggregate is the worst view.
  for (double v : worse.view_cvvdp) EXPECT_GE(v, worse.cvvdp_jod);
}

jt::tuner::TuneOptions small_tune() {
  jt::tuner::TuneOptions o;
  o.grid.ratios = {1, 0.25};
  o.grid.qps = {6, 9, 12};
  o.viewing.kind = jt::tuner::ViewingSpec::Kind::VisualAngle;
  o.viewing.visual_angle_deg = 4;
  o.rendered = small_views(1);
  return o;
}

TEST(RenderedTune, CheckAddsRenderedJodToChosenAndBaselines) {
  const jt::Mesh sphere = jt::make_icosphere(1.0, 3);
  jt::tuner::TuneOptions o = small_tune();
  o.grid.metric = jt::tuner::MetricChoice::Both;  // --check is for a geometric choice
  o.check_rendered = true;
  const jt::tuner::TuneRun run = jt::tuner::tune(sphere, o);
  const jt::tuner::TuneResult& r = run.result;
  ASSERT_TRUE(r.chosen);
  ASSERT_TRUE(r.candidates[*r.chosen].rendered);
  // A quantized candidate differs from the original, so ColorVideoVDP scores it below its top of
  // scale (the raw value: the tuner's JOD is clamped at 0).
  EXPECT_LT(r.candidates[*r.chosen].rendered->cvvdp_jod, 10.0);
  // The geometric JOD still decides.
  EXPECT_EQ(r.candidates[*r.chosen].judgement.decided_metric.rfind("cvvdp", 0), std::string::npos);
  for (const jt::tuner::Baseline& b : r.baselines) {
    EXPECT_TRUE(b.rendered_jod) << b.name;
    // The uncompressed baseline is the reference geometry: 0 by construction, and said to be unrendered.
    EXPECT_EQ(b.rendered, b.name != "uncompressed") << b.name;
  }
}

TEST(RenderedTune, MetricCvvdpDecidesOnAGeneratedMesh) {
  const jt::Mesh sphere = jt::make_icosphere(1.0, 3);
  jt::tuner::TuneOptions o = small_tune();
  EXPECT_EQ(o.grid.metric, jt::tuner::MetricChoice::Cvvdp);  // the default
  const jt::tuner::TuneRun run = jt::tuner::tune(sphere, o);
  const jt::tuner::TuneResult& r = run.result;
  ASSERT_TRUE(r.chosen);
  for (const auto& c : r.candidates) {
    ASSERT_TRUE(c.rendered);
    EXPECT_DOUBLE_EQ(c.judgement.jod, c.rendered->jod);
    EXPECT_EQ(c.judgement.decided_metric, "cvvdp");
    EXPECT_FALSE(std::isfinite(c.metrics.msdm2));
  }
  EXPECT_TRUE(r.within_budget);
  EXPECT_GE(r.candidates[*r.chosen].judgement.jod, -1.0);
}

TEST(RenderedCli, TuneCheckAndMetricCvvdpOnATexturedAsset) {
  const jt::test::TempDir dir;
  const jt::test::GltfAsset asset = jt::test::textured_grid(dir.path(), 8);
  const json check =
      run_json({"tune", asset.path.string(), "--check", "cvvdp", "--views", "1", "--visual-angle", "4",
                "--ratios", "1,0.5", "--qp", "6,10", "--json", "--best-effort"});
  ASSERT_TRUE(check.contains("chosen"));
  EXPECT_TRUE(check["chosen"].contains("rendered_jod"));
  EXPECT_TRUE(check["chosen"].contains("jod"));
  for (const json& b : check["baselines"]) {
    EXPECT_TRUE(b.contains("rendered_jod")) << b["name"];
    EXPECT_EQ(b.value("rendered", true), b["name"] != "uncompressed") << b["name"];
  }
  EXPECT_EQ(check["parameters"]["rendered"]["aggregate"], "worst view");

  const json tuned = run_json({"tune", asset.path.string(), "--metric", "cvvdp", "--views", "1",
                               "--visual-angle", "4", "--ratios", "1,0.5", "--qp", "6,10", "--json",
                               "--best-effort", "--out", dir.file("out.glb").string()});
  ASSERT_TRUE(tuned.contains("chosen"));
  EXPECT_EQ(tuned["chosen"]["decided_by"], "cvvdp");
  EXPECT_DOUBLE_EQ(tuned["chosen"]["jod"].get<double>(), tuned["chosen"]["rendered_jod"].get<double>());
  EXPECT_TRUE(tuned["chosen"]["msdm2"].is_null());

  // The written candidate against the original, rendered with its texture: what tune measured.
  const json metric = run_json({"metric", asset.path.string(), dir.file("out.glb").string(), "--metric",
                                "cvvdp", "--views", "1", "--visual-angle", "4", "--json"});
  ASSERT_EQ(metric["views"].size(), 1u);
  EXPECT_NEAR(metric["rendered_jod"].get<double>(), tuned["chosen"]["rendered_jod"].get<double>(), 0.05);
  const json same = run_json({"metric", asset.path.string(), asset.path.string(), "--metric", "cvvdp",
                              "--views", "2", "--visual-angle", "4", "--json"});
  EXPECT_EQ(same["views"].size(), 2u);
  EXPECT_GE(same["rendered_jod"].get<double>(), -0.05);
}

TEST(RenderedCli, MetricCvvdpOnMeshes) {
  const jt::test::TempDir dir;
  jt::save_obj(jt::make_icosphere(1.0, 3), dir.file("ref.obj").string());
  jt::save_obj(jt::make_icosphere(1.0, 1), dir.file("coarse.obj").string());
  const json j = run_json({"metric", dir.file("ref.obj").string(), dir.file("coarse.obj").string(),
                           "--metric", "cvvdp", "--views", "2", "--visual-angle", "4", "--json"});
  ASSERT_EQ(j["views"].size(), 2u);
  EXPECT_LT(j["rendered_jod"].get<double>(), -0.1);
  EXPECT_EQ(j["aggregate"], "worst view");
}

TEST(Calibrate, WritesParamsThatTuneReads) {
  const jt::test::TempDir dir;
  const std::filesystem::path meshes = dir.path() / "meshes";
  std::filesystem::create_directories(meshes);
  jt::save_obj(jt::make_icosphere(1.0, 3), (meshes / "sphere.obj").string());
  jt::save_obj(jt::make_torus(1.0, 0.35, 32, 16), (meshes / "torus.obj").string());
  const std::string params = dir.file("params.json").string();
  const json c =
      run_json({"calibrate", meshes.string(), "--out", params, "--views", "1", "--visual-angle", "4", "--qp",
                "5,7,10", "--ratios", "1,0.25", "--cv-dir", dir.file("cv").string(), "--json", "--quiet"});
  ASSERT_TRUE(std::filesystem::exists(params));
  EXPECT_TRUE(std::filesystem::exists(dir.file("cv") / "sphere.json"));
  EXPECT_EQ(c["params"].size(), 4u);
  EXPECT_TRUE(c["calibration"].contains("rmse_cross_validated"));
  EXPECT_EQ(c["rows"].size(), 12u);

  const json t = run_json({"tune", (meshes / "sphere.obj").string(), "--params", params, "--visual-angle",
                           "4", "--ratios", "1,0.25", "--qp", "6,9", "--json", "--best-effort"});
  EXPECT_EQ(t["parameters"]["params"], params);
  EXPECT_EQ(t["parameters"]["quantization_type"], "rendered_quantization");

  const std::string bad = dir.write("bad.json", "{\"format\": \"jodtune-params\", \"params\": 3}").string();
  const jt::test::CliResult r =
      jt::test::run_jodtune({"tune", (meshes / "sphere.obj").string(), "--params", bad, "--json"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(bad), std::string::npos);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace

// Candidates that decode to the same geometry are scored once: a two-triangle square's corners are
// the ends of the quantization range at every qp, so every qp draws the same picture. The first
// of them is rendered, the others take its judgement with their own bytes.
TEST(RenderedTune, CandidatesThatDecodeAlikeAreScoredOnce) {
  const jt::Mesh square = jt::make_grid_plane(1, 1.0);
  jt::tuner::TuneOptions o = small_tune();
  o.grid.ratios = {1};
  o.grid.qps = {8, 10, 12, 14, 16};
  o.search.mode = jt::tuner::SearchMode::Exhaustive;
  const jt::tuner::TuneRun run = jt::tuner::tune(square, o);
  const jt::tuner::CandidateGrid& grid = *run.grid;
  std::map<std::string, std::vector<std::size_t>> by_geometry;
  for (std::size_t q = 0; q < o.grid.qps.size(); ++q) {
    ASSERT_TRUE(grid.evaluated({0, q}));
    by_geometry[jt::tuner::geometry_digest(grid.encoded({0, q}))].push_back(q);
  }
  ASSERT_LT(by_geometry.size(), o.grid.qps.size()) << "no two qps decoded alike";
  std::size_t copies = 0;
  for (const auto& [digest, qps] : by_geometry) {
    const jt::tuner::CandidateRecord& first = grid.record({0, qps.front()});
    EXPECT_GT(first.seconds, 0.0);
    for (std::size_t k = 1; k < qps.size(); ++k) {
      const jt::tuner::CandidateRecord& r = grid.record({0, qps[k]});
      EXPECT_EQ(r.judgement.jod, first.judgement.jod);
      EXPECT_EQ(r.within_budget, first.within_budget);
      EXPECT_EQ(r.seconds, 0.0);  // not scored again
      EXPECT_EQ(r.qp, o.grid.qps[qps[k]]);
      ++copies;
    }
  }
  EXPECT_GT(copies, 0u);
}
