// glTF assets through the commands that write meshes (tune, encode, simplify, lod, tune-all): only the
// tuned geometry changes; everything else comes out as it went in, and the report tells the truth
// about the file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/file_bytes.h"
#include "core/gltf_asset.h"
#include "core/meshopt_views.h"
#include "support/cli_json.h"
#include "support/gltf_test_assets.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json run_json(const std::vector<std::string>& args) { return jt::test::run_jodtune_json(args); }

std::size_t files_bytes(const fs::path& dir) {
  std::size_t total = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) total += e.file_size();
  return total;
}

// An accessor as what it holds (its description without its place, and its bytes), so documents
// whose accessors were renumbered by compaction compare by content.
json accessor_content(const jt::GltfAsset& asset, std::size_t a) {
  json acc = asset.doc["accessors"][a];
  const json& view = asset.doc["bufferViews"][acc["bufferView"].get<std::size_t>()];
  const std::string& buffer = asset.buffers[view["buffer"].get<std::size_t>()];
  const std::size_t offset = acc.value("byteOffset", std::size_t(0));
  const std::string bytes = buffer.substr(view.value("byteOffset", std::size_t(0)) + offset,
                                          view["byteLength"].get<std::size_t>() - offset);
  acc.erase("bufferView");
  acc.erase("byteOffset");
  acc["bytes"] = std::vector<std::uint8_t>(bytes.begin(), bytes.end());
  return acc;
}

// Skins and animations with their accessor references replaced by the accessors' content.
json resolved(const jt::GltfAsset& asset, const char* key) {
  json list = asset.doc.value(key, json());
  if (!list.is_array()) return list;
  for (json& item : list) {
    if (item.contains("inverseBindMatrices"))
      item["inverseBindMatrices"] = accessor_content(asset, item["inverseBindMatrices"].get<std::size_t>());
    if (item.contains("samplers"))
      for (json& s : item["samplers"]) {
        s["input"] = accessor_content(asset, s["input"].get<std::size_t>());
        s["output"] = accessor_content(asset, s["output"].get<std::size_t>());
      }
  }
  return list;
}

// What must come out as it went in, whatever was tuned.
void expect_kept(const jt::GltfAsset& in, const jt::GltfAsset& out, const std::string& what) {
  for (const char* key :
       {"asset", "scene", "scenes", "nodes", "cameras", "materials", "textures", "samplers"})
    EXPECT_EQ(out.doc.value(key, json()), in.doc.value(key, json())) << what << ": " << key;
  for (const char* key : {"skins", "animations"})
    EXPECT_EQ(resolved(out, key), resolved(in, key)) << what << ": " << key;
  ASSERT_EQ(out.images.size(), in.images.size()) << what;
  for (std::size_t i = 0; i < in.images.size(); ++i)
    EXPECT_EQ(out.images[i].bytes, in.images[i].bytes) << what;
  ASSERT_EQ(out.primitives.size(), in.primitives.size()) << what;
  for (std::size_t i = 0; i < in.primitives.size(); ++i) {
    const json& a = in.doc["meshes"][in.primitives[i].mesh]["primitives"][in.primitives[i].primitive];
    const json& b = out.doc["meshes"][out.primitives[i].mesh]["primitives"][out.primitives[i].primitive];
    EXPECT_EQ(b.value("material", json()), a.value("material", json())) << what;
    for (const auto& item : a["attributes"].items())
      EXPECT_TRUE(b["attributes"].contains(item.key())) << what << " " << item.key();
  }
}

