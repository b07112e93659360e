// The EXT_meshopt_compression primitive and sampler encoders (codecs/meshopt_primitive_codec.h):
// what the views decode to stays within each attribute's bits' bound, integer attributes pass
// exactly, shared grids keep seams closed, and bad settings are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "codecs/meshopt_primitive_codec.h"
#include "support/test_primitives.h"

namespace {

using jt::ComponentType;
using jt::PrimitiveGeometry;
using jt::VertexAttribute;
using jt::codecs::encode_meshopt_primitive;
using jt::codecs::MeshoptBits;

double angle_deg(const float* a, const float* b) {
  const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]),
               lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  const double c = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (la * lb);
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
}

MeshoptBits in_order() {
  MeshoptBits b;
  b.reorder = false;  // vertex i decoded is vertex i given
  return b;
}

TEST(MeshoptPrimitive, PositionsLieOnAPowerOfTwoGridWithinHalfAStep) {
  const PrimitiveGeometry g = jt::test::seamed_sphere();
  for (int bits : {8, 11, 16}) {
    MeshoptBits b = in_order();
    b.position = bits;
    const auto e = encode_meshopt_primitive(g, b);
    const VertexAttribute& in = g.attributes[0];
    const VertexAttribute& out = e.decoded.attributes[0];
    ASSERT_EQ(out.semantic, "POSITION");
    EXPECT_EQ(out.component_type, ComponentType::Float);
    ASSERT_EQ(out.values.size(), in.values.size());
    // The step is the largest power of two at or below Draco's range / (2^bits - 1).
    double lo = 1e30, hi = -1e30;
    for (float v : in.values) lo = std::min(lo, double(v)), hi = std::max(hi, double(v));
    const double draco_step = (hi - lo) / (std::ldexp(1.0, bits) - 1);
    EXPECT_LE(e.position_step, draco_step);
    EXPECT_GT(e.position_step, draco_step / 2);
    EXPECT_EQ(std::exp2(std::round(std::log2(e.position_step))), e.position_step);
    double worst = 0;
    for (std::size_t i = 0; i < in.values.size(); ++i) {
      worst = std::max(worst, std::fabs(double(out.values[i]) - in.values[i]));
      const double k = out.values[i] / e.position_step;
      EXPECT_EQ(k, std::round(k)) << "value " << i << " is off the grid";
    }
    EXPECT_LE(worst, e.position_step / 2) << bits << " bits";
    EXPECT_GT(worst, 0.0) << bits << " bits: nothing was quantized";
  }
}

TEST(MeshoptPrimitive, NormalsAndTangentsKeepTheirDirectionOctahedrally) {
  const PrimitiveGeometry g = jt::test::seamed_sphere();
  double previous = 180;
  for (int bits : {6, 8, 12, 16}) {
    MeshoptBits b = in_order();
    b.normal = b.tangent = bits;
    const auto e = encode_meshopt_primitive(g, b);
    const VertexAttribute& n = *e.decoded.find("NORMAL");
    const VertexAttribute& t = *e.decoded.find("TANGENT");
    EXPECT_EQ(n.component_type, bits > 8 ? ComponentType::Int16 : ComponentType::Int8);
    EXPECT_TRUE(n.normalized);
    double worst = 0;
    for (std::size_t i = 0; i < n.count(); ++i) {
      worst = std::max(worst, angle_deg(n.at(i), g.find("NORMAL")->at(i)));
      worst = std::max(worst, angle_deg(t.at(i), g.find("TANGENT")->at(i)));
      EXPECT_EQ(t.at(i)[3], g.find("TANGENT")->at(i)[3]) << "handedness of vertex " << i;
    }
    // An octahedral cell of 2 / (2^(bits-1) - 1) across, plus the storage's own rounding.
    const double cell_deg = 2.0 / ((1 << (bits - 1)) - 1) * 180.0 / M_PI;
    EXPECT_LT(worst, cell_deg + 0.5) << bits << " bits";
    EXPECT_LT(worst, previous) << bits << " bits are no better than fewer";
    previous = worst;
  }
}

