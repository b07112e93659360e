// The attribute plan on generated assets: skin weights held to the skinned displacement they cause
// (at the rest pose, at a given pose, and with any one joint bent), TEXCOORD_1 by the texture that
// reads it, and the plan as meshopt's bits.
#include "tuner/attribute_plan.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "codecs/attribute_bits.h"
#include "codecs/attribute_round_trip.h"
#include "codecs/draco_primitive_codec.h"
#include "codecs/meshopt_primitive_codec.h"
#include "codecs/skin_weight_error.h"
#include "core/gltf_skin.h"
#include "support/gltf_test_assets.h"
#include "support/test_support.h"
#include "tuner/position_grid.h"

namespace {

using jt::PrimitiveGeometry;
using jt::VertexAttribute;
using jt::tuner::AttributeChoice;

const AttributeChoice& entry(const jt::tuner::PrimitivePlan& plan, const std::string& semantic) {
  for (const AttributeChoice& c : plan)
    if (c.semantic == semantic) return c;
  throw std::runtime_error("no plan entry for " + semantic);
}

// The rest pose with node `node` turned by `deg` about `axis` in its own frame.
jt::SkinPose bent(const jt::GltfAsset& asset, std::size_t node, double deg, const Eigen::Vector3d& axis) {
  std::vector<Eigen::Matrix4d> locals;
  for (const jt::AssetNode& n : asset.nodes) locals.push_back(n.local);
  Eigen::Matrix4d turn = Eigen::Matrix4d::Identity();
  turn.topLeftCorner<3, 3>() = Eigen::AngleAxisd(deg * M_PI / 180.0, axis.normalized()).toRotationMatrix();
  locals[node] = locals[node] * turn;
  return jt::skin_pose(asset, jt::node_world_transforms(asset, locals));
}

// `g` with its WEIGHTS_0 replaced.
PrimitiveGeometry with_weights(PrimitiveGeometry g, const VertexAttribute& w) {
  *g.find("WEIGHTS_0") = w;
  return g;
}

// The largest distance between where core's skinning draws `a` and `b` (same vertices) at `pose`.
double drawn_apart(const PrimitiveGeometry& a, const PrimitiveGeometry& b, const jt::MeshInstance& inst,
                   const jt::SkinPose& pose) {
  const std::vector<Eigen::Vector3d> pa = jt::world_positions(a, inst, pose, "a"),
                                     pb = jt::world_positions(b, inst, pose, "b");
  double worst = 0.0;
  for (std::size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, (pa[i] - pb[i]).norm());
  return worst;
}

// Draco's WEIGHTS_0 at `bits` as the whole primitive's stream decodes it (sequential: input order).
VertexAttribute draco_weights(const PrimitiveGeometry& g, int bits) {
  jt::codecs::PrimitiveBits b;
  b.speed = 10;
  b.position = 0;
  b.per_semantic = {{"WEIGHTS_0", bits}};
  const PrimitiveGeometry out = jt::codecs::encode_primitive(g, b).decoded;
  EXPECT_EQ(out.num_vertices(), g.num_vertices());
  return *out.find("WEIGHTS_0");
}

VertexAttribute meshopt_weights(const PrimitiveGeometry& g, int bits) {
  jt::codecs::MeshoptBits b;
  b.reorder = false;
  b.weights = bits;
  return *jt::codecs::encode_meshopt_primitive(g, b).decoded.find("WEIGHTS_0");
}

// The skinned strip with its blended weights moved off multiples of 0.25 (which Draco happens to
// decode exactly at even bits), each pair still summing to 1.
PrimitiveGeometry irregular_weights(PrimitiveGeometry g) {
  VertexAttribute& w = *g.find("WEIGHTS_0");
  for (std::size_t i = 0; i < w.count(); ++i) {
    float* v = w.values.data() + 4 * i;
    if (v[0] > 0 && v[1] > 0) {
      v[0] = std::clamp(v[0] + 0.0137f * float(i % 7) - 0.04f, 0.05f, 0.95f);
      v[1] = 1.0f - v[0];
    }
  }
  return g;
}

struct Strip {
  jt::test::TempDir dir;
  jt::GltfAsset asset = jt::read_gltf_asset(jt::test::skinned_strip(dir.path()).path.string());
  std::vector<PrimitiveGeometry> inputs = {irregular_weights(asset.primitives[0].geometry)};
  const PrimitiveGeometry& g = inputs[0];
  // Half the grid step at qp 16 over the strip's largest side.
  double bound = jt::tuner::plan_position_grid(asset, inputs).world_side / 65535.0 / 2.0;
};

// At the given poses alone (no bends): the rest pose of the strip is its bind pose, where weights
// do not show; the joint bent by 45 degrees shows them, and the bits are the fewest that keep the
// displacement core's skinning draws within half a qp 16 step, for both codecs.
TEST(AttributePlan, WeightBitsHoldTheSkinnedDisplacementAtTheGivenPoses) {
  Strip s;
  jt::tuner::AttributeRules rules;
  rules.weights_bend_deg = 0.0;
  const jt::SkinPose rest = jt::rest_pose(s.asset), pose = bent(s.asset, 2, 45.0, {0, 0, 1});
  const jt::tuner::PrimitivePlan at_rest =
      jt::tuner::plan_attribute_bits(s.asset, s.inputs, jt::codecs::EncodeOptions{}, rules, {rest})[0];
  EXPECT_EQ(entry(at_rest, "WEIGHTS_0").bits, 0) << entry(at_rest, "WEIGHTS_0").rule;
  EXPECT_EQ(entry(at_rest, "WEIGHTS_0").meshopt.bits, 0);

  const AttributeChoice w = entry(
      jt::tuner::plan_attribute_bits(s.asset, s.inputs, jt::codecs::EncodeOptions{}, rules, {rest, pose})[0],
      "WEIGHTS_0");
  EXPECT_EQ(w.unit, "units");
  ASSERT_GT(w.bits, 1) << w.rule;
  EXPECT_LE(w.max_error, s.bound);
  const jt::MeshInstance& inst = s.asset.instances[0];
  const PrimitiveGeometry draco = with_weights(s.g, draco_weights(s.g, w.bits));
  EXPECT_LE(drawn_apart(s.g, draco, inst, rest), s.bound * 1e-3);  // the bind pose: no weight shows
  EXPECT_LE(drawn_apart(s.g, draco, inst, pose), s.bound * (1 + 1e-9));
  EXPECT_NEAR(drawn_apart(s.g, draco, inst, pose), w.max_error, s.bound * 1e-6);
  EXPECT_GT(drawn_apart(s.g, with_weights(s.g, draco_weights(s.g, w.bits - 1)), inst, pose), s.bound);

  ASSERT_GT(w.meshopt.bits, 1);
  EXPECT_LE(drawn_apart(s.g, with_weights(s.g, meshopt_weights(s.g, w.meshopt.bits)), inst, pose),
            s.bound * (1 + 1e-9));
  EXPECT_GT(drawn_apart(s.g, with_weights(s.g, meshopt_weights(s.g, w.meshopt.bits - 1)), inst, pose),
            s.bound);
}

// Decoded weights need not sum to 1; they are drawn divided by their sum, as three.js's
// normalizeSkinWeights does, so weights scaled as a whole move nothing, and the error the rule
// measures is the one core's skinning draws.
TEST(AttributePlan, DecodedWeightsAreRenormalizedBeforeTheyAreJudged) {
  Strip s;
  const jt::SkinPose pose = bent(s.asset, 2, 45.0, {0, 0, 1});
  const jt::codecs::SkinnedWeightError meter(s.g, {{&pose.joints[0], {}, {}, Eigen::Matrix4d::Identity()}},
                                             0.0, "strip");
  VertexAttribute doubled = *s.g.find("WEIGHTS_0"), skewed = doubled;
  for (float& v : doubled.values) v *= 2.0f;
  EXPECT_LE(meter.worst({doubled}), 1e-12);
  EXPECT_LE(drawn_apart(s.g, with_weights(s.g, doubled), s.asset.instances[0], pose), 1e-12);
  // Slot k scaled by 1 + k / 10: the sums are off 1 and the blend moves.
  for (std::size_t i = 0; i < skewed.values.size(); ++i) skewed.values[i] *= 1.0f + 0.1f * float(i % 4);
  const double moved = drawn_apart(s.g, with_weights(s.g, skewed), s.asset.instances[0], pose);
  EXPECT_GT(moved, 1e-3);
  EXPECT_NEAR(meter.worst({skewed}), moved, 1e-12);
  const VertexAttribute decoded = draco_weights(s.g, 7);
  EXPECT_NEAR(meter.worst({decoded}),
              drawn_apart(s.g, with_weights(s.g, decoded), s.asset.instances[0], pose), 1e-12);
}

// With bends (the default), the rest pose alone judges the weights: no single joint turned by up
// to 90 degrees about any axis moves a vertex further than the bound says, and turning it about
// the axis perpendicular to the strip reaches the bound.
TEST(AttributePlan, BendsBoundWhatAnyOneJointTurnDoes) {
  Strip s;
  const jt::tuner::PrimitivePlan plan = jt::tuner::plan_attribute_bits(
      s.asset, s.inputs, jt::codecs::EncodeOptions{}, jt::tuner::AttributeRules{})[0];
  const AttributeChoice& w = entry(plan, "WEIGHTS_0");
  ASSERT_GT(w.bits, 1) << w.rule;
  EXPECT_LE(w.max_error, s.bound);
  const PrimitiveGeometry coarse = with_weights(s.g, draco_weights(s.g, 6));
  const jt::SkinPose rest = jt::rest_pose(s.asset);
  jt::codecs::SkinPalette palette{&rest.joints[0], {-1, 0, 1}, {}, Eigen::Matrix4d::Identity()};
  for (std::size_t k = 0; k < 3; ++k)
    palette.origins.push_back(s.asset.nodes[s.asset.skins[0].joints[k]].world.topRightCorner<3, 1>());
  const double bound =
      jt::codecs::SkinnedWeightError(s.g, {palette}, 90.0, "strip").worst({*coarse.find("WEIGHTS_0")});
  double reached = 0.0;
  for (std::size_t node : {1, 2, 3})
    for (const Eigen::Vector3d& axis :
         {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 1)})
      for (double deg : {30.0, 90.0}) {
        const double d = drawn_apart(s.g, coarse, s.asset.instances[0], bent(s.asset, node, deg, axis));
        EXPECT_LE(d, bound * (1 + 1e-9)) << node << " " << deg;
        reached = std::max(reached, d);
      }
  EXPECT_GT(reached, 0.999 * bound);
}

