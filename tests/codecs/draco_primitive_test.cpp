// The primitive codec: every glTF attribute through a KHR_draco_mesh_compression stream.
#include "core/draco_primitive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "codecs/draco_primitive_codec.h"
#include "core/mesh_io.h"
#include "support/test_primitives.h"

namespace {

using jt::PrimitiveGeometry;
using jt::VertexAttribute;

std::vector<VertexAttribute> templates_of(const PrimitiveGeometry& g) {
  std::vector<VertexAttribute> t;
  for (const VertexAttribute& a : g.attributes) {
    VertexAttribute c = a;
    c.values.clear();
    t.push_back(c);
  }
  return t;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// For each decoded vertex, the input vertex closest over all attributes (the lossless ones match
// exactly, so they pick the side of each seam).
std::vector<std::size_t> match_vertices(const PrimitiveGeometry& in, const PrimitiveGeometry& out) {
  std::vector<std::size_t> match(out.num_vertices());
  for (std::size_t v = 0; v < out.num_vertices(); ++v) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t u = 0; u < in.num_vertices(); ++u) {
      double d = 0;
      for (std::size_t a = 0; a < in.attributes.size(); ++a)
        for (int c = 0; c < in.attributes[a].components; ++c) {
          const double e = double(in.attributes[a].at(u)[c]) - out.attributes[a].at(v)[c];
          d += e * e;
        }
      if (d < best) best = d, match[v] = u;
    }
  }
  return match;
}

// Triangles as sorted-rotation triples of input vertex ids, sorted: compares connectivity whatever
// order Draco puts vertices and triangles in.
std::vector<std::array<std::uint32_t, 3>> canonical_triangles(const std::vector<std::uint32_t>& indices,
                                                              const std::vector<std::size_t>* remap) {
  std::vector<std::array<std::uint32_t, 3>> tris;
  for (std::size_t f = 0; f + 2 < indices.size(); f += 3) {
    std::array<std::uint32_t, 3> t;
    for (int k = 0; k < 3; ++k) t[k] = remap ? std::uint32_t((*remap)[indices[f + k]]) : indices[f + k];
    while (t[0] != std::min({t[0], t[1], t[2]})) std::rotate(t.begin(), t.begin() + 1, t.end());
    tris.push_back(t);
  }
  std::sort(tris.begin(), tris.end());
  return tris;
}

float max_extent(const VertexAttribute& a) {
  float lo[4], hi[4];
  std::fill(lo, lo + 4, std::numeric_limits<float>::infinity());
  std::fill(hi, hi + 4, -std::numeric_limits<float>::infinity());
  for (std::size_t v = 0; v < a.count(); ++v)
    for (int c = 0; c < a.components; ++c)
      lo[c] = std::min(lo[c], a.at(v)[c]), hi[c] = std::max(hi[c], a.at(v)[c]);
  float r = 0;
  for (int c = 0; c < a.components; ++c) r = std::max(r, hi[c] - lo[c]);
  return r;
}

TEST(DracoPrimitive, ToDracoAndBackIsExact) {
  const PrimitiveGeometry g = jt::test::seamed_sphere();
  jt::DracoAttributeIds ids;
  const auto dm = jt::primitive_to_draco(g, ids);
  ASSERT_EQ(ids.size(), g.attributes.size());
  for (std::size_t a = 0; a < ids.size(); ++a) {
    EXPECT_EQ(ids[a].first, g.attributes[a].semantic);
    EXPECT_EQ(ids[a].second, a);
  }
  EXPECT_EQ(dm->num_points(), g.num_vertices());
  EXPECT_EQ(dm->GetAttributeByUniqueId(0)->attribute_type(), draco::GeometryAttribute::POSITION);
  EXPECT_EQ(dm->GetAttributeByUniqueId(1)->attribute_type(), draco::GeometryAttribute::NORMAL);
  EXPECT_EQ(dm->GetAttributeByUniqueId(2)->attribute_type(), draco::GeometryAttribute::GENERIC);
  EXPECT_EQ(dm->GetAttributeByUniqueId(4)->attribute_type(), draco::GeometryAttribute::TEX_COORD);
  const draco::PointAttribute* color = dm->GetAttributeByUniqueId(5);
  EXPECT_EQ(color->attribute_type(), draco::GeometryAttribute::COLOR);
  EXPECT_EQ(color->data_type(), draco::DT_UINT8);
  EXPECT_TRUE(color->normalized());
  EXPECT_EQ(dm->GetAttributeByUniqueId(6)->data_type(), draco::DT_UINT8);
  EXPECT_EQ(dm->GetAttributeByUniqueId(7)->attribute_type(), draco::GeometryAttribute::GENERIC);

  const PrimitiveGeometry back = jt::primitive_from_draco(*dm, ids, templates_of(g), "round trip");
  ASSERT_EQ(back.attributes.size(), g.attributes.size());
  for (std::size_t a = 0; a < g.attributes.size(); ++a) {
    SCOPED_TRACE(g.attributes[a].semantic);
    EXPECT_EQ(back.attributes[a].semantic, g.attributes[a].semantic);
    EXPECT_EQ(back.attributes[a].component_type, g.attributes[a].component_type);
    EXPECT_EQ(back.attributes[a].normalized, g.attributes[a].normalized);
    EXPECT_TRUE(same_bits(back.attributes[a].values, g.attributes[a].values));
  }
  EXPECT_EQ(back.indices, g.indices);
}

