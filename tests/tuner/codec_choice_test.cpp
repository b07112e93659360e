// The codec each tuned primitive is written with (tuner/primitive_encoding.h): under --codec auto the
// fewest bytes of Draco, meshopt and the primitive's encoding as read, the judge scoring that
// codec's decoded geometry; a forced codec respected; and a tuned file never larger than its input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "core/file_bytes.h"
#include "core/gltf_asset.h"
#include "core/meshopt_views.h"
#include "support/cli_json.h"
#include "support/gltf_test_assets.h"
#include "support/meshopt_test_assets.h"
#include "support/test_support.h"
#include "tuner/asset_candidates.h"
#include "tuner/asset_report.h"
#include "tuner/candidate_grid.h"
#include "tuner/tune.h"
#include "tuner/tune_input.h"

namespace {

namespace fs = std::filesystem;
using jt::codecs::CodecChoice;
using nlohmann::json;

std::shared_ptr<const jt::GltfAsset> read_asset(const fs::path& path) {
  return std::make_shared<jt::GltfAsset>(jt::read_gltf_asset(path.string()));
}

jt::codecs::EncodeOptions options_with(CodecChoice codec, int qp = 11) {
  jt::codecs::EncodeOptions o;
  o.codec = codec;
  o.qp = qp;
  return o;
}

// Whether the primitive's POSITION accessor reads an EXT_meshopt_compression view.
bool reads_meshopt(const jt::GltfAsset& asset, const jt::AssetPrimitive& p) {
  const json& prim = asset.doc["meshes"][p.mesh]["primitives"][p.primitive];
  const json& acc = asset.doc["accessors"][prim["attributes"]["POSITION"].get<std::size_t>()];
  return acc.contains("bufferView") &&
         jt::gltf::is_meshopt_view(asset.doc["bufferViews"][acc["bufferView"].get<std::size_t>()]);
}

void expect_same_geometry(const jt::PrimitiveGeometry& a, const jt::PrimitiveGeometry& b,
                          const std::string& what) {
  ASSERT_EQ(a.attributes.size(), b.attributes.size()) << what;
  // By semantic: Draco's decoder lists attributes in its own order.
  for (const jt::VertexAttribute& x : a.attributes) {
    const auto y = std::find_if(b.attributes.begin(), b.attributes.end(),
                                [&](const jt::VertexAttribute& v) { return v.semantic == x.semantic; });
    ASSERT_NE(y, b.attributes.end()) << what << " " << x.semantic;
    EXPECT_EQ(x.values, y->values) << what << " " << x.semantic;
  }
  EXPECT_EQ(a.indices, b.indices) << what;
}

// skinned_tube_and_box, each codec forced and then auto: auto writes each primitive in whichever
// costs fewer bytes (with weights at the bits their rule gives, Draco for both here; meshopt won the
// tube while Draco kept weights lossless), and the file holds exactly what was judged.
TEST(CodecChoice, AutoWritesEachPrimitiveInItsSmallerCodecAndTheJudgeSeesWhatIsWritten) {
  jt::test::TempDir dir;
  const auto asset = read_asset(jt::test::skinned_tube_and_box(dir.path(), 2.0).path);
  jt::tuner::AssetSource source(asset);
  source.build_levels({1.0}, {});
  for (CodecChoice forced : {CodecChoice::Meshopt, CodecChoice::Draco}) {
    const auto options = options_with(forced);
    const jt::codecs::Encoded encoded = source.encode(0, options);
    const fs::path out = dir.file(std::string(forced == CodecChoice::Meshopt ? "meshopt" : "draco") + ".glb");
    EXPECT_EQ(source.write(0, options, out.string()), encoded.glb_bytes);
    const jt::GltfAsset written = jt::read_gltf_asset(out.string());
    ASSERT_EQ(written.primitives.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(reads_meshopt(written, written.primitives[i]), forced == CodecChoice::Meshopt) << i;
      EXPECT_EQ(written.primitives[i].draco, forced == CodecChoice::Draco) << i;
      expect_same_geometry(written.primitives[i].geometry, encoded.primitives[i],
                           "forced, primitive " + std::to_string(i));
    }
  }
  const auto options = options_with(CodecChoice::Auto);
  const jt::tuner::AssetOutcome outcome = source.describe(0, options);
  ASSERT_EQ(outcome.primitives.size(), 2u);
  for (const jt::tuner::PrimitiveOutcome& p : outcome.primitives) {
    ASSERT_TRUE(p.tuned);
    ASSERT_GT(p.draco_bytes, 0u);
    ASSERT_GT(p.meshopt_bytes, 0u);
    const std::size_t best = std::min(p.draco_bytes, p.meshopt_bytes);
    if (p.codec != "input") {
      EXPECT_EQ(p.codec, p.draco_bytes == best ? "draco" : "meshopt");
    }
    if (p.input_bytes) {
      EXPECT_EQ(p.codec == "input", p.input_bytes <= best);
    }
  }
  EXPECT_EQ(outcome.primitives[0].codec, "draco");
  EXPECT_EQ(outcome.primitives[1].codec, "draco");
  EXPECT_GT(outcome.decode_seconds_draco, 0.0);

  // The file holds what was judged: each primitive read back is the candidate's decoded geometry.
  const jt::codecs::Encoded encoded = source.encode(0, options);
  const fs::path out = dir.file("mixed.glb");
  const std::size_t bytes = source.write(0, options, out.string());
  EXPECT_EQ(bytes, encoded.glb_bytes);
  const jt::GltfAsset written = jt::read_gltf_asset(out.string());
  ASSERT_EQ(written.primitives.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(reads_meshopt(written, written.primitives[i]), outcome.primitives[i].codec == "meshopt") << i;
    EXPECT_EQ(written.primitives[i].draco, outcome.primitives[i].codec == "draco") << i;
  }
  for (std::size_t i = 0; i < 2; ++i)
    expect_same_geometry(written.primitives[i].geometry, encoded.primitives[i],
                         "primitive " + std::to_string(i));
}

TEST(CodecChoice, AForcedCodecIsRespected) {
  jt::test::TempDir dir;
  const auto asset = read_asset(jt::test::skinned_tube_and_box(dir.path(), 2.0).path);
  jt::tuner::AssetSource source(asset);
  source.build_levels({1.0}, {});
  for (const CodecChoice codec : {CodecChoice::Draco, CodecChoice::Meshopt}) {
    const jt::tuner::AssetOutcome o = source.describe(0, options_with(codec));
    EXPECT_EQ(o.codec_choice, jt::codecs::to_string(codec));
    for (const jt::tuner::PrimitiveOutcome& p : o.primitives) {
      EXPECT_EQ(p.codec, jt::codecs::to_string(codec));
      EXPECT_EQ(p.input_bytes, 0u) << "a forced codec never keeps the input";
      EXPECT_TRUE(p.codec_note.empty()) << p.codec_note;
    }
    const fs::path out = dir.file(jt::codecs::to_string(codec) + ".glb");
    source.write(0, options_with(codec), out.string());
    const jt::GltfAsset written = jt::read_gltf_asset(out.string());
    for (const jt::AssetPrimitive& p : written.primitives) {
      EXPECT_EQ(p.draco, codec == CodecChoice::Draco);
      EXPECT_EQ(reads_meshopt(written, p), codec == CodecChoice::Meshopt);
    }
  }
  // The CLI's flag reaches the written file.
  const fs::path out = dir.file("cli.glb");
  const json r = jt::test::run_jodtune_json(
      {"tune", (dir.path() / "skinned_tube_and_box.glb").string(), "--out", out.string(), "--json", "--quiet",
       "--best-effort", "--images", "keep", "--metric", "msdm2,fmpd", "--codec", "meshopt"});
  EXPECT_EQ(r["asset"]["codec"]["choice"], "meshopt");
  EXPECT_EQ(r["asset"]["codec"]["primitives"], json({{"meshopt", 2}}));
  EXPECT_FALSE(r["asset"]["kept_input"].get<bool>());
  // The written file's decoding, timed with meshoptimizer's decoder: no Draco stream in it.
  const json& decode = r["asset"]["decode_seconds"];
  EXPECT_GT(decode["meshopt"].get<double>(), 0.0);
  EXPECT_EQ(decode["draco"].get<double>(), 0.0);
  EXPECT_EQ(decode["measured_on"].get<std::string>().rfind("the written file: 0 Draco streams", 0), 0u)
      << decode["measured_on"];
  for (const json& p : r["asset"]["primitives"]) EXPECT_FALSE(p["codec_bytes"]["meshopt"].is_null());
  const jt::GltfAsset written = jt::read_gltf_asset(out.string());
  for (const jt::AssetPrimitive& p : written.primitives) EXPECT_TRUE(reads_meshopt(written, p));
}

// Where meshopt cannot take the primitive it is written with Draco, and the report says why.
TEST(CodecChoice, MeshoptFallsBackToDracoWithAReason) {
  jt::test::TempDir dir;
  const auto asset = read_asset(jt::test::textured_grid(dir.path(), 6).path);
  jt::tuner::AssetSource source(asset);
  source.build_levels({1.0}, {});
  // 28 bits over the asset's side: finer than the 24 mantissa bits the meshopt codec stores.
  const jt::tuner::AssetOutcome o = source.describe(0, options_with(CodecChoice::Meshopt, 28));
  ASSERT_EQ(o.primitives.size(), 1u);
  EXPECT_EQ(o.primitives[0].codec, "draco");
  EXPECT_NE(o.primitives[0].codec_note.find("more than meshopt's 24"), std::string::npos)
      << o.primitives[0].codec_note;
  const json j = jt::tuner::asset_json(o);
  EXPECT_EQ(j["primitives"][0]["codec_note"], o.primitives[0].codec_note);
  EXPECT_NE(jt::tuner::asset_summary(o).find("more than meshopt's 24"), std::string::npos);
}

// KHR_mesh_quantization's integer positions: meshopt would keep them off the asset's grid.
TEST(CodecChoice, IntegerPositionsAreWrittenWithDracoUnderMeshopt) {
  jt::test::TempDir dir;
  // A 3x3-vertex grid, SHORT positions, UNSIGNED_SHORT indices.
  std::string bin;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) {
      const std::int16_t v[4] = {std::int16_t(100 * x), std::int16_t(100 * y), std::int16_t(10 * x * y), 0};
      bin.append(reinterpret_cast<const char*>(v), sizeof v);
    }
  std::vector<std::uint16_t> idx;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      const std::uint16_t a = std::uint16_t(3 * y + x), b = std::uint16_t(a + 1), c = std::uint16_t(a + 3),
                          d = std::uint16_t(a + 4);
      for (std::uint16_t i : {a, b, d, a, d, c}) idx.push_back(i);
    }
  const std::size_t positions_bytes = bin.size();
  bin.append(reinterpret_cast<const char*>(idx.data()), idx.size() * 2);
  const json doc = {
      {"asset", {{"version", "2.0"}}},
      {"extensionsUsed", {"KHR_mesh_quantization"}},
      {"extensionsRequired", {"KHR_mesh_quantization"}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
      {"buffers", {{{"byteLength", bin.size()}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", positions_bytes}, {"byteStride", 8}},
        {{"buffer", 0}, {"byteOffset", positions_bytes}, {"byteLength", idx.size() * 2}}}},
      {"accessors",
       {{{"bufferView", 0},
         {"componentType", 5122},
         {"count", 9},
         {"type", "VEC3"},
         {"min", {0, 0, 0}},
         {"max", {200, 200, 40}}},
        {{"bufferView", 1}, {"componentType", 5123}, {"count", idx.size()}, {"type", "SCALAR"}}}}};
  const fs::path path = dir.file("int_positions.glb");
  jt::write_file_atomically(path.string(), jt::test::glb_of_text(doc.dump(), bin));
  const auto asset = read_asset(path);
  ASSERT_EQ(asset->primitives.size(), 1u);
  ASSERT_TRUE(asset->primitives[0].tuned) << asset->primitives[0].reason;
  // The input itself (QEM levels need float positions).
  const jt::tuner::AssetSource source(asset);
  const jt::tuner::AssetOutcome o = source.describe(SIZE_MAX, options_with(CodecChoice::Meshopt));
  EXPECT_EQ(o.primitives[0].codec, "draco");
  EXPECT_NE(o.primitives[0].codec_note.find("integer positions"), std::string::npos)
      << o.primitives[0].codec_note;
}

// A primitive already encoded tighter than any candidate keeps its own encoding (replacement
// none), and the judge sees the input's geometry, which for a Draco input is the reference.
TEST(CodecChoice, APrimitiveEncodedTighterThanTheCandidatesIsKeptAsRead) {
  jt::test::TempDir dir;
  const fs::path tight = dir.file("tight.glb");
  // Draco at 6 position bits and 6 texture-coordinate bits: below anything tune's grid tries.
  const jt::test::CliResult enc =
      jt::test::run_jodtune({"encode", jt::test::textured_grid(dir.path(), 24).path.string(), "--out",
                             tight.string(), "--qp", "6", "--qt", "6", "--qn", "6"});
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  const auto asset = read_asset(tight);
  ASSERT_TRUE(asset->primitives[0].draco);
  jt::tuner::AssetSource source(asset);
  source.build_levels({1.0}, {});
  const auto options = options_with(CodecChoice::Auto, 12);
  const jt::tuner::AssetOutcome o = source.describe(0, options);
  const jt::tuner::PrimitiveOutcome& p = o.primitives[0];
  EXPECT_EQ(p.codec, "input");
  EXPECT_LE(p.input_bytes, std::min(p.draco_bytes, p.meshopt_bytes));
  EXPECT_EQ(p.bytes_out, p.bytes_in);
  const jt::codecs::Encoded e = source.encode(0, options);
  expect_same_geometry(e.primitives[0], asset->primitives[0].geometry, "kept primitive");
  // Forced Draco re-encodes it, larger.
  const jt::tuner::AssetOutcome forced = source.describe(0, options_with(CodecChoice::Draco, 12));
  EXPECT_EQ(forced.primitives[0].codec, "draco");
  EXPECT_GT(forced.primitives[0].bytes_out, p.bytes_in);

  // The tune's file is no larger than the input, primitive by primitive and whole.
  const fs::path out = dir.file("tuned.glb");
  const json r = jt::test::run_jodtune_json({"tune", tight.string(), "--out", out.string(), "--json",
                                             "--quiet", "--best-effort", "--metric", "msdm2,fmpd"});
  EXPECT_LE(fs::file_size(out), fs::file_size(tight));
  EXPECT_EQ(r["asset"]["output_bytes"].get<std::size_t>(), fs::file_size(out));
  for (const json& q : r["asset"]["primitives"])
    EXPECT_LE(q["bytes_out"].get<std::size_t>(), q["bytes_in"].get<std::size_t>()) << q;
}

// Candidates whose every primitive is kept as read decode alike whatever their qp: the digest
// (tuner/candidate_grid.h) sees one geometry, so one is scored and the rest take its judgement
// with their own bytes.
TEST(CodecChoice, CandidatesKeptAsReadAreScoredOnce) {
  jt::test::TempDir dir;
  const fs::path tight = dir.file("tight.glb");
  const jt::test::CliResult enc =
      jt::test::run_jodtune({"encode", jt::test::textured_grid(dir.path(), 24).path.string(), "--out",
                             tight.string(), "--qp", "6", "--qt", "6", "--qn", "6"});
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  const jt::tuner::TuneInput input = jt::tuner::load_tune_input(tight.string());
  jt::tuner::TuneOptions o;
  o.progress = nullptr;
  o.grid.ratios = {1};
  o.grid.qps = {9, 11, 13};
  o.grid.metric = jt::tuner::MetricChoice::Both;
  o.search.mode = jt::tuner::SearchMode::Exhaustive;
  o.images.mode = jt::tuner::ImageMode::Keep;
  const jt::tuner::TuneRun run =
      jt::tuner::tune(input.loaded.mesh, o, input.source(o.grid.attributes, o.grid.encode));
  const jt::tuner::CandidateGrid& grid = *run.grid;
  const auto& source = dynamic_cast<const jt::tuner::AssetSource&>(grid.source());
  std::set<std::string> digests;
  std::size_t copies = 0;
  for (std::size_t q = 0; q < o.grid.qps.size(); ++q) {
    jt::codecs::EncodeOptions e = o.grid.encode;
    e.qp = o.grid.qps[q];
    ASSERT_EQ(source.describe(0, e).primitives[0].codec, "input") << "qp " << e.qp;
    ASSERT_TRUE(grid.evaluated({0, q}));
    digests.insert(jt::tuner::geometry_digest(grid.encoded({0, q})));
    const jt::tuner::CandidateRecord& r = grid.record({0, q});
    EXPECT_EQ(r.judgement.jod, grid.record({0, 0}).judgement.jod);
    if (q > 0) copies += r.seconds == 0.0;
  }
  EXPECT_EQ(digests.size(), 1u);
  EXPECT_EQ(copies, o.grid.qps.size() - 1);
}

// When every candidate within budget makes a larger file, the input is written unchanged (a .glb
// byte for byte) and the report says so and why; a forced codec writes its candidate anyway.
TEST(CodecChoice, TheFileIsNeverLargerThanTheInput) {
  jt::test::TempDir dir;
  const fs::path in = jt::test::two_mesh_scene(dir.path()).path;
  const fs::path out = dir.file("auto.glb");
  const json r = jt::test::run_jodtune_json({"tune", in.string(), "--out", out.string(), "--json", "--quiet",
                                             "--best-effort", "--metric", "msdm2,fmpd", "--images", "keep"});
  const json& a = r["asset"];
  ASSERT_TRUE(a["kept_input"].get<bool>()) << a.dump();
  EXPECT_NE(a["kept_input_reason"].get<std::string>().find("larger than the input"), std::string::npos);
  EXPECT_EQ(jt::read_file_bytes(out.string()), jt::read_file_bytes(in.string()));
  EXPECT_EQ(a["output_bytes"].get<std::size_t>(), fs::file_size(in));
  EXPECT_EQ(a["codec"]["primitives"], json({{"input", 2}}));
  for (const json& p : a["primitives"]) EXPECT_EQ(p["codec"], "input");

  const fs::path forced = dir.file("draco.glb");
  const json d = jt::test::run_jodtune_json({"tune", in.string(), "--out", forced.string(), "--json",
                                             "--quiet", "--best-effort", "--metric", "msdm2,fmpd", "--images",
                                             "keep", "--codec", "draco"});
  EXPECT_FALSE(d["asset"]["kept_input"].get<bool>());
  EXPECT_GT(fs::file_size(forced), fs::file_size(in)) << "the case this test is about: Draco makes it larger";
  for (const json& p : d["asset"]["primitives"]) EXPECT_EQ(p["codec"], "draco");
}

// Shared BrainStem (59 small skinned Draco primitives): tuned larger than it came in before the
// codec choice; now no larger, file and geometry.
TEST(CodecChoice, BrainStemIsNoLargerThanItCameIn) {
  JT_REQUIRE_SHARED();
  const fs::path in = jt::test::shared_dir() / "assets" / "BrainStem.glb";
  if (!fs::exists(in)) GTEST_SKIP() << in << " is absent";
  jt::test::TempDir dir;
  const fs::path out = dir.file("brainstem.glb");
  const json r = jt::test::run_jodtune_json(
      {"tune", in.string(), "--out", out.string(), "--json", "--quiet", "--metric", "msdm2,fmpd"});
  EXPECT_LE(fs::file_size(out), fs::file_size(in));
  EXPECT_LE(r["asset"]["geometry_bytes_out"].get<std::size_t>(),
            r["asset"]["geometry_bytes_in"].get<std::size_t>());
}

TEST(CodecChoice, BareMeshesRefuseMeshopt) {
  jt::test::TempDir dir;
  const fs::path obj = dir.file("tetra.obj");
  jt::write_file_atomically(obj.string(),
                            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n");
  const jt::test::CliResult r = jt::test::run_jodtune(
      {"tune", obj.string(), "--codec", "meshopt", "--metric", "msdm2,fmpd", "--quiet", "--best-effort"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("meshopt takes glTF assets"), std::string::npos) << r.err;
  const jt::test::CliResult bad = jt::test::run_jodtune({"tune", obj.string(), "--codec", "zstd"});
  EXPECT_NE(bad.exit_code, 0);
}

}  // namespace