TEST(MeshoptPrimitive, TexcoordsColoursAndWeightsStayWithinTheirBits) {
  const PrimitiveGeometry g = jt::test::seamed_sphere();
  MeshoptBits b = in_order();
  b.texcoord = 10;
  b.weights = 6;
  const auto e = encode_meshopt_primitive(g, b);
  const VertexAttribute& uv = *e.decoded.find("TEXCOORD_0");
  EXPECT_EQ(uv.component_type, ComponentType::Uint16);
  EXPECT_TRUE(uv.normalized);
  for (std::size_t i = 0; i < uv.values.size(); ++i)
    EXPECT_LE(std::fabs(uv.values[i] - g.find("TEXCOORD_0")->values[i]), std::ldexp(1.0, -11) + 1.0 / 65535);
  // Integer attributes as given: COLOR_0 normalized uint8, JOINTS_0 uint8.
  EXPECT_EQ(e.decoded.find("COLOR_0")->values, g.find("COLOR_0")->values);
  EXPECT_EQ(e.decoded.find("JOINTS_0")->values, g.find("JOINTS_0")->values);
  EXPECT_EQ(e.decoded.find("JOINTS_0")->component_type, ComponentType::Uint8);
  const VertexAttribute& w = *e.decoded.find("WEIGHTS_0");
  EXPECT_EQ(w.component_type, ComponentType::Uint8);
  for (std::size_t i = 0; i < w.count(); ++i) {
    int sum = 0;
    for (int k = 0; k < 4; ++k) {
      sum += int(std::lround(w.at(i)[k] * 255));
      EXPECT_LE(std::fabs(w.at(i)[k] - g.find("WEIGHTS_0")->at(i)[k]), std::ldexp(1.0, -6) + 2.0 / 255) << i;
    }
    EXPECT_EQ(sum, 255) << "weights of vertex " << i << " do not sum to one";
  }
}

TEST(MeshoptPrimitive, TilingTexcoordsStayFloatOnAGrid) {
  PrimitiveGeometry g = jt::test::seamed_sphere();
  for (float& v : g.find("TEXCOORD_0")->values) v = v * 4 - 1;  // [-1, 3]: outside unorm's range
  MeshoptBits b = in_order();
  b.texcoord = 12;
  const auto e = encode_meshopt_primitive(g, b);
  const VertexAttribute& uv = *e.decoded.find("TEXCOORD_0");
  EXPECT_EQ(uv.component_type, ComponentType::Float);
  const double step = std::exp2(std::floor(std::log2(4.0 / 4095)));
  for (std::size_t i = 0; i < uv.values.size(); ++i)
    EXPECT_LE(std::fabs(uv.values[i] - g.find("TEXCOORD_0")->values[i]), step / 2 + 1e-7);
}

TEST(MeshoptPrimitive, ZeroBitsKeepEveryAttributeExactly) {
  const PrimitiveGeometry g = jt::test::seamed_sphere();
  MeshoptBits b = in_order();
  b.position = b.normal = b.tangent = b.texcoord = b.color = b.weights = 0;
  const auto e = encode_meshopt_primitive(g, b);
  ASSERT_EQ(e.decoded.attributes.size(), g.attributes.size());
  for (std::size_t i = 0; i < g.attributes.size(); ++i) {
    EXPECT_EQ(e.decoded.attributes[i].semantic, g.attributes[i].semantic);
    EXPECT_EQ(e.decoded.attributes[i].values, g.attributes[i].values) << g.attributes[i].semantic;
    EXPECT_EQ(e.decoded.attributes[i].component_type, g.attributes[i].component_type);
  }
  // The triangle codec keeps the triangles' order and winding but may start each at another corner.
  ASSERT_EQ(e.decoded.indices.size(), g.indices.size());
  for (std::size_t t = 0; t < g.num_triangles(); ++t) {
    const std::uint32_t* in = &g.indices[3 * t];
    const std::uint32_t* out = &e.decoded.indices[3 * t];
    const bool rotated = (out[0] == in[0] && out[1] == in[1] && out[2] == in[2]) ||
                         (out[0] == in[1] && out[1] == in[2] && out[2] == in[0]) ||
                         (out[0] == in[2] && out[1] == in[0] && out[2] == in[1]);
    EXPECT_TRUE(rotated) << "triangle " << t;
  }
  EXPECT_EQ(e.position_step, 0.0);
}

