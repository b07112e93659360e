// The attribute rules measured on what each codec really decodes: tangents by angle, colours by the
// display's step, joints in the smallest type, and the codecs' round trips themselves.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "codecs/attribute_bits.h"
#include "codecs/attribute_round_trip.h"
#include "codecs/draco_primitive_codec.h"
#include "codecs/meshopt_primitive_codec.h"
#include "support/test_primitives.h"

namespace {

using jt::ComponentType;
using jt::PrimitiveGeometry;
using jt::VertexAttribute;

// Sequential Draco (speed 10) keeps the vertices in the input's order, so decoded values line up.
PrimitiveGeometry draco_decoded(const PrimitiveGeometry& g, const std::string& semantic, int bits) {
  jt::codecs::PrimitiveBits b;
  b.speed = 10;
  b.per_semantic = {{semantic, bits}};
  PrimitiveGeometry out = jt::codecs::encode_primitive(g, b).decoded;
  EXPECT_EQ(out.num_vertices(), g.num_vertices());
  return out;
}

PrimitiveGeometry meshopt_decoded(const PrimitiveGeometry& g, jt::codecs::MeshoptBits b) {
  b.reorder = false;
  return jt::codecs::encode_meshopt_primitive(g, b).decoded;
}

VertexAttribute floats(const char* semantic, int components, std::vector<float> values) {
  VertexAttribute a;
  a.semantic = semantic;
  a.components = components;
  a.values = std::move(values);
  return a;
}

TEST(AttributeRules, AngleAndDisplayStepAreMeasuredAsStated) {
  EXPECT_NEAR(jt::codecs::worst_angle_deg(floats("TANGENT", 4, {1, 0, 0, 1, 0, 1, 0, -1}),
                                          floats("TANGENT", 4, {1, 1, 0, 1, 0, 2, 0, -1})),
              45.0, 1e-9);
  // sRGB 0.5 is linear 0.21404: half the display's range, 127.5 steps of 1/255.
  EXPECT_NEAR(
      jt::codecs::srgb_step_error(floats("COLOR_0", 3, {0, 0, 0}), floats("COLOR_0", 3, {0.214041f, 0, 0})),
      127.5, 0.01);
  // Alpha is not sRGB-encoded: linear 0.5 is 127.5 steps.
  EXPECT_NEAR(
      jt::codecs::srgb_step_error(floats("COLOR_0", 4, {0, 0, 0, 0}), floats("COLOR_0", 4, {0, 0, 0, 0.5f})),
      127.5, 1e-9);
}

// The Draco round trip of one attribute is what a whole primitive's stream decodes to.
TEST(AttributeRules, DracoRoundTripEqualsTheEncodedPrimitivesValues) {
  const PrimitiveGeometry g = jt::test::seamed_sphere();
  for (const char* semantic : {"TANGENT", "WEIGHTS_0", "TEXCOORD_0"})
    for (int bits : {5, 9, 13}) {
      const VertexAttribute alone = jt::codecs::draco_round_trip(*g.find(semantic), bits);
      EXPECT_EQ(alone.values, draco_decoded(g, semantic, bits).find(semantic)->values)
          << semantic << " " << bits;
    }
  EXPECT_EQ(jt::codecs::draco_round_trip(*g.find("TANGENT"), 0).values, g.find("TANGENT")->values);
  EXPECT_THROW(jt::codecs::draco_round_trip(*g.find("JOINTS_0"), 8), std::invalid_argument);
}

TEST(AttributeRules, DracoTangentBitsMeetTheAngleAndOneFewerDoesNot) {
  const PrimitiveGeometry g = jt::test::seamed_sphere();
  const VertexAttribute& t = *g.find("TANGENT");
  const jt::codecs::MeasuredBits m = jt::codecs::draco_tangent_bits(t, 0.5);
  ASSERT_TRUE(m.met);
  const PrimitiveGeometry out = draco_decoded(g, "TANGENT", m.bits);
  const VertexAttribute& decoded = *out.find("TANGENT");
  EXPECT_LE(jt::codecs::worst_angle_deg(t, decoded), 0.5);
  EXPECT_DOUBLE_EQ(jt::codecs::worst_angle_deg(t, decoded), m.max_error);
  EXPECT_GT(jt::codecs::worst_angle_deg(t, *draco_decoded(g, "TANGENT", m.bits - 1).find("TANGENT")), 0.5);
  // w is quantized with xyz: it keeps its sign and decodes to +-1 within float rounding.
  for (std::size_t i = 0; i < t.count(); ++i) EXPECT_EQ(decoded.at(i)[3] > 0, t.at(i)[3] > 0) << i;
  EXPECT_LE(jt::codecs::worst_handedness_error(t, decoded), 1e-6);
  // A tighter bound takes more bits.
  EXPECT_GT(jt::codecs::draco_tangent_bits(t, 0.05).bits, m.bits);
}

TEST(AttributeRules, MeshoptTangentBitsMeetTheAngleAndOneFewerDoesNot) {
  const PrimitiveGeometry g = jt::test::seamed_sphere();
  const VertexAttribute& t = *g.find("TANGENT");
  const jt::codecs::MeasuredBits m = jt::codecs::meshopt_tangent_bits(t, 0.5);
  ASSERT_TRUE(m.met);
  jt::codecs::MeshoptBits b;
  b.tangent = m.bits;
  const PrimitiveGeometry out = meshopt_decoded(g, b);
  const VertexAttribute& decoded = *out.find("TANGENT");
  EXPECT_LE(jt::codecs::worst_angle_deg(t, decoded), 0.5);
  EXPECT_DOUBLE_EQ(jt::codecs::worst_angle_deg(t, decoded), m.max_error);
  EXPECT_EQ(jt::codecs::worst_handedness_error(t, decoded), 0.0);  // w stays exactly +-1
  b.tangent = m.bits - 1;
  EXPECT_GT(jt::codecs::worst_angle_deg(t, *meshopt_decoded(g, b).find("TANGENT")), 0.5);
}

TEST(AttributeRules, MeshoptNormalBitsMeetTheAngleAndOneFewerDoesNot) {
  const PrimitiveGeometry g = jt::test::seamed_sphere();
  const VertexAttribute& n = *g.find("NORMAL");
  const jt::codecs::MeasuredBits m = jt::codecs::meshopt_normal_bits(n, 0.5);
  ASSERT_TRUE(m.met);
  jt::codecs::MeshoptBits b;
  b.normal = m.bits;
  EXPECT_LE(jt::codecs::worst_angle_deg(n, *meshopt_decoded(g, b).find("NORMAL")), 0.5);
  b.normal = m.bits - 1;
  EXPECT_GT(jt::codecs::worst_angle_deg(n, *meshopt_decoded(g, b).find("NORMAL")), 0.5);
}

// Float colours on every vertex of the sphere: a ramp in linear light from `lo` to `hi`.
PrimitiveGeometry with_color_ramp(float lo, float hi) {
  PrimitiveGeometry g = jt::test::seamed_sphere();
  VertexAttribute& c = *g.find("COLOR_0");
  c.component_type = ComponentType::Float;
  c.normalized = false;
  const std::size_t n = c.count();
  for (std::size_t i = 0; i < n; ++i) {
    const float t = lo + (hi - lo) * float(i) / float(n - 1);
    c.values[4 * i + 0] = t;
    c.values[4 * i + 1] = lo + hi - t;
    c.values[4 * i + 2] = t * 0.5f + lo * 0.5f;
    c.values[4 * i + 3] = 1.0f;
  }
  return g;
}

// 8 bits is the display's own step where the sRGB curve is flat enough; a range reaching down to
// black needs more, because the encoding stretches dark linear values (12.92 times at black).
TEST(AttributeRules, ColourBitsKeepHalfADisplayStepOnDecodedColours) {
  const PrimitiveGeometry bright = with_color_ramp(0.5f, 1.0f), dark = with_color_ramp(0.0f, 1.0f);
  const jt::codecs::MeasuredBits b = jt::codecs::draco_color_bits(*bright.find("COLOR_0"), 8, 0.5);
  EXPECT_EQ(b.bits, 8);
  EXPECT_LE(jt::codecs::srgb_step_error(*bright.find("COLOR_0"),
                                        *draco_decoded(bright, "COLOR_0", 8).find("COLOR_0")),
            0.5);
  const VertexAttribute& c = *dark.find("COLOR_0");
  const jt::codecs::MeasuredBits d = jt::codecs::draco_color_bits(c, 8, 0.5);
  ASSERT_TRUE(d.met);
  EXPECT_GT(d.bits, 8);
  EXPECT_LE(jt::codecs::srgb_step_error(c, *draco_decoded(dark, "COLOR_0", d.bits).find("COLOR_0")), 0.5);
  EXPECT_GT(jt::codecs::srgb_step_error(c, *draco_decoded(dark, "COLOR_0", d.bits - 1).find("COLOR_0")), 0.5);
  // --qc is a floor.
  EXPECT_EQ(jt::codecs::draco_color_bits(*bright.find("COLOR_0"), 11, 0.5).bits, 11);

  const jt::codecs::MeasuredBits m = jt::codecs::meshopt_color_bits(c, 8, 0.5);
  ASSERT_TRUE(m.met);
  jt::codecs::MeshoptBits mb;
  mb.color = m.bits;
  EXPECT_LE(jt::codecs::srgb_step_error(c, *meshopt_decoded(dark, mb).find("COLOR_0")), 0.5);
  mb.color = m.bits - 1;
  EXPECT_GT(jt::codecs::srgb_step_error(c, *meshopt_decoded(dark, mb).find("COLOR_0")), 0.5);
  // Colours outside [0, 1] meshopt keeps exactly.
  EXPECT_EQ(jt::codecs::meshopt_color_bits(floats("COLOR_0", 3, {0, 2, 0}), 8, 0.5).bits, 0);
}

PrimitiveGeometry with_joints(ComponentType type, float top) {
  PrimitiveGeometry g = jt::test::seamed_sphere();
  VertexAttribute& j = *g.find("JOINTS_0");
  j.component_type = type;
  for (std::size_t i = 0; i < j.values.size(); ++i) j.values[i] = std::fmod(float(i * 7), top + 1.0f);
  j.values[5] = top;
  return g;
}

TEST(AttributeRules, JointsAreStoredInTheSmallestTypeThatHoldsThem) {
  struct Case {
    ComponentType in;
    float top;
    ComponentType out;
  };
  for (const Case& c : {Case{ComponentType::Uint16, 255, ComponentType::Uint8},
                        Case{ComponentType::Uint16, 256, ComponentType::Uint16},
                        Case{ComponentType::Uint8, 200, ComponentType::Uint8},
                        Case{ComponentType::Uint32, 40000, ComponentType::Uint16}}) {
    const PrimitiveGeometry g = with_joints(c.in, c.top);
    const PrimitiveGeometry out = draco_decoded(g, "TANGENT", 0);
    const VertexAttribute& decoded = *out.find("JOINTS_0");
    EXPECT_EQ(decoded.component_type, c.out) << c.top;
    EXPECT_FALSE(decoded.normalized);
    EXPECT_EQ(decoded.values, g.find("JOINTS_0")->values) << c.top;
    if (c.top < 65536) {  // meshopt's JOINTS are at most 16-bit
      const PrimitiveGeometry mo = meshopt_decoded(g, jt::codecs::MeshoptBits{});
      const VertexAttribute& m = *mo.find("JOINTS_0");
      EXPECT_EQ(m.component_type, c.out) << c.top;
      EXPECT_EQ(m.values, g.find("JOINTS_0")->values) << c.top;
    }
  }
}

}  // namespace