TEST(DracoPrimitive, FromDracoRejectsWhatItCannotBack) {
  const PrimitiveGeometry g = jt::test::seamed_sphere(4, 6);
  jt::DracoAttributeIds ids;
  const auto dm = jt::primitive_to_draco(g, ids);
  auto templates = templates_of(g);

  jt::DracoAttributeIds missing(ids.begin(), ids.end() - 1);
  EXPECT_THROW(jt::primitive_from_draco(*dm, missing, templates, "x"), jt::MeshIoError);
  jt::DracoAttributeIds wrong = ids;
  wrong[3].second = 99;
  EXPECT_THROW(jt::primitive_from_draco(*dm, wrong, templates, "x"), jt::MeshIoError);
  auto wide = templates;
  wide[3].components = 3;  // TEXCOORD_0 is VEC2 in the stream
  try {
    jt::primitive_from_draco(*dm, ids, wide, "file.glb");
    ADD_FAILURE() << "short component count accepted";
  } catch (const jt::MeshIoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("file.glb: ", 0), 0u) << e.what();
  }
  auto as_int = templates;
  as_int[1].component_type = jt::ComponentType::Int16;  // NORMAL holds floats
  EXPECT_THROW(jt::primitive_from_draco(*dm, ids, as_int, "x"), jt::MeshIoError);
  dm->SetFace(draco::FaceIndex(0), {draco::PointIndex(0), draco::PointIndex(1),
                                    draco::PointIndex(static_cast<std::uint32_t>(dm->num_points()))});
  EXPECT_THROW(jt::primitive_from_draco(*dm, ids, templates, "x"), jt::MeshIoError);

  PrimitiveGeometry bad = g;
  bad.attributes[6].values[0] = 1.5f;  // JOINTS must be integers
  EXPECT_THROW(jt::primitive_to_draco(bad, ids), jt::MeshIoError);
  bad = g;
  bad.indices[0] = static_cast<std::uint32_t>(g.num_vertices());
  EXPECT_THROW(jt::primitive_to_draco(bad, ids), jt::MeshIoError);
}

