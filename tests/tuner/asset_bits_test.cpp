// Right answers on assets: one position grid per asset (no cracks between meshes), attribute bits
// from what they feed (texels, degrees), and scores that stay "invisible" for near-copies of game
// topology (seams, non-manifold fans, coincident vertices, touching or overlapping primitives,
// degenerate triangles).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "codecs/attribute_bits.h"
#include "codecs/draco_primitive_codec.h"
#include "core/gltf_asset.h"
#include "core/primitives.h"
#include "support/cli_json.h"
#include "support/gltf_test_assets.h"
#include "support/primitive_glb.h"
#include "support/test_primitives.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json run_json(const std::vector<std::string>& args) { return jt::test::run_jodtune_json(args); }

// A height field with irregular columns (so quantization moves them) cut at x = 0.5 into two meshes.
std::vector<jt::test::GlbPiece> split_field() {
  std::vector<jt::test::GlbPiece> halves;
  for (int half = 0; half < 2; ++half) {
    jt::PrimitiveGeometry g;
    jt::VertexAttribute pos;
    pos.semantic = "POSITION";
    pos.components = 3;
    const int columns = 9, rows = 11;
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < columns; ++i) {
        const double t = double(i) / (columns - 1);
        const double x = half == 0 ? 0.5 * t * t : 0.5 + 0.5 * std::sqrt(t);  // both reach x = 0.5 exactly
        const double y = 0.0917 * j + 0.003 * std::sin(7.1 * j);
        pos.values.insert(pos.values.end(), {float(x), float(y), float(0.05 * std::sin(9 * x + 3 * y))});
      }
    for (int j = 0; j + 1 < rows; ++j)
      for (int i = 0; i + 1 < columns; ++i) {
        const std::uint32_t a = j * columns + i, b = a + 1, c = a + columns, d = c + 1;
        g.indices.insert(g.indices.end(), {a, b, d, a, d, c});
      }
    g.attributes.push_back(std::move(pos));
    halves.push_back({std::move(g), {0, 0, 0}});
  }
  return halves;
}

std::set<std::array<float, 3>> border_points(const jt::PrimitiveGeometry& g, float x, float tolerance) {
  std::set<std::array<float, 3>> out;
  const jt::VertexAttribute& p = g.attributes.front();
  for (std::size_t v = 0; v < p.count(); ++v)
    if (std::fabs(p.at(v)[0] - x) <= tolerance) out.insert({p.at(v)[0], p.at(v)[1], p.at(v)[2]});
  return out;
}

TEST(AssetBits, TwoMeshesCutFromOneShareTheirBorderAfterQp8) {
  jt::test::TempDir dir;
  const fs::path in = dir.file("split.glb"), out = dir.file("split.qp8.glb");
  jt::test::write_pieces_glb(in, split_field());
  run_json({"encode", in.string(), "--qp", "8", "--out", out.string(), "--json"});
  const jt::GltfAsset written = jt::read_gltf_asset(out.string());
  ASSERT_EQ(written.primitives.size(), 2u);
  // The border is x = 0.5, which quantization moves by less than a step of 1/255 of the side.
  const float step = 1.0f / 255.0f;
  const auto left = border_points(written.primitives[0].geometry, 0.5f, step);
  const auto right = border_points(written.primitives[1].geometry, 0.5f, step);
  ASSERT_EQ(left.size(), 11u);
  for (const auto& p : left) EXPECT_TRUE(right.count(p)) << "crack at y = " << p[1];
  // Each half on its own box (what Draco does by default) does open the border: the test can fail.
  const auto halves = split_field();
  jt::codecs::PrimitiveBits own;
  own.position = 8;
  const auto a = jt::codecs::encode_primitive(halves[0].geometry, own);
  const auto b = jt::codecs::encode_primitive(halves[1].geometry, own);
  const auto own_left = border_points(a.decoded, 0.5f, step),
             own_right = border_points(b.decoded, 0.5f, step);
  std::size_t matched = 0;
  for (const auto& p : own_left) matched += own_right.count(p);
  EXPECT_LT(matched, own_left.size());
}

TEST(AssetBits, TexcoordBitsFollowTheTexelsTheyAddress) {
  jt::test::TempDir dir;
  // 64 texels across a uv range of 1: 2^7 - 1 = 127 >= 64 > 2^6 - 1.
  const json grid = run_json({"encode", jt::test::textured_grid(dir.path() / "g", 8).path.string(), "--qp",
                              "12", "--out", dir.file("g.glb").string(), "--json"});
  const json& g = grid["asset"]["primitives"][0];
  EXPECT_EQ(g["qt"], 7);
  EXPECT_LE(g["attribute_bits"]["TEXCOORD_0"]["max_error"].get<double>(), 0.5);
  EXPECT_EQ(g["attribute_bits"]["TEXCOORD_0"]["unit"], "texels");
  // KHR_texture_transform's scale 2 doubles the texels the same range addresses: one bit more.
  const json tt = run_json({"encode", jt::test::texture_transform_material(dir.path() / "t").path.string(),
                            "--qp", "12", "--out", dir.file("t.glb").string(), "--json"});
  EXPECT_EQ(tt["asset"]["primitives"][0]["qt"], 8);
  // --qt forces.
  const json forced = run_json({"tune", jt::test::textured_grid(dir.path() / "f", 8).path.string(), "--qt",
                                "14", "--qp", "12", "--ratios", "1", "--json", "--best-effort", "--quiet"});
  EXPECT_EQ(forced["asset"]["primitives"][0]["qt"], 14);
  EXPECT_EQ(jt::codecs::texcoord_bits_for(1.0, 64.0), 7);
  EXPECT_EQ(jt::codecs::texcoord_bits_for(1.0, 63.0), 6);
  EXPECT_EQ(jt::codecs::texcoord_bits_for(1.0, 2048.0), 12);
  EXPECT_EQ(jt::codecs::texcoord_bits_for(1.0, 2047.0), 11);
}