TEST(MeshoptPrimitive, ReorderingKeepsEveryTriangleAndItsCorners) {
  const PrimitiveGeometry g = jt::test::seamed_sphere(8, 12);
  MeshoptBits b;
  b.position = b.normal = b.tangent = b.texcoord = b.color = b.weights = 0;  // exact, to compare
  const auto e = encode_meshopt_primitive(g, b);
  ASSERT_EQ(e.decoded.num_triangles(), g.num_triangles());
  EXPECT_NE(e.decoded.indices, g.indices);  // the order did change
  // Every decoded triangle is an input triangle (same corners, every attribute, same rotation).
  auto corner = [](const PrimitiveGeometry& p, std::uint32_t v) {
    std::vector<float> all;
    for (const VertexAttribute& a : p.attributes) all.insert(all.end(), a.at(v), a.at(v) + a.components);
    return all;
  };
  std::vector<std::vector<float>> input;
  for (std::size_t t = 0; t < g.num_triangles(); ++t) {
    std::vector<float> tri;
    for (int c = 0; c < 3; ++c) {
      const auto x = corner(g, g.indices[3 * t + c]);
      tri.insert(tri.end(), x.begin(), x.end());
    }
    input.push_back(tri);
  }
  std::sort(input.begin(), input.end());
  std::vector<std::vector<float>> output;
  for (std::size_t t = 0; t < e.decoded.num_triangles(); ++t) {
    // meshoptimizer keeps each triangle's winding but may start it at another corner.
    std::vector<std::vector<float>> rotations;
    for (int r = 0; r < 3; ++r) {
      std::vector<float> tri;
      for (int c = 0; c < 3; ++c) {
        const auto x = corner(e.decoded, e.decoded.indices[3 * t + (c + r) % 3]);
        tri.insert(tri.end(), x.begin(), x.end());
      }
      rotations.push_back(tri);
    }
    auto found = std::find_if(rotations.begin(), rotations.end(), [&](const auto& tri) {
      return std::binary_search(input.begin(), input.end(), tri);
    });
    EXPECT_NE(found, rotations.end()) << "decoded triangle " << t << " is not an input triangle";
  }
}

TEST(MeshoptPrimitive, ASharedGridKeepsTouchingPrimitivesTouching) {
  const PrimitiveGeometry left = jt::test::height_field(0.0, 1.0, 0.05),
                          right = jt::test::height_field(1.0, 2.3, 0.05);
  MeshoptBits b = in_order();
  b.position = 9;
  b.grid = jt::codecs::PositionGrid{{-0.5f, -0.5f, -0.5f}, 3.0f};
  const auto l = encode_meshopt_primitive(left, b), r = encode_meshopt_primitive(right, b);
  EXPECT_EQ(l.position_step, r.position_step);
  // The column x = 1 is in both: equal in, equal out.
  std::size_t shared = 0;
  for (std::size_t i = 0; i < left.num_vertices(); ++i)
    for (std::size_t j = 0; j < right.num_vertices(); ++j)
      if (std::equal(left.attributes[0].at(i), left.attributes[0].at(i) + 3, right.attributes[0].at(j))) {
        ++shared;
        EXPECT_TRUE(std::equal(l.decoded.attributes[0].at(i), l.decoded.attributes[0].at(i) + 3,
                               r.decoded.attributes[0].at(j)));
      }
  EXPECT_GT(shared, 0u);
  b.grid = jt::codecs::PositionGrid{{0.5f, 0.0f, 0.0f}, 0.2f};
  EXPECT_THROW(encode_meshopt_primitive(left, b), std::invalid_argument);
}