TEST(DracoPrimitiveCodec, KeepsEveryAttributeWithinItsQuantization) {
  const PrimitiveGeometry g = jt::test::seamed_sphere();
  jt::codecs::PrimitiveBits bits;  // defaults: tangent and weights lossless
  const auto enc = jt::codecs::encode_primitive(g, bits);
  EXPECT_FALSE(enc.stream.empty());
  ASSERT_EQ(enc.attribute_ids.size(), g.attributes.size());
  const PrimitiveGeometry& d = enc.decoded;
  ASSERT_EQ(d.attributes.size(), g.attributes.size());
  for (std::size_t a = 0; a < g.attributes.size(); ++a) {
    EXPECT_EQ(d.attributes[a].semantic, g.attributes[a].semantic);
    EXPECT_EQ(d.attributes[a].components, g.attributes[a].components);
    EXPECT_EQ(d.attributes[a].component_type, g.attributes[a].component_type);
    EXPECT_EQ(d.attributes[a].normalized, g.attributes[a].normalized);
    EXPECT_EQ(d.attributes[a].count(), d.num_vertices());
  }
  // Every input vertex is used by a triangle and distinct in its attributes, so Draco gives back one
  // point per glTF vertex (in its own order) and the same triangles.
  EXPECT_EQ(d.num_vertices(), g.num_vertices());
  EXPECT_EQ(d.num_triangles(), g.num_triangles());

  const auto match = match_vertices(g, d);
  std::vector<char> hit(g.num_vertices(), 0);
  for (std::size_t m : match) hit[m] = 1;
  EXPECT_EQ(std::count(hit.begin(), hit.end(), 1), std::ptrdiff_t(g.num_vertices()));
  EXPECT_EQ(canonical_triangles(d.indices, &match), canonical_triangles(g.indices, nullptr));

  const float pos_step = max_extent(g.attributes[0]) / float((1 << bits.position) - 1);
  const float uv_step = max_extent(g.attributes[3]) / float((1 << bits.texcoord) - 1);
  for (std::size_t v = 0; v < d.num_vertices(); ++v) {
    const std::size_t u = match[v];
    for (int c = 0; c < 3; ++c)
      ASSERT_LE(std::abs(d.attributes[0].at(v)[c] - g.attributes[0].at(u)[c]), 0.5f * pos_step * 1.001f)
          << "vertex " << v;
    double dot = 0;
    for (int c = 0; c < 3; ++c) dot += double(d.attributes[1].at(v)[c]) * g.attributes[1].at(u)[c];
    EXPECT_GT(dot, std::cos(0.01));  // 10-bit octahedral normals: well under a degree
    for (int c = 0; c < 2; ++c)
      EXPECT_LE(std::abs(d.attributes[3].at(v)[c] - g.attributes[3].at(u)[c]), 0.5f * uv_step * 1.001f);
    for (std::size_t a : {2u, 5u, 6u, 7u})  // TANGENT, COLOR_0, JOINTS_0, WEIGHTS_0: lossless
      for (int c = 0; c < g.attributes[a].components; ++c)
        ASSERT_EQ(d.attributes[a].at(v)[c], g.attributes[a].at(u)[c]) << g.attributes[a].semantic;
  }
}

TEST(DracoPrimitiveCodec, QuantizedTangentsAndWeightsStayClose) {
  const PrimitiveGeometry g = jt::test::seamed_sphere(8, 12);
  jt::codecs::PrimitiveBits bits;
  bits.tangent = 8;
  bits.weights = 8;
  const auto enc = jt::codecs::encode_primitive(g, bits);
  const auto match = match_vertices(g, enc.decoded);
  bool any_changed = false;
  for (std::size_t v = 0; v < enc.decoded.num_vertices(); ++v)
    for (std::size_t a : {2u, 7u})
      for (int c = 0; c < g.attributes[a].components; ++c) {
        const float x = enc.decoded.attributes[a].at(v)[c], y = g.attributes[a].at(match[v])[c];
        any_changed |= x != y;
        EXPECT_LE(std::abs(x - y), 0.5f * 2.0f / 255.0f * 1.001f);
      }
  EXPECT_TRUE(any_changed) << "8-bit quantization left every value exact: it was not applied";
  for (std::size_t v = 0; v < enc.decoded.num_vertices(); ++v)  // joints never quantize
    for (int c = 0; c < 4; ++c)
      EXPECT_EQ(enc.decoded.attributes[6].at(v)[c], g.attributes[6].at(match[v])[c]);
}

TEST(DracoPrimitiveCodec, PointCountsFollowTheConnectivity) {
  PrimitiveGeometry g = jt::test::seamed_sphere(4, 6);
  const std::size_t n = g.num_vertices();
  // An exact copy of an interior vertex (used by six triangles) taking its place in one of them, and a
  // vertex no triangle uses.
  const std::uint32_t shared = 23;  // an interior vertex of the 4 x 6 sphere
  const auto uses = std::count(g.indices.begin(), g.indices.end(), shared);
  ASSERT_GE(uses, 3);
  for (VertexAttribute& a : g.attributes) {
    const std::vector<float> copy(a.at(shared), a.at(shared) + a.components);
    a.values.insert(a.values.end(), copy.begin(), copy.end());
    a.values.insert(a.values.end(), copy.begin(), copy.end());
  }
  *std::find(g.indices.begin(), g.indices.end(), shared) = static_cast<std::uint32_t>(n);
  jt::codecs::PrimitiveBits bits;
  const auto edgebreaker = jt::codecs::encode_primitive(g, bits);
  // Edgebreaker rebuilds the points from the connectivity: the unused vertex is gone, the copy stays
  // a point of its own (it has its own attribute values, which Draco does not deduplicate).
  EXPECT_EQ(edgebreaker.decoded.num_vertices(), n + 1) << "input " << g.num_vertices() << " vertices";
  EXPECT_EQ(edgebreaker.decoded.num_triangles(), g.num_triangles());
  {  // A triangle with a repeated index is dropped.
    PrimitiveGeometry d = g;
    d.indices.insert(d.indices.end(), {0, 0, 5});
    const auto e = jt::codecs::encode_primitive(d, bits);
    EXPECT_EQ(e.decoded.num_triangles(), g.num_triangles());
    EXPECT_EQ(e.decoded.num_vertices(), n + 1);
  }
  {  // A triangle hanging off existing edges (non-manifold) makes Draco split vertices: more points
     // than the input had.
    PrimitiveGeometry d = g;
    d.indices.insert(d.indices.end(), {g.indices[0], g.indices[1], g.indices[2]});
    const auto e = jt::codecs::encode_primitive(d, bits);
    EXPECT_EQ(e.decoded.num_triangles(), d.num_triangles());
    EXPECT_GT(e.decoded.num_vertices(), n + 1);
  }
  bits.speed = 10;  // sequential connectivity keeps the points as given
  const auto sequential = jt::codecs::encode_primitive(g, bits);
  EXPECT_EQ(sequential.decoded.num_vertices(), g.num_vertices());
  EXPECT_EQ(sequential.decoded.indices, g.indices);
}

