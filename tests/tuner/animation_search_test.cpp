// The animation search end to end on the generated animated tube: the judged times come from the
// data, --animations keep writes every animation as read, --animations auto reduces the keys within
// the chosen tolerance and reports it.
#include "tuner/animation_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "codecs/animation_keys.h"
#include "core/gltf_asset.h"
#include "support/animated_test_assets.h"
#include "support/test_support.h"

namespace jt::tuner {
namespace {

TEST(AnimationSearch, JudgedTimesAreTheStartAndTheFarthestPoses) {
  const test::TempDir dir;
  const GltfAsset asset = read_gltf_asset(test::animated_tube(dir.path()).path.string());
  const std::vector<double> times = judged_times(asset, asset.animations[0]);
  ASSERT_EQ(times.size(), 3u);
  EXPECT_EQ(times[0], 0.0);
  // The ramp and the box's steps grow to the end: the last key is displaced most from rest.
  EXPECT_FLOAT_EQ(float(times[2]), 2.0f);
  EXPECT_GE(times[2] - times[1], 0.2 - 1e-6);  // a tenth of the clip apart
  EXPECT_GT(times[1], 0.0);
}

nlohmann::json tune_json(const std::string& input, const std::string& out, const char* mode) {
  const test::CliResult r = test::run_jodtune({"tune", input, "--animations", mode, "--out", out, "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(AnimationSearch, KeepWritesTheAnimationsAsRead) {
  const test::TempDir dir;
  const std::string input = test::animated_tube(dir.path()).path.string();
  const std::string out = dir.file("kept.glb").string();
  const nlohmann::json report = tune_json(input, out, "keep");
  const GltfAsset in = read_gltf_asset(input), back = read_gltf_asset(out);
  // The same animations, only the accessor indices renumbered by the writer's compaction.
  nlohmann::json x_anim = in.doc["animations"], y_anim = back.doc["animations"];
  for (nlohmann::json* doc : {&x_anim, &y_anim})
    for (auto& sampler : (*doc)[0]["samplers"]) sampler.erase("input"), sampler.erase("output");
  EXPECT_EQ(x_anim, y_anim);
  for (std::size_t s = 0; s < in.animations[0].samplers.size(); ++s) {
    const AnimationSampler& a = in.animations[0].samplers[s];
    const AnimationSampler& b = back.animations[0].samplers[s];
    EXPECT_EQ(a.times, b.times);
    EXPECT_EQ(a.values, b.values);
    nlohmann::json x = in.doc["accessors"][a.output], y = back.doc["accessors"][b.output];
    x.erase("bufferView");
    y.erase("bufferView");
    EXPECT_EQ(x, y);
  }
  EXPECT_EQ(animation_bytes(back), animation_bytes(in));
  const nlohmann::json& asset = report["asset"];
  EXPECT_EQ(asset["animation_bytes_out"], asset["animation_bytes_in"]);
  ASSERT_EQ(asset["animations"].size(), 1u);
  EXPECT_EQ(asset["animations"][0]["keys_out"], asset["animations"][0]["keys_in"]);
  EXPECT_TRUE(asset["animations"][0]["tolerance"].is_null());
  EXPECT_EQ(asset["animations"][0]["encoding"], "float");
}

TEST(AnimationSearch, AutoReducesWithinTheChosenTolerance) {
  const test::TempDir dir;
  const std::string input = test::animated_tube(dir.path()).path.string();
  const std::string out = dir.file("auto.glb").string();
  const nlohmann::json report = tune_json(input, out, "auto");
  const nlohmann::json& a = report["asset"]["animations"].at(0);
  EXPECT_EQ(a["name"], "wave");
  EXPECT_EQ(a["channels"], 4);
  EXPECT_EQ(a["keys_in"], 4 * test::kAnimatedTubeKeys);
  EXPECT_LT(a["keys_out"].get<int>(), a["keys_in"].get<int>());
  EXPECT_LT(a["bytes_out"].get<int>(), a["bytes_in"].get<int>());
  EXPECT_GE(a["judged_times"].size(), 3u);  // the fixed three, and the choice's farthest pose
  ASSERT_TRUE(a["tolerance"].is_object()) << a.dump();
  EXPECT_EQ(a["encoding"], "meshopt");
  const nlohmann::json& search = report["asset"]["animation_search"];
  EXPECT_GE(search["rendered_jod"].get<double>(), -1.0);
  EXPECT_LT(search["file_bytes"].get<int>(), search["keep_file_bytes"].get<int>());

  const GltfAsset in = read_gltf_asset(input), back = read_gltf_asset(out);
  EXPECT_NE(back.doc["extensionsRequired"].dump().find("EXT_meshopt_compression"), std::string::npos);
  const double rotation = a["tolerance"]["rotation_degrees"].get<double>() * M_PI / 180.0;
  const double translation = a["tolerance"]["translation"].get<double>();  // the nodes' parents are unscaled
  const double scale = a["tolerance"]["scale"].get<double>();
  for (std::size_t s = 0; s < in.animations[0].samplers.size(); ++s) {
    const AnimationSampler& x = in.animations[0].samplers[s];
    const AnimationSampler& y = back.animations[0].samplers[s];
    const double bound = *x.path == AnimationPath::Rotation ? rotation
                         : *x.path == AnimationPath::Scale  ? scale
                                                            : translation;
    EXPECT_LE(codecs::curve_error(x, *x.path, y.times, y.values, 30), bound) << "sampler " << s;
  }
}

}  // namespace
}  // namespace jt::tuner

namespace jt::tuner {
namespace {

TEST(AnimationSearch, TuneRefusesHostileSamplersInOneLine) {
  const test::TempDir dir;
  const auto path =
      test::edited_animated_tube(dir.path(), "short_output.glb", [](nlohmann::json& doc, std::string&) {
        // The ramp's output claims one element fewer than its input has keys.
        const std::size_t out = doc["animations"][0]["samplers"][1]["output"].get<std::size_t>();
        doc["accessors"][out]["count"] = test::kAnimatedTubeKeys - 1;
      });
  const std::string out = dir.file("never.glb").string();
  const test::CliResult r = test::run_jodtune({"tune", path.string(), "--out", out});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find(path.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sampler 1"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace jt::tuner
