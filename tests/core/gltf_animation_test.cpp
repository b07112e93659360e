// Animations read and evaluated (glTF 2.0 §3.11, Appendix C), against closed forms, and the hostile
// sampler data the reader refuses.
#include "core/gltf_animation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>

#include "core/gltf_asset.h"
#include "core/gltf_skin.h"
#include "core/mesh_io.h"
#include "support/animated_test_assets.h"
#include "support/test_support.h"

namespace jt {
namespace {

AnimationSampler two_keys(Interpolation mode, int components, std::vector<float> values) {
  AnimationSampler s;
  s.interpolation = mode;
  s.components = components;
  s.times = {1.0f, 3.0f};
  s.values = std::move(values);
  return s;
}

TEST(GltfAnimation, SlerpMidpointIsHalfTheTurn) {
  const float h = float(std::sin(M_PI / 4)), c = float(std::cos(M_PI / 4));
  const AnimationSampler s =
      two_keys(Interpolation::Linear, 4, {0, 0, 0, 1, 0, 0, h, c});  // 0 and 90 deg about z
  float q[4];
  sample(s, AnimationPath::Rotation, 2.0, q);
  EXPECT_NEAR(q[2], std::sin(M_PI / 8), 1e-6);
  EXPECT_NEAR(q[3], std::cos(M_PI / 8), 1e-6);
  sample(s, AnimationPath::Rotation, 1.5, q);  // a quarter of the way: 22.5 degrees
  EXPECT_NEAR(2 * std::atan2(q[2], q[3]) * 180 / M_PI, 22.5, 1e-4);
}

TEST(GltfAnimation, SlerpTakesTheShorterWay) {
  // -q is the same rotation as q: from identity to -(90 deg about z) still turns 90 degrees, not 270.
  const float h = float(std::sin(M_PI / 4)), c = float(std::cos(M_PI / 4));
  const AnimationSampler s = two_keys(Interpolation::Linear, 4, {0, 0, 0, 1, 0, 0, -h, -c});
  float q[4];
  sample(s, AnimationPath::Rotation, 2.0, q);
  EXPECT_NEAR(std::abs(2 * std::atan2(std::abs(q[2]), std::abs(q[3])) * 180 / M_PI), 45.0, 1e-4);
}

TEST(GltfAnimation, LinearStepAndClamping) {
  const AnimationSampler linear = two_keys(Interpolation::Linear, 3, {0, 0, 0, 4, 2, -2});
  float v[3];
  sample(linear, AnimationPath::Translation, 1.5, v);
  EXPECT_FLOAT_EQ(v[0], 1.0f);
  EXPECT_FLOAT_EQ(v[2], -0.5f);
  sample(linear, AnimationPath::Translation, -10, v);  // before the first key: the first value
  EXPECT_FLOAT_EQ(v[0], 0.0f);
  sample(linear, AnimationPath::Translation, 10, v);  // after the last: the last
  EXPECT_FLOAT_EQ(v[1], 2.0f);
  const AnimationSampler step = two_keys(Interpolation::Step, 3, {0, 0, 0, 4, 2, -2});
  sample(step, AnimationPath::Translation, 2.999, v);
  EXPECT_FLOAT_EQ(v[0], 0.0f);
  sample(step, AnimationPath::Translation, 3.0, v);
  EXPECT_FLOAT_EQ(v[0], 4.0f);
}

TEST(GltfAnimation, CubicSplineMeetsItsValuesAndTangents) {
  // Per key: in-tangent, value, out-tangent (scalars as VEC3 x). Key 0: value 1, out-tangent 2;
  // key 1: in-tangent -3, value 5. Interval length 2.
  const AnimationSampler s =
      two_keys(Interpolation::CubicSpline, 3, {9, 0, 0, 1, 0, 0, 2, 0, 0, -3, 0, 0, 5, 0, 0, 9, 0, 0});
  float v[3], w[3];
  sample(s, AnimationPath::Translation, 1.0, v);
  EXPECT_FLOAT_EQ(v[0], 1.0f);
  sample(s, AnimationPath::Translation, 3.0, v);
  EXPECT_FLOAT_EQ(v[0], 5.0f);
  // Derivative in time at the ends: the out-tangent of key 0 and the in-tangent of key 1.
  const double e = 1e-3;
  sample(s, AnimationPath::Translation, 1.0, v);
  sample(s, AnimationPath::Translation, 1.0 + e, w);
  EXPECT_NEAR((w[0] - v[0]) / e, 2.0, 1e-2);
  sample(s, AnimationPath::Translation, 3.0 - e, v);
  sample(s, AnimationPath::Translation, 3.0, w);
  EXPECT_NEAR((w[0] - v[0]) / e, -3.0, 1e-2);
  // Hermite midpoint: (v0 + v1)/2 + td (b0 - a1)/8 = 3 + 2 * 5 / 8.
  sample(s, AnimationPath::Translation, 2.0, v);
  EXPECT_NEAR(v[0], 3.0 + 2.0 * 5.0 / 8.0, 1e-5);
}

TEST(GltfAnimation, ReadsTheAnimatedTubeAndPosesItsNodes) {
  const test::TempDir dir;
  const GltfAsset asset = read_gltf_asset(test::animated_tube(dir.path()).path.string());
  ASSERT_EQ(asset.animations.size(), 1u);
  const AssetAnimation& a = asset.animations[0];
  EXPECT_EQ(a.name, "wave");
  EXPECT_TRUE(a.reason.empty());
  ASSERT_EQ(a.samplers.size(), 4u);
  ASSERT_EQ(a.channels.size(), 4u);
  EXPECT_EQ(a.samplers[0].keys(), std::size_t(test::kAnimatedTubeKeys));
  EXPECT_EQ(*a.samplers[0].path, AnimationPath::Rotation);
  EXPECT_EQ(a.samplers[3].interpolation, Interpolation::Step);
  EXPECT_FLOAT_EQ(a.end, 2.0f);
  EXPECT_GT(animation_bytes(asset), std::size_t(test::kAnimatedTubeKeys) * 4 * (1 + 4 + 3 + 3 + 3) - 1);

  // At t = 0.5 joint1 turns 70 degrees about z, joint0 moves to x = 0.125, the box is one step up.
  const std::vector<NodeTrs> rest = rest_trs(asset);
  const std::vector<Eigen::Matrix4d> locals = animated_locals(asset, rest, a, 0.5);
  const Eigen::Matrix3d r = locals[3].topLeftCorner<3, 3>();
  EXPECT_NEAR(std::atan2(r(1, 0), r(0, 0)) * 180 / M_PI, 70.0, 1e-3);
  EXPECT_NEAR(locals[3](1, 3), 1.0, 1e-9);  // its translation is not animated
  EXPECT_NEAR(locals[2](0, 3), 0.125, 1e-6);
  EXPECT_NEAR(locals[5](1, 3), 0.75, 1e-6);
  // The node worlds at that pose place joint2 where joint1's turn takes it.
  const std::vector<Eigen::Matrix4d> worlds = node_world_transforms(asset, locals);
  EXPECT_NEAR(worlds[4](0, 3), 0.125 - std::sin(70 * M_PI / 180), 1e-5);
  EXPECT_NEAR(worlds[4](1, 3), 1.0 + std::cos(70 * M_PI / 180), 1e-5);
}

// Hostile sampler data: each must be one MeshIoError naming the file.
void expect_refused(const std::string& name, void (*edit)(nlohmann::json&, std::string&), const char* says) {
  const test::TempDir dir;
  const auto path = test::edited_animated_tube(dir.path(), name, edit);
  try {
    read_gltf_asset(path.string());
    ADD_FAILURE() << name << " was read";
  } catch (const MeshIoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find(says), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

std::size_t sampler_accessor(const nlohmann::json& doc, int sampler, const char* which) {
  return doc["animations"][0]["samplers"][sampler][which].get<std::size_t>();
}

// Where accessor a's element i starts in the binary chunk.
std::size_t element_offset(const nlohmann::json& doc, std::size_t a, std::size_t bytes_per_element,
                           std::size_t i) {
  const nlohmann::json& acc = doc["accessors"][a];
  return doc["bufferViews"][acc["bufferView"].get<std::size_t>()].value("byteOffset", std::size_t(0)) +
         acc.value("byteOffset", std::size_t(0)) + i * bytes_per_element;
}

TEST(GltfAnimation, HostileSamplersAreRefused) {
  expect_refused(
      "counts.glb",
      [](nlohmann::json& doc, std::string&) {
        doc["accessors"][sampler_accessor(doc, 1, "output")]["count"] = test::kAnimatedTubeKeys - 1;
      },
      "elements for");
  expect_refused(
      "not_increasing.glb",
      [](nlohmann::json& doc, std::string& bin) {
        const float later = 5.0f;
        std::memcpy(&bin[element_offset(doc, sampler_accessor(doc, 0, "input"), 4, 10)], &later, 4);
      },
      "not strictly increasing");
  expect_refused(
      "nan.glb",
      [](nlohmann::json& doc, std::string& bin) {
        const float nan = std::nanf("");
        std::memcpy(&bin[element_offset(doc, sampler_accessor(doc, 2, "output"), 12, 7)], &nan, 4);
      },
      "not finite");
  expect_refused(
      "bad_path.glb",
      [](nlohmann::json& doc, std::string&) {
        doc["animations"][0]["channels"][0]["target"]["path"] = "colour";
      },
      "is not one glTF defines");
  expect_refused(
      "bad_sampler.glb",
      [](nlohmann::json& doc, std::string&) { doc["animations"][0]["channels"][1]["sampler"] = 9; },
      "sampler");
  expect_refused(
      "int_input.glb",
      [](nlohmann::json& doc, std::string&) {
        doc["accessors"][sampler_accessor(doc, 0, "input")]["componentType"] = 5125;
      },
      "not a float SCALAR");
  expect_refused(
      "rotation_vec3.glb",
      [](nlohmann::json& doc, std::string&) {
        doc["animations"][0]["channels"][1]["target"]["path"] = "rotation";  // a VEC3 output
      },
      "rotation output is not VEC4");
}

}  // namespace
}  // namespace jt
