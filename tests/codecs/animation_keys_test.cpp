// Keyframe reduction and animation candidates: never past the bound on dense sampling, a linear
// ramp down to its ends, constant tracks to one key, STEP keys kept where the value changes; and the
// writer's round trip of replaced samplers (floats and EXT_meshopt_compression).
#include "codecs/animation_keys.h"

#include <gtest/gtest.h>

#include <cmath>

#include "codecs/animation_candidates.h"
#include "core/gltf_asset.h"
#include "core/gltf_writer.h"
#include "support/animated_test_assets.h"
#include "support/test_support.h"

namespace jt::codecs {
namespace {

const GltfAsset& tube() {
  static const test::TempDir dir;
  static const GltfAsset asset = read_gltf_asset(test::animated_tube(dir.path()).path.string());
  return asset;
}

const AnimationSampler& sampler(int s) { return tube().animations.at(0).samplers.at(s); }

TEST(AnimationKeys, LinearRampKeepsItsEnds) {
  const AnimationSampler& ramp = sampler(1);
  const ReducedKeys r = reduce_keys(ramp, AnimationPath::Translation, ramp.values, 1e-5);
  ASSERT_EQ(r.kept.size(), 2u);
  EXPECT_EQ(r.kept[0], 0u);
  EXPECT_EQ(r.kept[1], ramp.keys() - 1);
  EXPECT_LE(curve_error(ramp, AnimationPath::Translation, r.times, r.values, 20), 1e-5);
}

TEST(AnimationKeys, ConstantTrackKeepsOneKey) {
  const AnimationSampler& constant = sampler(2);
  const ReducedKeys r = reduce_keys(constant, AnimationPath::Scale, constant.values, 1e-6);
  EXPECT_EQ(r.kept.size(), 1u);
  EXPECT_EQ(r.max_error, 0.0);
}

TEST(AnimationKeys, StepKeepsTheChanges) {
  const AnimationSampler& steps = sampler(3);
  const ReducedKeys r = reduce_keys(steps, AnimationPath::Translation, steps.values, 1e-4);
  EXPECT_EQ(r.kept, (std::vector<std::size_t>{0, 30, 60, 90, 120}));
  EXPECT_EQ(curve_error(steps, AnimationPath::Translation, r.times, r.values, 20), 0.0);
}

TEST(AnimationKeys, RotationNeverPastTheBoundOnDenseSampling) {
  const AnimationSampler& wave = sampler(0);
  for (double degrees : {0.01, 0.1, 1.0, 5.0}) {
    const double bound = degrees * M_PI / 180;
    const ReducedKeys r = reduce_keys(wave, AnimationPath::Rotation, wave.values, bound);
    EXPECT_LT(r.kept.size(), wave.keys()) << degrees;
    EXPECT_GT(r.kept.size(), 2u) << degrees;  // a sine is not a line
    EXPECT_LE(curve_error(wave, AnimationPath::Rotation, r.times, r.values, 50), bound) << degrees;
  }
  // Looser bounds keep fewer keys.
  const auto fine = reduce_keys(wave, AnimationPath::Rotation, wave.values, 0.1 * M_PI / 180).kept.size();
  const auto coarse = reduce_keys(wave, AnimationPath::Rotation, wave.values, 2.0 * M_PI / 180).kept.size();
  EXPECT_LT(coarse, fine);
}

TEST(AnimationKeys, RotationErrorIsTheAngleBetween) {
  const float h = float(std::sin(0.5 * 0.1)), c = float(std::cos(0.5 * 0.1));
  const float a[4] = {0, 0, 0, 1}, b[4] = {0, 0, h, c}, minus_b[4] = {0, 0, -h, -c};
  EXPECT_NEAR(value_error(AnimationPath::Rotation, a, b, 4), 0.1, 1e-6);
  EXPECT_NEAR(value_error(AnimationPath::Rotation, a, minus_b, 4), 0.1, 1e-6);
}

// Every replaced sampler of a candidate, densely sampled, within its bound.
void expect_within_bounds(const AnimationCandidate& c, const AssetAnimation& original) {
  for (std::size_t s = 0; s < original.samplers.size(); ++s) {
    const SamplerOutcome& o = c.outcomes[0][s];
    if (!o.replaced) continue;
    const AnimationSampler& in = original.samplers[s];
    EXPECT_LE(curve_error(in, *in.path, c.decoded[0].samplers[s].times, c.decoded[0].samplers[s].values, 30),
              o.bound)
        << "sampler " << s;
  }
}

TEST(AnimationCandidates, MeshoptAndFloatCandidatesStayWithinTheirBounds) {
  for (const AnimationTolerance& t : animation_ladder(2.0)) {
    for (AnimationEncoding e : {AnimationEncoding::Float, AnimationEncoding::Meshopt}) {
      const AnimationCandidate c = animation_candidate(tube(), t, e);
      expect_within_bounds(c, tube().animations[0]);
      EXPECT_EQ(c.outcomes[0][1].keys_out, 2u);  // the ramp
      EXPECT_TRUE(c.outcomes[0][2].replaced);    // the constant scale ...
      EXPECT_LE(c.outcomes[0][2].keys_out, 2u);  // ... one key (two if the clip's end needs it)
    }
  }
}

// Reads the written file back and compares every sampler's curve with the original's.
TEST(AnimationCandidates, WriterRoundTripKeepsThePosesWithinTheBound) {
  const test::TempDir dir;
  const GltfAsset& in = tube();
  for (AnimationEncoding e : {AnimationEncoding::Float, AnimationEncoding::Meshopt}) {
    const AnimationCandidate c = animation_candidate(in, animation_ladder(2.0)[3], e);
    ASSERT_TRUE(c.any_replaced());
    const std::string path =
        dir.file(std::string("round_trip_") + animation_encoding_name(e) + ".glb").string();
    write_asset(in, AssetReplacements(in.primitives.size()), path, {}, c.slots());
    const GltfAsset back = read_gltf_asset(path);
    ASSERT_EQ(back.animations.size(), 1u);
    const bool meshopt = back.doc.value("extensionsRequired", nlohmann::json::array())
                             .dump()
                             .find("EXT_meshopt_compression") != std::string::npos;
    EXPECT_EQ(meshopt, e == AnimationEncoding::Meshopt);
    for (std::size_t s = 0; s < in.animations[0].samplers.size(); ++s) {
      const AnimationSampler& a = in.animations[0].samplers[s];
      const AnimationSampler& b = back.animations[0].samplers[s];
      EXPECT_EQ(b.keys(), c.outcomes[0][s].keys_out);
      const double bound = c.outcomes[0][s].replaced ? c.outcomes[0][s].bound : 0.0;
      EXPECT_LE(curve_error(a, *a.path, b.times, b.values, 30), bound + 1e-7) << "sampler " << s;
    }
    EXPECT_LT(back.input_bytes, in.input_bytes);
  }
}

TEST(AnimationCandidates, WithoutReplacementsTheAnimationsAreByteIdentical) {
  const test::TempDir dir;
  const GltfAsset& in = tube();
  const std::string path = dir.file("kept.glb").string();
  write_asset(in, AssetReplacements(in.primitives.size()), path);
  const GltfAsset back = read_gltf_asset(path);
  ASSERT_EQ(back.animations.size(), in.animations.size());
  EXPECT_EQ(back.doc["animations"], in.doc["animations"]);
  for (std::size_t s = 0; s < in.animations[0].samplers.size(); ++s) {
    const AnimationSampler& a = in.animations[0].samplers[s];
    const AnimationSampler& b = back.animations[0].samplers[s];
    for (auto [x, y] : {std::pair{a.input, b.input}, std::pair{a.output, b.output}}) {
      EXPECT_EQ(back.doc["accessors"][y], in.doc["accessors"][x]);
    }
    EXPECT_EQ(a.times, b.times);
    EXPECT_EQ(a.values, b.values);
  }
  EXPECT_EQ(animation_bytes(back), animation_bytes(in));
}

}  // namespace
}  // namespace jt::codecs