// TEXCOORD_1 takes its bits from the texture that reads it (occlusionTexture with texCoord 1: the
// 64-texel checker at KHR_texture_transform's scale 0.5), TEXCOORD_0, which no texture reads, the
// default; meshopt's bits are its own, measured on its decoded values.
TEST(AttributePlan, SecondUvSetFollowsTheTextureThatReadsIt) {
  jt::test::TempDir dir;
  const jt::GltfAsset asset = jt::read_gltf_asset(jt::test::occlusion_material(dir.path()).path.string());
  std::vector<PrimitiveGeometry> inputs;
  for (const jt::AssetPrimitive& p : asset.primitives) inputs.push_back(p.geometry);
  const jt::tuner::PrimitivePlan plan = jt::tuner::plan_attribute_bits(
      asset, inputs, jt::codecs::EncodeOptions{}, jt::tuner::AttributeRules{})[0];
  const VertexAttribute& uv1 = *inputs[0].find("TEXCOORD_1");
  const AttributeChoice& t1 = entry(plan, "TEXCOORD_1");
  EXPECT_EQ(t1.unit, "texels");
  EXPECT_EQ(t1.bits, jt::codecs::texcoord_bits_for(jt::codecs::uv_range(uv1), 32.0)) << t1.rule;
  EXPECT_LE(t1.max_error, 0.5);
  EXPECT_EQ(entry(plan, "TEXCOORD_0").bits, 12) << entry(plan, "TEXCOORD_0").rule;
  EXPECT_EQ(entry(plan, "TEXCOORD_0").unit, "uv units");

  auto texel_error = [&](int bits) {
    jt::codecs::MeshoptBits b;
    b.texcoord = bits;
    const VertexAttribute d = jt::codecs::meshopt_round_trip(uv1, b);
    double worst = 0;
    for (std::size_t i = 0; i < d.values.size(); ++i)
      worst = std::max(worst, std::fabs(double(d.values[i]) - uv1.values[i]));
    return worst * 32.0;
  };
  EXPECT_LE(texel_error(t1.meshopt.bits), 0.5);
  EXPECT_DOUBLE_EQ(texel_error(t1.meshopt.bits), t1.meshopt.max_error);
  EXPECT_GT(texel_error(t1.meshopt.bits - 1), 0.5);
}