TEST(MeshoptPrimitive, CompressesBelowTheRawBytesAndRefusesBadBits) {
  const PrimitiveGeometry g = jt::test::seamed_sphere(32, 48);
  const auto e = encode_meshopt_primitive(g, {});
  std::size_t raw = g.indices.size() * 2;
  for (const VertexAttribute& a : g.attributes) raw += a.values.size() * 4;
  EXPECT_LT(e.stream_bytes(), raw / 3);
  for (auto set : {+[](MeshoptBits& b) { b.position = 25; }, +[](MeshoptBits& b) { b.normal = 3; },
                   +[](MeshoptBits& b) { b.normal = 17; }, +[](MeshoptBits& b) { b.texcoord = -1; },
                   +[](MeshoptBits& b) { b.weights = 17; }}) {
    MeshoptBits b;
    set(b);
    EXPECT_THROW(encode_meshopt_primitive(g, b), std::invalid_argument);
  }
  PrimitiveGeometry bad = g;
  bad.indices[0] = std::uint32_t(g.num_vertices());
  EXPECT_ANY_THROW(encode_meshopt_primitive(bad, {}));
}

TEST(MeshoptSampler, RotationsTranslationsAndTimesDecodeWithinTheirFilters) {
  std::vector<float> times, rotations, translations;
  for (int i = 0; i < 50; ++i) {
    times.push_back(i / 30.0f);
    const double a = i * 0.1;
    rotations.insert(rotations.end(), {float(std::sin(a / 2) * 0.6), 0.0f, float(std::sin(a / 2) * 0.8),
                                       float(std::cos(a / 2))});
    translations.insert(translations.end(), {float(i * 0.01), float(3 + std::sin(a)), -200.0f});
  }
  const auto r = jt::codecs::encode_meshopt_sampler(times, rotations, 4, "rotation", 12);
  EXPECT_EQ(r.output.filter, jt::MeshoptFilter::Quaternion);
  EXPECT_EQ(r.output_type, ComponentType::Int16);
  // q and -q are one rotation; the filter stores the one whose largest component is positive.
  for (std::size_t i = 0; i < rotations.size(); i += 4) {
    const double sign = r.decoded_output[i + 3] * rotations[i + 3] < 0 ? -1 : 1;
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(sign * r.decoded_output[i + k], rotations[i + k], 1.5e-3) << i;
  }
  const auto t = jt::codecs::encode_meshopt_sampler(times, translations, 3, "translation", 16);
  EXPECT_EQ(t.output.filter, jt::MeshoptFilter::Exponential);
  for (std::size_t i = 0; i < translations.size(); i += 3) {
    const double scale = std::max(
        {std::fabs(translations[i]), std::fabs(translations[i + 1]), std::fabs(translations[i + 2])});
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(t.decoded_output[i + k], translations[i + k], scale * std::ldexp(1.0, -14));
  }
  EXPECT_EQ(t.input.filter, jt::MeshoptFilter::None);
  const auto w = jt::codecs::encode_meshopt_sampler(times, std::vector<float>(100, 0.25f), 2, "weights", 0);
  EXPECT_EQ(w.decoded_output, std::vector<float>(100, 0.25f));
  EXPECT_THROW(
      jt::codecs::encode_meshopt_sampler(times, std::vector<float>(150 * 4, 0.5f), 4, "rotation", 12),
      std::invalid_argument);  // cubic spline: tangents are no quaternions
}

}  // namespace