TEST(AssetCli, TuneKeepsTexturesNodesAndCamerasAndReportsTheFilesBytes) {
  jt::test::TempDir dir;
  for (const auto& a :
       {jt::test::textured_grid(dir.path() / "g", 24), jt::test::two_mesh_scene(dir.path() / "s"),
        jt::test::texture_transform_material(dir.path() / "t")}) {
    const fs::path out = dir.file(a.path.stem().string() + ".out.glb"), report = dir.file("report.json");
    // Images kept: this is about the geometry (image_search_test.cpp tunes them).
    const json r = run_json({"tune", a.path.string(), "--out", out.string(), "--report", report.string(),
                             "--json", "--best-effort", "--quiet", "--images", "keep"});
    ASSERT_TRUE(fs::exists(out)) << a.path;
    const jt::GltfAsset in = jt::read_gltf_asset(a.path.string()),
                        written = jt::read_gltf_asset(out.string());
    expect_kept(in, written, a.path.string());
    const json& asset = r["asset"];
    // Each tuned primitive in the codec the report names (tuner/primitive_encoding.h).
    for (std::size_t i = 0; i < written.primitives.size(); ++i) {
      const std::string codec = asset["primitives"][i]["codec"];
      const jt::AssetPrimitive& p = written.primitives[i];
      const json& prim = written.doc["meshes"][p.mesh]["primitives"][p.primitive];
      const json& view =
          written.doc["bufferViews"]
                     [written.doc["accessors"][prim["attributes"]["POSITION"].get<std::size_t>()].value(
                         "bufferView", std::size_t(0))];
      EXPECT_EQ(p.draco, codec == "draco" || (codec == "input" && in.primitives[i].draco))
          << a.path << " " << i;
      if (codec == "meshopt") {
        EXPECT_TRUE(jt::gltf::is_meshopt_view(view)) << a.path << " " << i;
      }
    }
    EXPECT_EQ(asset["output_bytes"].get<std::size_t>(), fs::file_size(out));
    EXPECT_EQ(asset["input_bytes"].get<std::size_t>(), fs::file_size(a.path));
    EXPECT_EQ(asset["image_bytes"].get<std::size_t>(), in.image_bytes());
    EXPECT_EQ(asset["primitives"].size(), in.primitives.size());
    EXPECT_EQ(json::parse(jt::read_file_bytes(report.string()))["asset"], asset);
    // Baselines are whole files too: images included.
    for (const json& b : r["baselines"])
      EXPECT_GT(b["bytes"].get<std::size_t>(), in.image_bytes()) << b["name"];
  }
}

TEST(AssetCli, SkinnedStripKeepsValidJointsAndWeightsAtEveryLevel) {
  jt::test::TempDir dir;
  const auto a = jt::test::skinned_strip(dir.path());
  const fs::path out = dir.file("strip.glb");
  run_json({"tune", a.path.string(), "--out", out.string(), "--json", "--best-effort", "--quiet"});
  const jt::GltfAsset in = jt::read_gltf_asset(a.path.string()), written = jt::read_gltf_asset(out.string());
  expect_kept(in, written, "skinned strip");
  // Every level of the chain, uncompressed: whole input vertices, so joints and weights stay valid.
  const json chain = run_json({"simplify", a.path.string(), "--chain", "--ratios", "1,0.5,0.25", "--out-dir",
                               (dir.path() / "levels").string(), "--json"});
  for (const json& level : chain["levels"]) {
    const jt::GltfAsset l = jt::read_gltf_asset(level["file"].get<std::string>());
    expect_kept(in, l, level["file"].get<std::string>());
    const jt::VertexAttribute* joints = l.primitives[0].geometry.find("JOINTS_0");
    const jt::VertexAttribute* weights = l.primitives[0].geometry.find("WEIGHTS_0");
    ASSERT_TRUE(joints && weights);
    for (std::size_t v = 0; v < weights->count(); ++v) {
      EXPECT_NEAR(weights->at(v)[0] + weights->at(v)[1] + weights->at(v)[2] + weights->at(v)[3], 1.0, 1e-6);
      for (int k = 0; k < 4; ++k) EXPECT_LT(joints->at(v)[k], 3.0f);
    }
  }
}