// The predicted octahedral error is the decoded one: sequential encoding (speed 10) keeps the
// vertex order, so decoded normals can be compared one by one.
TEST(AssetBits, NormalBitsAreTheFewestWithinTheAngleOnDecodedNormals) {
  const jt::PrimitiveGeometry sphere = jt::test::seamed_sphere(24, 36);
  const jt::VertexAttribute& normals = *sphere.find("NORMAL");
  const jt::codecs::NormalBits nb = jt::codecs::normal_bits_for(normals, 0.5);
  EXPECT_LE(nb.max_error_deg, 0.5);
  EXPECT_GT(jt::codecs::octahedral_error_deg(normals, nb.bits - 1), 0.5);
  jt::codecs::PrimitiveBits bits;
  bits.speed = 10;
  bits.per_semantic = {{"NORMAL", nb.bits}};
  const jt::codecs::EncodedPrimitive e = jt::codecs::encode_primitive(sphere, bits);
  ASSERT_EQ(e.decoded.num_vertices(), sphere.num_vertices());
  const jt::VertexAttribute& back = *e.decoded.find("NORMAL");
  double worst = 0.0;
  for (std::size_t v = 0; v < normals.count(); ++v) {
    const float* a = normals.at(v);
    const float* b = back.at(v);
    const double dot = (double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2]) /
                       std::sqrt((double(a[0]) * a[0] + double(a[1]) * a[1] + double(a[2]) * a[2]) *
                                 (double(b[0]) * b[0] + double(b[1]) * b[1] + double(b[2]) * b[2]));
    worst = std::max(worst, std::acos(std::min(1.0, dot)) * 180.0 / 3.14159265358979323846);
  }
  EXPECT_NEAR(worst, nb.max_error_deg, 1e-3);
}