TEST(AttributePlan, MeshoptBitsTakeEachKindsFinestSetting) {
  auto choice = [](const char* semantic, int draco, int meshopt) {
    AttributeChoice c;
    c.semantic = semantic;
    c.bits = draco;
    c.meshopt = {meshopt, 0.0};
    return c;
  };
  const jt::tuner::PrimitivePlan plan = {choice("NORMAL", 9, 10),     choice("TANGENT", 8, 7),
                                         choice("TEXCOORD_0", 9, 11), choice("TEXCOORD_1", 12, 13),
                                         choice("COLOR_0", 10, 12),   choice("JOINTS_0", 0, 0),
                                         choice("WEIGHTS_0", 14, 12), choice("_CUSTOM", 0, 0)};
  jt::codecs::MeshoptBits b;
  b.position = 13;
  jt::tuner::apply_plan(plan, b);
  EXPECT_EQ(b.position, 13);
  EXPECT_EQ(b.normal, 10);
  EXPECT_EQ(b.tangent, 7);
  EXPECT_EQ(b.texcoord, 13);
  EXPECT_EQ(b.color, 12);
  EXPECT_EQ(b.weights, 12);
  // Kinds the primitive lacks keep their setting; weights no bits meet are kept exactly.
  jt::codecs::MeshoptBits c;
  jt::tuner::apply_plan({choice("WEIGHTS_0", 0, 0)}, c);
  EXPECT_EQ(c.weights, 0);
  EXPECT_EQ(c.normal, jt::codecs::MeshoptBits{}.normal);
  EXPECT_EQ(jt::tuner::meshopt_view(plan)[0].bits, 10);
}

}  // namespace