TEST(AssetCli, MorphTargetPrimitiveStaysByteIdenticalAndTheReportSaysWhy) {
  jt::test::TempDir dir;
  const auto a = jt::test::morph_primitive(dir.path());
  const fs::path out = dir.file("m.glb");
  const jt::test::CliResult r =
      jt::test::run_jodtune({"encode", a.path.string(), "--qp", "12", "--out", out.string(), "--json"});
  // Nothing in it can be tuned: the encoder says so rather than writing a copy.
  if (r.exit_code == 0) {
    const jt::GltfAsset in = jt::read_gltf_asset(a.path.string()),
                        written = jt::read_gltf_asset(out.string());
    EXPECT_EQ(written.doc["meshes"], in.doc["meshes"]);
    EXPECT_FALSE(written.primitives[0].tuned);
  } else {
    EXPECT_NE(r.err.find("morph"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(AssetCli, GltfOutputIsGltfBinAndImagesAndItsSizeIsAllOfThem) {
  jt::test::TempDir dir;
  const auto a = jt::test::external_gltf(dir.path() / "in");
  fs::create_directories(dir.path() / "out");
  const fs::path out = dir.path() / "out" / "tuned.gltf";
  const json r = run_json({"tune", a.path.string(), "--out", out.string(), "--json", "--best-effort",
                           "--quiet", "--images", "keep"});
  EXPECT_TRUE(fs::exists(dir.path() / "out" / "tuned.bin"));
  EXPECT_TRUE(fs::exists(dir.path() / "out" / "texture.png"));
  EXPECT_EQ(r["asset"]["output_bytes"].get<std::size_t>(), files_bytes(dir.path() / "out"));
  expect_kept(jt::read_gltf_asset(a.path.string()), jt::read_gltf_asset(out.string()), "external gltf");
}

TEST(AssetCli, EncodeSimplifyAndLodWriteAssets) {
  jt::test::TempDir dir;
  const auto a = jt::test::textured_grid(dir.path(), 16);
  const jt::GltfAsset in = jt::read_gltf_asset(a.path.string());
  run_json({"encode", a.path.string(), "--qp", "14", "--out", dir.file("e.glb").string(), "--json"});
  expect_kept(in, jt::read_gltf_asset(dir.file("e.glb").string()), "encode");
  run_json({"simplify", a.path.string(), "--ratio", "0.5", "--out", dir.file("s.glb").string(), "--json"});
  const jt::GltfAsset s = jt::read_gltf_asset(dir.file("s.glb").string());
  expect_kept(in, s, "simplify");
  EXPECT_LT(s.primitives[0].geometry.num_triangles(), in.primitives[0].geometry.num_triangles());
  // Images kept: lod_images_test.cpp sizes them for each level's distance.
  const json lod = run_json(
      {"lod", a.path.string(), "--out-dir", (dir.path() / "lod").string(), "--json", "--images", "keep"});
  for (const json& level : lod["levels"])
    expect_kept(in, jt::read_gltf_asset((dir.path() / "lod" / level["file"].get<std::string>()).string()),
                "lod");
}

TEST(AssetCli, TuneAllWritesTheTunedAssetsMirroringTheInputTree) {
  jt::test::TempDir dir;
  jt::test::textured_grid(dir.path() / "in" / "a", 8);
  jt::test::two_mesh_scene(dir.path() / "in" / "b" / "c");
  const fs::path out = dir.path() / "out";
  const jt::test::CliResult r = jt::test::run_jodtune(
      {"tune-all", (dir.path() / "in").string(), "--out-dir", out.string(), "--quiet", "--best-effort"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "a" / "textured_grid.glb"));
  EXPECT_TRUE(fs::exists(out / "b" / "c" / "two_mesh_scene.glb"));
  EXPECT_TRUE(fs::exists(out / "summary.csv"));
  // --reports-only keeps the old behaviour.
  const fs::path reports = dir.path() / "reports";
  EXPECT_EQ(jt::test::run_jodtune({"tune-all", (dir.path() / "in").string(), "--out-dir", reports.string(),
                                   "--quiet", "--reports-only"})
                .exit_code,
            0);
  EXPECT_FALSE(fs::exists(reports / "a" / "textured_grid.glb"));
}

TEST(AssetCli, BadAssetsExitOneWithOneLineAndWriteNothing) {
  jt::test::TempDir dir;
  const auto a = jt::test::external_gltf(dir.path() / "in");
  fs::remove(dir.path() / "in" / "texture.png");
  const fs::path out = dir.file("never.glb");
  for (const char* command : {"tune", "encode", "simplify"}) {
    std::vector<std::string> args = {command, a.path.string(), "--out", out.string()};
    if (std::string(command) == "encode") args.insert(args.end(), {"--qp", "11"});
    if (std::string(command) == "simplify") args.insert(args.end(), {"--ratio", "0.5"});
    const jt::test::CliResult r = jt::test::run_jodtune(args);
    EXPECT_EQ(r.exit_code, 1) << command << ": " << r.err;
    EXPECT_NE(r.err.find(a.path.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("texture.png"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(AssetCli, InfoDescribesTheScene) {
  jt::test::TempDir dir;
  const json info = run_json({"info", jt::test::two_mesh_scene(dir.path()).path.string(), "--json"});
  const json& s = info["scene"];
  EXPECT_EQ(s["meshes"], 2);
  EXPECT_EQ(s["nodes"], 4);
  EXPECT_EQ(s["cameras"], 1);
  EXPECT_EQ(s["primitives"].size(), 2u);
  EXPECT_EQ(s["primitives"][0]["mode"], 4);
  EXPECT_EQ(s["primitives"][0]["draco"], false);
  const json t = run_json({"info", jt::test::textured_quad(dir.path()).path.string(), "--json"});
  ASSERT_EQ(t["scene"]["images"].size(), 1u);
  EXPECT_EQ(t["scene"]["images"][0]["width"], 64);
  EXPECT_EQ(t["scene"]["images"][0]["mime"], "image/png");
  EXPECT_EQ(t["scene"]["images"][0]["bytes"], jt::test::checker_png().size());
}

}  // namespace

namespace {

// Every output is checked before the work: a path that cannot be written fails at once with the
// message the write would give at the end, and nothing is printed or written.
TEST(AssetCli, OutputsThatCannotBeWrittenFailBeforeTheWork) {
  jt::test::TempDir dir;
  const std::string mesh = jt::test::textured_grid(dir.path(), 4).path.string();
  const std::string bad = "/nonexistent-jodtune-folder/x";
  const std::vector<std::vector<std::string>> runs = {
      {"tune", mesh, "--out", bad + ".glb"},
      {"tune", mesh, "--report", bad + ".json"},
      {"tune", mesh, "--csv", bad + ".csv"},
      {"encode", mesh, "--qp", "11", "--out", bad + ".glb"},
      {"simplify", mesh, "--ratio", "0.5", "--out", bad + ".glb"},
      {"lod", mesh, "--out-dir", "/proc/jodtune-cannot-create"},
      {"rd", mesh, "--csv", bad + ".csv"},
      {"rd", mesh, "--svg", bad + ".svg"}};
  for (const auto& args : runs) {
    const jt::test::CliResult r = jt::test::run_jodtune(args);
    EXPECT_EQ(r.exit_code, 1) << args[0] << " " << args[2] << ": " << r.err;
    EXPECT_TRUE(r.err.find("cannot write") != std::string::npos ||
                r.err.find("cannot create") != std::string::npos)
        << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

}  // namespace

namespace {

// Several primitives: each one's own JOD is reported, and which is worst; the asset's JOD stays the
// merged mesh's (the chosen candidate's).
TEST(AssetCli, EachPrimitivesOwnJodIsReportedAndTheWorstNamed) {
  jt::test::TempDir dir;
  // Draco forced: under auto this scene is written as read (no candidate is smaller), and nothing
  // tuned has a JOD of its own.
  const json r = run_json({"tune", jt::test::two_mesh_scene(dir.path()).path.string(), "--json",
                           "--best-effort", "--quiet", "--ratios", "1,0.5", "--codec", "draco"});
  const json& asset = r["asset"];
  ASSERT_FALSE(asset["worst_primitive"].is_null());
  double worst = 1.0;
  for (const json& p : asset["primitives"]) {
    ASSERT_TRUE(p["jod"].is_number()) << p;
    worst = std::min(worst, p["jod"].get<double>());
  }
  EXPECT_EQ(asset["primitives"][asset["worst_primitive"].get<std::size_t>()]["jod"].get<double>(), worst);
  EXPECT_LE(worst, 0.0);
}

}  // namespace