// Near-copies (Draco qp 16 on the asset's grid: at most 1.3e-5 of the side from the input, well within
// 1e-4 of the diagonal) of meshes with the topology games ship must predict "invisible" under both
// metrics: JOD above -0.1 at the default (closest) viewing.
TEST(AssetBits, NearCopiesOfGameTopologyScoreInvisible) {
  jt::test::TempDir dir;
  const jt::Mesh sphere = jt::make_icosphere(1.0, 3);
  std::vector<std::pair<std::string, std::vector<jt::test::GlbPiece>>> cases;
  {
    // UV, normal, colour and tangent seams with split vertices (the pieces are written as floats, so
    // the integer joints and colours are left out).
    jt::PrimitiveGeometry g = jt::test::seamed_sphere(24, 36);
    std::vector<jt::VertexAttribute> floats;
    for (const jt::VertexAttribute& a : g.attributes)
      if (a.component_type == jt::ComponentType::Float) floats.push_back(a);
    g.attributes = floats;
    cases.push_back({"seams", {{g, {0, 0, 0}}}});
  }
  {
    // Non-manifold: two fins on one edge of the sphere (that edge then has four faces).
    jt::PrimitiveGeometry g = jt::test::primitive_of(sphere);
    const std::uint32_t a = g.indices[0], b = g.indices[1], n = std::uint32_t(g.num_vertices());
    g.attributes[0].values.insert(g.attributes[0].values.end(), {0.f, 0.f, 2.f, 0.2f, 0.1f, 2.1f});
    g.indices.insert(g.indices.end(), {a, b, n, b, a, n + 1});
    cases.push_back({"non-manifold", {{g, {0, 0, 0}}}});
  }
  {
    // Coincident vertices: the upper half's vertices duplicated and moved by 1e-7, so the halves are
    // not welded in the input, but quantization welds them.
    jt::PrimitiveGeometry g = jt::test::primitive_of(sphere);
    const std::uint32_t n = std::uint32_t(g.num_vertices());
    std::vector<float> copy = g.attributes[0].values;
    for (float& v : copy) v += 1e-7f;
    g.attributes[0].values.insert(g.attributes[0].values.end(), copy.begin(), copy.end());
    for (std::size_t t = 0; t < g.indices.size(); t += 3) {
      const float z = g.attributes[0].values[3 * g.indices[t] + 2];
      if (z > 0)
        for (int k = 0; k < 3; ++k) g.indices[t + k] += n;
    }
    cases.push_back({"coincident", {{g, {0, 0, 0}}}});
  }
  {
    // Touching: the two halves of the sphere as two meshes sharing the equator's edges.
    std::vector<jt::test::GlbPiece> halves(2);
    for (int h = 0; h < 2; ++h) {
      jt::PrimitiveGeometry g = jt::test::primitive_of(sphere);
      std::vector<std::uint32_t> kept;
      for (std::size_t t = 0; t < g.indices.size(); t += 3) {
        const float z =
            (g.attributes[0].values[3 * g.indices[t] + 2] + g.attributes[0].values[3 * g.indices[t + 1] + 2] +
             g.attributes[0].values[3 * g.indices[t + 2] + 2]);
        if ((z > 0) == (h == 0)) kept.insert(kept.end(), g.indices.begin() + t, g.indices.begin() + t + 3);
      }
      g.indices = kept;
      halves[h].geometry = g;
    }
    cases.push_back({"touching", halves});
  }
  cases.push_back(
      {"overlapping",
       {{jt::test::primitive_of(sphere), {0, 0, 0}}, {jt::test::primitive_of(sphere), {0.6, 0.2, 0.1}}}});
  {
    // Degenerate: zero-area triangles (collinear corners, repeated corners) among the real ones.
    jt::PrimitiveGeometry g = jt::test::primitive_of(sphere);
    const std::uint32_t n = std::uint32_t(g.num_vertices());
    const float* a = g.attributes[0].at(g.indices[0]);
    const float* b = g.attributes[0].at(g.indices[1]);
    const std::vector<float> mid = {0.5f * (a[0] + b[0]), 0.5f * (a[1] + b[1]), 0.5f * (a[2] + b[2])};
    g.attributes[0].values.insert(g.attributes[0].values.end(), mid.begin(), mid.end());
    g.indices.insert(g.indices.end(),
                     {g.indices[0], n, g.indices[1], g.indices[3], g.indices[3], g.indices[4]});
    cases.push_back({"degenerate", {{g, {0, 0, 0}}}});
  }
  for (const auto& [name, pieces] : cases) {
    const fs::path in = dir.file(name + ".glb");
    jt::test::write_pieces_glb(in, pieces);
    const json r = run_json({"tune", in.string(), "--qp", "16", "--ratios", "1", "--metric", "msdm2,fmpd",
                             "--json", "--best-effort", "--quiet"});
    ASSERT_TRUE(r.is_object()) << name;
    const json& c = r["candidates"][0];
    EXPECT_GT(c["jod_msdm2"].get<double>(), -0.1) << name << ": MSDM2 " << c["msdm2"];
    EXPECT_GT(c["jod_fmpd"].get<double>(), -0.1) << name << ": FMPD " << c["fmpd"];
  }
}

// What the asset path promises on the shared assets: a qp 16 copy scores MSDM2 <= 0.05 and FMPD <= 0.005,
// tune at default settings finds a candidate within budget, and every textured primitive's qt follows the
// half-texel rule.
TEST(AssetBits, SharedAssetsScoreInvisibleAtQp16AndTuneWithinBudget) {
  JT_REQUIRE_SHARED();
  jt::test::TempDir dir;
  for (const char* name : {"Duck.glb", "Avocado.glb", "CesiumMan.glb", "BoxTextured.glb"}) {
    const fs::path path = jt::test::shared_dir() / "assets" / name;
    if (!fs::exists(path)) GTEST_SKIP() << path << " is absent";
    const json copy = run_json({"tune", path.string(), "--qp", "16", "--ratios", "1", "--metric",
                                "msdm2,fmpd", "--json", "--best-effort", "--quiet"});
    EXPECT_LE(copy["candidates"][0]["msdm2"].get<double>(), 0.05) << name;
    EXPECT_LE(copy["candidates"][0]["fmpd"].get<double>(), 0.005) << name;
    const jt::test::CliResult r = jt::test::run_jodtune({"tune", path.string(), "--json", "--quiet"});
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
    if (r.exit_code != 0) continue;
    const json report = json::parse(r.out);
    EXPECT_TRUE(report["within_budget"].get<bool>()) << name;
    const jt::GltfAsset asset = jt::read_gltf_asset(path.string());
    for (const json& p : report["asset"]["primitives"]) {
      // A primitive kept as read (codec "input") has no bits of the tune's.
      const json t = p["attribute_bits"].value("TEXCOORD_0", json());
      if (t.is_null() || t["unit"] != "texels") continue;
      EXPECT_LE(t["max_error"].get<double>(), 0.5) << name;
      // One bit fewer would exceed half a texel: the fewest bits.
      const int bits = t["bits"].get<int>();
      EXPECT_GT(t["max_error"].get<double>() * (std::ldexp(1.0, bits) - 1) / (std::ldexp(1.0, bits - 1) - 1),
                0.5)
          << name;
    }
  }
}

}  // namespace