// The two halves of a height field split along x = 0.45, encoded separately.
struct Halves {
  PrimitiveGeometry left = jt::test::height_field(0.0, 0.45, 0.05);
  PrimitiveGeometry right = jt::test::height_field(0.45, 1.0, 0.05);
};

std::vector<std::array<float, 3>> border(const PrimitiveGeometry& g) {
  std::vector<std::array<float, 3>> out;
  const VertexAttribute& p = g.attributes[0];
  for (std::size_t v = 0; v < p.count(); ++v)
    if (std::abs(p.at(v)[0] - 0.45f) < 0.01f) out.push_back({p.at(v)[0], p.at(v)[1], p.at(v)[2]});
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a[1] < b[1]; });
  return out;
}

TEST(DracoPrimitiveCodec, SharedGridKeepsTouchingPrimitivesTouching) {
  const Halves h;
  ASSERT_EQ(border(h.left), border(h.right));  // the premise: the input halves meet exactly
  ASSERT_EQ(border(h.left).size(), 21u);
  jt::codecs::PrimitiveBits bits;
  bits.position = 8;
  {  // each on its own bounds: the halves' boxes differ, so the border lands on two lattices
    const auto l = jt::codecs::encode_primitive(h.left, bits),
               r = jt::codecs::encode_primitive(h.right, bits);
    ASSERT_EQ(border(l.decoded).size(), 21u);
    EXPECT_NE(border(l.decoded), border(r.decoded)) << "no crack without the grid: the test shows nothing";
  }
  bits.grid = jt::codecs::PositionGrid{{0.0f, 0.0f, -0.1f}, 1.2f};
  const auto l = jt::codecs::encode_primitive(h.left, bits), r = jt::codecs::encode_primitive(h.right, bits);
  ASSERT_EQ(border(l.decoded).size(), 21u);
  EXPECT_EQ(border(l.decoded), border(r.decoded));
  const float step = 1.2f / 255.0f;
  const auto in = border(h.left), out = border(l.decoded);
  for (std::size_t i = 0; i < in.size(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(in[i][c] - out[i][c]), 0.5f * step * 1.001f);
}

TEST(DracoPrimitiveCodec, RejectsBadSettings) {
  const PrimitiveGeometry g = jt::test::height_field(0.0, 0.45, 0.05);
  jt::codecs::PrimitiveBits bits;
  bits.normal = 31;
  EXPECT_THROW(jt::codecs::encode_primitive(g, bits), std::invalid_argument);
  bits = {};
  bits.grid = jt::codecs::PositionGrid{{0.1f, 0.0f, -0.1f}, 1.0f};  // x = 0 lies outside
  EXPECT_THROW(jt::codecs::encode_primitive(g, bits), std::invalid_argument);
  bits.grid = jt::codecs::PositionGrid{{0.0f, 0.0f, -0.1f}, 0.0f};
  EXPECT_THROW(jt::codecs::encode_primitive(g, bits), std::invalid_argument);
  PrimitiveGeometry empty = g;
  empty.indices.clear();
  EXPECT_THROW(jt::codecs::encode_primitive(empty, {}), std::runtime_error);
}

}  // namespace
