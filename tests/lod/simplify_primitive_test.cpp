// Levels of detail of a glTF primitive: whole input vertices, seams and boundaries kept.
#include "lod/simplify_primitive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <vector>

#include "support/test_primitives.h"

namespace {

using jt::PrimitiveGeometry;
using Pos = std::array<float, 3>;

Pos position(const PrimitiveGeometry& g, std::size_t v) {
  const float* p = g.attributes[0].at(v);
  return {p[0], p[1], p[2]};
}

// All attribute values of a vertex, for exact comparisons.
std::vector<float> vertex_values(const PrimitiveGeometry& g, std::size_t v) {
  std::vector<float> out;
  for (const auto& a : g.attributes) out.insert(out.end(), a.at(v), a.at(v) + a.components);
  return out;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Per position, the distinct vertex value sets (wedges) found there, using only triangles' vertices.
std::map<Pos, std::set<std::vector<float>>> wedges_by_position(const PrimitiveGeometry& g) {
  std::map<Pos, std::set<std::vector<float>>> out;
  for (const std::uint32_t v : g.indices) out[position(g, v)].insert(vertex_values(g, v));
  return out;
}

std::set<Pos> boundary_positions(const PrimitiveGeometry& g) {
  std::map<std::pair<Pos, Pos>, int> edges;
  for (std::size_t f = 0; f < g.num_triangles(); ++f)
    for (int k = 0; k < 3; ++k) {
      Pos a = position(g, g.indices[3 * f + k]), b = position(g, g.indices[3 * f + (k + 1) % 3]);
      if (b < a) std::swap(a, b);
      ++edges[{a, b}];
    }
  std::set<Pos> out;
  for (const auto& [e, count] : edges)
    if (count == 1) out.insert(e.first), out.insert(e.second);
  return out;
}

void expect_identical(const PrimitiveGeometry& a, const PrimitiveGeometry& b) {
  ASSERT_EQ(a.attributes.size(), b.attributes.size());
  for (std::size_t i = 0; i < a.attributes.size(); ++i) {
    EXPECT_EQ(a.attributes[i].semantic, b.attributes[i].semantic);
    EXPECT_EQ(a.attributes[i].component_type, b.attributes[i].component_type);
    EXPECT_EQ(a.attributes[i].normalized, b.attributes[i].normalized);
    EXPECT_TRUE(same_bits(a.attributes[i].values, b.attributes[i].values)) << a.attributes[i].semantic;
  }
  EXPECT_EQ(a.indices, b.indices);
}

TEST(SimplifyPrimitive, RatioOneIsTheInput) {
  const PrimitiveGeometry g = jt::test::seamed_sphere();
  const auto levels = jt::lod::simplify_primitive_chain(g, {0.5, 1.0});
  ASSERT_EQ(levels.size(), 2u);
  EXPECT_EQ(levels[0].ratio, 1.0);  // descending, as simplify_chain
  EXPECT_EQ(levels[0].faces, g.num_triangles());
  EXPECT_TRUE(levels[0].reached_target);
  expect_identical(levels[0].geometry, g);
}

TEST(SimplifyPrimitive, LevelsAreMadeOfWholeInputVertices) {
  const PrimitiveGeometry g = jt::test::seamed_sphere();
  const auto levels = jt::lod::simplify_primitive_chain(g, {1.0, 0.5, 0.25});
  ASSERT_EQ(levels.size(), 3u);
  std::vector<std::vector<float>> input;
  for (std::size_t v = 0; v < g.num_vertices(); ++v) input.push_back(vertex_values(g, v));

  const auto seams_in = wedges_by_position(g);
  const std::set<Pos> boundary = boundary_positions(g);
  ASSERT_FALSE(boundary.empty());
  std::size_t seam_positions = 0;
  for (const auto& [p, w] : seams_in) seam_positions += w.size() > 1;
  // The u = 0 / 1 column below the pole (16 rings), the mirrored ring (24 segments, one of them on
  // that column) and the pole.
  ASSERT_EQ(seam_positions, 16u + 24u);

  std::size_t previous = g.num_triangles();
  for (std::size_t l = 1; l < levels.size(); ++l) {
    const PrimitiveGeometry& out = levels[l].geometry;
    SCOPED_TRACE("ratio " + std::to_string(levels[l].ratio));
    EXPECT_TRUE(levels[l].reached_target) << levels[l].limit_reason;
    EXPECT_LT(out.num_triangles(), previous);
    EXPECT_EQ(out.num_triangles(), levels[l].faces);
    previous = out.num_triangles();
    ASSERT_EQ(out.attributes.size(), g.attributes.size());
    for (std::size_t a = 0; a < g.attributes.size(); ++a) {
      EXPECT_EQ(out.attributes[a].semantic, g.attributes[a].semantic);
      EXPECT_EQ(out.attributes[a].component_type, g.attributes[a].component_type);
      EXPECT_EQ(out.attributes[a].count(), out.num_vertices());
    }
    // Compacted: every vertex used, first use in index order.
    std::uint32_t next = 0;
    for (const std::uint32_t i : out.indices) {
      ASSERT_LE(i, next);
      if (i == next) ++next;
    }
    EXPECT_EQ(next, out.num_vertices());

    for (std::size_t v = 0; v < out.num_vertices(); ++v) {
      const std::vector<float> values = vertex_values(out, v);
      EXPECT_TRUE(
          std::any_of(input.begin(), input.end(), [&](const auto& in) { return same_bits(in, values); }))
          << "output vertex " << v << " is no input vertex";
      const float* w = out.find("WEIGHTS_0")->at(v);
      EXPECT_NEAR(double(w[0]) + w[1] + w[2] + w[3], 1.0, 1e-6);
      const float* t = out.find("TANGENT")->at(v);
      EXPECT_NEAR(std::sqrt(double(t[0]) * t[0] + double(t[1]) * t[1] + double(t[2]) * t[2]), 1.0, 1e-6);
      EXPECT_EQ(std::abs(t[3]), 1.0f);
    }

    const auto seams_out = wedges_by_position(out);
    for (const auto& [p, w] : seams_in) {
      if (w.size() < 2) continue;
      const auto it = seams_out.find(p);
      ASSERT_NE(it, seams_out.end()) << "a locked seam vertex disappeared";
      EXPECT_EQ(it->second, w) << "a seam vertex lost a wedge";
    }
    for (const auto& [p, w] : seams_out) {  // no wedge shows up where it did not exist
      const auto it = seams_in.find(p);
      ASSERT_NE(it, seams_in.end());
      for (const auto& values : w) EXPECT_TRUE(it->second.count(values));
    }
    for (const Pos& p : boundary) EXPECT_TRUE(seams_out.count(p)) << "a boundary vertex disappeared";
    EXPECT_EQ(boundary_positions(out), boundary);
  }
}

TEST(SimplifyPrimitive, SlidingSeamsStillCopyWholeVertices) {
  // Unlocked, a seam vertex may slide along its seam into a neighbour: the corners on each side take
  // that neighbour's wedge on the same side, so the output is still made of input vertices.
  const PrimitiveGeometry g = jt::test::seamed_sphere();
  jt::lod::SimplifyOptions options;
  options.lock_seams = false;
  const auto levels = jt::lod::simplify_primitive_chain(g, {0.2}, options);
  ASSERT_EQ(levels.size(), 1u);
  const PrimitiveGeometry& out = levels[0].geometry;
  EXPECT_LT(out.num_triangles(), g.num_triangles() / 4);
  std::vector<std::vector<float>> input;
  for (std::size_t v = 0; v < g.num_vertices(); ++v) input.push_back(vertex_values(g, v));
  for (std::size_t v = 0; v < out.num_vertices(); ++v) {
    const std::vector<float> values = vertex_values(out, v);
    EXPECT_TRUE(
        std::any_of(input.begin(), input.end(), [&](const auto& in) { return same_bits(in, values); }));
  }
  // Fewer seam vertices survive than when they are locked: the option did reach the engine.
  std::size_t seams_locked = 0, seams_sliding = 0;
  for (const auto& [p, w] : wedges_by_position(jt::lod::simplify_primitive_chain(g, {0.2})[0].geometry))
    seams_locked += w.size() > 1;
  for (const auto& [p, w] : wedges_by_position(out)) seams_sliding += w.size() > 1;
  EXPECT_LT(seams_sliding, seams_locked);
}

TEST(SimplifyPrimitive, UnindexedCopiesOfOneVertexAreOneWedge) {
  // Some exporters give every triangle corner its own glTF vertex; equal ones must not read as seams,
  // or nothing could collapse.
  const PrimitiveGeometry g = jt::test::seamed_sphere(12, 16);
  PrimitiveGeometry flat = g;
  for (auto& a : flat.attributes) {
    a.values.clear();
    for (const std::uint32_t i : g.indices) {
      const auto& src = *g.find(a.semantic);
      a.values.insert(a.values.end(), src.at(i), src.at(i) + src.components);
    }
  }
  for (std::size_t i = 0; i < flat.indices.size(); ++i) flat.indices[i] = static_cast<std::uint32_t>(i);
  const auto levels = jt::lod::simplify_primitive_chain(flat, {0.5});
  ASSERT_EQ(levels.size(), 1u);
  EXPECT_TRUE(levels[0].reached_target) << levels[0].limit_reason;
  EXPECT_LE(levels[0].geometry.num_vertices(), g.num_vertices());
  const auto same = jt::lod::simplify_primitive_chain(g, {0.5});
  EXPECT_EQ(levels[0].faces, same[0].faces);
}

TEST(SimplifyPrimitive, RejectsBrokenPrimitives) {
  PrimitiveGeometry g = jt::test::seamed_sphere(4, 6);
  g.indices.back() = static_cast<std::uint32_t>(g.num_vertices());
  EXPECT_THROW(jt::lod::simplify_primitive_chain(g, {0.5}), std::invalid_argument);
  g = jt::test::seamed_sphere(4, 6);
  g.attributes[3].values.pop_back();
  EXPECT_THROW(jt::lod::simplify_primitive_chain(g, {0.5}), std::invalid_argument);
  g = jt::test::seamed_sphere(4, 6);
  std::swap(g.attributes[0], g.attributes[1]);
  EXPECT_THROW(jt::lod::simplify_primitive_chain(g, {0.5}), std::invalid_argument);
}

}  // namespace
