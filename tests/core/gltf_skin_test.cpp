// Skins, GPU instances and scenes in the asset model (glTF 2.0 §3.7.3, EXT_mesh_gpu_instancing):
// joint matrices at the rest pose and at a pose the caller gives, skinned positions, normals and
// tangents, instances with their TRS, the geometric judge's world mesh (and how it welds seams),
// meshes that only a scene other than the default draws, and variant materials.
#include "core/gltf_skin.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "core/file_bytes.h"
#include "core/gltf_asset.h"
#include "core/gltf_document.h"
#include "core/mesh_io.h"
#include "core/weld.h"
#include "support/gltf_test_assets.h"
#include "support/primitive_glb.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A copy of a GLB with its JSON changed by `mutate`.
fs::path mutated(const fs::path& glb, const fs::path& out, const std::function<void(json&)>& mutate) {
  const std::string bytes = jt::read_file_bytes(glb.string());
  const jt::gltf::Container c = jt::gltf::split_glb(bytes, glb.string());
  json doc = json::parse(c.json_text);
  mutate(doc);
  jt::write_file_atomically(out.string(), jt::test::glb_container(doc, std::string(c.bin)));
  return out;
}

std::string error_of(const std::function<void()>& f) { return jt::test::mesh_io_error(f); }

// Where the tube of skinned_tube_and_box is drawn at rest: joints 1 and 2 both turn it by 30 degrees
// about +z around (0, 1, 0), so a vertex at height y <= 1 is blended between bound (joint 0, weight
// 1 - y) and turned (joint 1, weight y), and one above y = 1 is turned.
Eigen::Vector3d bent(const Eigen::Vector3d& v) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d pivot(0, 1, 0), turned = pivot + r * (v - pivot);
  const double t = std::clamp(v.y(), 0.0, 1.0);
  return (1 - t) * v + t * turned;
}

TEST(GltfSkin, RestPoseJointMatricesAreJointWorldTimesInverseBind) {
  jt::test::TempDir dir;
  const jt::GltfAsset asset =
      jt::read_gltf_asset(jt::test::skinned_tube_and_box(dir.path(), 100).path.string());
  ASSERT_EQ(asset.skins.size(), 1u);
  ASSERT_EQ(asset.nodes.size(), 6u);
  EXPECT_EQ(asset.nodes[1].parent, std::optional<std::size_t>(0));
  EXPECT_NEAR(asset.nodes[1].world(0, 0), 100.0, 1e-12);  // the skinned node's own world
  const jt::SkinPose pose = jt::rest_pose(asset);
  ASSERT_EQ(pose.joints[0].size(), 3u);
  EXPECT_TRUE(pose.joints[0][0].isApprox(Eigen::Matrix4d::Identity(), 1e-12));
  // Joints 1 and 2 both turn the bound tube about (0, 1, 0): joint 2 rides on joint 1.
  const Eigen::Affine3d expected = Eigen::Translation3d(0, 1, 0) *
                                   Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()) *
                                   Eigen::Translation3d(0, -1, 0);
  for (int j : {1, 2}) EXPECT_TRUE(pose.joints[0][j].isApprox(expected.matrix(), 1e-6)) << j;
}

TEST(GltfSkin, SkinnedInstancesAreDrawnWhereTheirJointsPutThemNotByTheirNode) {
  jt::test::TempDir dir;
  const jt::GltfAsset asset =
      jt::read_gltf_asset(jt::test::skinned_tube_and_box(dir.path(), 100).path.string());
  ASSERT_EQ(asset.instances.size(), 2u);
  const jt::MeshInstance& tube = asset.instances[0];
  ASSERT_EQ(tube.skin, std::optional<std::size_t>(0));
  EXPECT_FALSE(asset.instances[1].skin);
  const jt::PrimitiveGeometry& g = asset.primitives[0].geometry;
  const jt::SkinPose pose = jt::rest_pose(asset);
  const std::vector<Eigen::Vector3d> world = jt::world_positions(g, tube, pose, "tube");
  const jt::PrimitiveGeometry skinned = jt::world_geometry(g, tube, pose, "tube");
  ASSERT_EQ(world.size(), g.num_vertices());
  double top = 0;
  for (std::size_t v = 0; v < world.size(); ++v) {
    const Eigen::Vector3d bound(g.attributes[0].at(v)[0], g.attributes[0].at(v)[1], g.attributes[0].at(v)[2]);
    EXPECT_LT((world[v] - bent(bound)).norm(), 1e-5) << v;
    const float* s = skinned.find("POSITION")->at(v);
    EXPECT_LT((Eigen::Vector3d(s[0], s[1], s[2]) - world[v]).norm(), 1e-5) << v;
    top = std::max(top, world[v].y());
  }
  EXPECT_NEAR(top, 1.0 + 0.25 * std::sin(M_PI / 6) + std::cos(M_PI / 6), 1e-5);  // bent, not scaled by 100
  // Normals turn with the bend: the top ring's normals lie in the plane turned by 30 degrees.
  const jt::VertexAttribute& n = *skinned.find("NORMAL");
  const Eigen::Vector3d axis =
      Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitY();
  for (std::size_t v = g.num_vertices() - 25; v < g.num_vertices(); ++v) {
    const Eigen::Vector3d normal(n.at(v)[0], n.at(v)[1], n.at(v)[2]);
    EXPECT_NEAR(normal.norm(), 1.0, 1e-5);
    EXPECT_NEAR(normal.dot(axis), 0.0, 1e-5) << v;
  }
}

TEST(GltfSkin, APoseFromOtherNodeTransformsMovesTheJoints) {
  jt::test::TempDir dir;
  const jt::GltfAsset asset =
      jt::read_gltf_asset(jt::test::skinned_tube_and_box(dir.path(), 1).path.string());
  std::vector<Eigen::Matrix4d> locals;
  for (const jt::AssetNode& n : asset.nodes) locals.push_back(n.local);
  locals[3] = Eigen::Affine3d(Eigen::Translation3d(0, 1, 0)).matrix();  // joint1 straightened
  const jt::SkinPose straight = jt::skin_pose(asset, jt::node_world_transforms(asset, locals));
  const jt::PrimitiveGeometry& g = asset.primitives[0].geometry;
  const std::vector<Eigen::Vector3d> world = jt::world_positions(g, asset.instances[0], straight, "tube");
  for (std::size_t v = 0; v < world.size(); ++v)
    EXPECT_LT((world[v] -
               Eigen::Vector3d(g.attributes[0].at(v)[0], g.attributes[0].at(v)[1], g.attributes[0].at(v)[2]))
                  .norm(),
              1e-6);
  // The rest pose itself comes back from the stored locals.
  const std::vector<Eigen::Matrix4d> rest_locals = [&] {
    std::vector<Eigen::Matrix4d> l;
    for (const jt::AssetNode& n : asset.nodes) l.push_back(n.local);
    return l;
  }();
  const std::vector<Eigen::Matrix4d> worlds = jt::node_world_transforms(asset, rest_locals);
  for (std::size_t n = 0; n < worlds.size(); ++n) EXPECT_TRUE(worlds[n].isApprox(asset.nodes[n].world)) << n;
}

// A two-vertex geometry skinned by two joints, for the blend's rules.
jt::PrimitiveGeometry two_vertices(std::vector<float> joints0, std::vector<float> weights0) {
  jt::PrimitiveGeometry g;
  jt::VertexAttribute pos;
  pos.semantic = "POSITION";
  pos.components = 3;
  pos.values = {1, 0, 0, 0, 1, 0};
  g.attributes.push_back(pos);
  jt::VertexAttribute j;
  j.semantic = "JOINTS_0";
  j.components = 4;
  j.component_type = jt::ComponentType::Uint8;
  j.values = std::move(joints0);
  g.attributes.push_back(j);
  jt::VertexAttribute w;
  w.semantic = "WEIGHTS_0";
  w.components = 4;
  w.values = std::move(weights0);
  g.attributes.push_back(w);
  g.indices = {0, 1, 0};
  return g;
}

const std::vector<Eigen::Matrix4d> kTwoJoints = {Eigen::Matrix4d::Identity(),
                                                 Eigen::Affine3d(Eigen::Translation3d(0, 0, 4)).matrix()};

TEST(GltfSkin, WeightsAreNormalizedAndAllZeroFollowsTheFirstSlot) {
  // Vertex 0: weights 1 and 1 (sum 2) blend halfway; vertex 1: all zero, follows joint 1 (slot 0).
  const jt::PrimitiveGeometry g = two_vertices({0, 1, 0, 0, 1, 0, 0, 0}, {1, 1, 0, 0, 0, 0, 0, 0});
  const jt::VertexSkinning s(g, kTwoJoints, "two");
  EXPECT_NEAR(s.matrix(0)(2, 3), 2.0, 1e-12);
  EXPECT_NEAR(s.matrix(1)(2, 3), 4.0, 1e-12);
}

TEST(GltfSkin, EveryJointsAndWeightsSetCounts) {
  jt::PrimitiveGeometry g = two_vertices({0, 0, 0, 0, 0, 0, 0, 0}, {0.5f, 0, 0, 0, 1, 0, 0, 0});
  jt::VertexAttribute j1 = g.attributes[1], w1 = g.attributes[2];
  j1.semantic = "JOINTS_1";
  j1.values = {1, 0, 0, 0, 0, 0, 0, 0};
  w1.semantic = "WEIGHTS_1";
  w1.values = {0.5f, 0, 0, 0, 0, 0, 0, 0};
  g.attributes.push_back(j1);
  g.attributes.push_back(w1);
  EXPECT_NEAR(jt::VertexSkinning(g, kTwoJoints, "two").matrix(0)(2, 3), 2.0, 1e-12);
  g.attributes.pop_back();  // JOINTS_1 without WEIGHTS_1
  EXPECT_NE(error_of([&] { jt::VertexSkinning(g, kTwoJoints, "two"); }).find("JOINTS_1 has no WEIGHTS_1"),
            std::string::npos);
}

TEST(GltfSkin, MalformedSkinningIsRefusedInOneLine) {
  jt::PrimitiveGeometry g = two_vertices({0, 2, 0, 0, 0, 0, 0, 0}, {0.5f, 0.5f, 0, 0, 1, 0, 0, 0});
  const std::string range = error_of([&] { jt::VertexSkinning(g, kTwoJoints, "two"); });
  EXPECT_NE(range.find("two: JOINTS_0 value 2 is not a joint"), std::string::npos) << range;
  g.attributes.pop_back();
  const std::string missing = error_of([&] { jt::VertexSkinning(g, kTwoJoints, "two"); });
  EXPECT_NE(missing.find("JOINTS_0 has no WEIGHTS_0"), std::string::npos) << missing;

  jt::test::TempDir dir;
  const fs::path tube = jt::test::skinned_tube_and_box(dir.path(), 1).path;
  const fs::path bad = mutated(tube, dir.file("no_weights.glb"), [](json& d) {
    d["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0");
  });
  const std::string err = error_of([&] { jt::read_gltf_asset(bad.string()); });
  EXPECT_NE(err.find(bad.string() + ": glTF: "), std::string::npos) << err;
  EXPECT_NE(err.find("JOINTS_0 has no WEIGHTS_0"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), std::string::npos);
}

TEST(GltfSkin, GpuInstancesAreInstancesWithTheirTrs) {
  jt::test::TempDir dir;
  const jt::GltfAsset asset = jt::read_gltf_asset(jt::test::gpu_instanced_boxes(dir.path()).path.string());
  ASSERT_EQ(asset.instances.size(), 3u);
  const Eigen::Affine3d node(Eigen::Translation3d(0, 0, -1));
  const Eigen::Affine3d trs[3] = {
      Eigen::Affine3d::Identity(),
      Eigen::Translation3d(2, 0, 0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()),
      Eigen::Translation3d(0, 3, 0) * Eigen::Scaling(1.0, 1.0, 0.5)};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(asset.instances[i].gpu_instance, std::optional<std::size_t>(i));
    EXPECT_TRUE(asset.instances[i].instance.isApprox(trs[i].matrix(), 1e-6)) << i;
    EXPECT_TRUE(asset.instances[i].world.isApprox((node * trs[i]).matrix(), 1e-6)) << i;
  }
  // The judge's mesh holds all three boxes.
  const jt::Mesh mesh = jt::asset_world_mesh(asset);
  EXPECT_EQ(mesh.num_faces(), 36u);
  Eigen::Vector3d lo = mesh.positions.front(), hi = lo;
  for (const jt::Vec3& p : mesh.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(-0.5, -0.5, -1.5), 1e-6)) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(2.5, 3.5, -0.5), 1e-6)) << hi.transpose();
}

TEST(GltfSkin, MalformedGpuInstancesAreRefusedInOneLine) {
  jt::test::TempDir dir;
  const fs::path boxes = jt::test::gpu_instanced_boxes(dir.path()).path;
  struct Case {
    const char* name;
    std::function<void(json&)> mutate;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"wrong-type",
       [](json& d) {
         const std::size_t a = d["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["SCALE"];
         d["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["ROTATION"] = a;
       },
       "ROTATION must be VEC4"},
      {"undefined-accessor",
       [](json& d) { d["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["SCALE"] = 99; },
       "names accessor 99"},
      {"count-mismatch",
       [](json& d) {
         const std::size_t a = d["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["SCALE"];
         d["accessors"][a]["count"] = 2;
       },
       "SCALE has 2 values"},
      {"no-attributes",
       [](json& d) { d["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"] = json::object(); },
       "has no attributes"}};
  for (const Case& c : cases) {
    const fs::path bad = mutated(boxes, dir.file(std::string(c.name) + ".glb"), c.mutate);
    const std::string err = error_of([&] { jt::read_gltf_asset(bad.string()); });
    EXPECT_NE(err.find(bad.string() + ": glTF: node 0 EXT_mesh_gpu_instancing"), std::string::npos)
        << c.name << ": " << err;
    EXPECT_NE(err.find(c.message), std::string::npos) << c.name << ": " << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << c.name;
  }
}

TEST(GltfSkin, TheJudgesWorldMeshIsTheSkinnedOne) {
  jt::test::TempDir dir;
  // Whatever the skinned node's scale, the judge sees the same tube beside the same box.
  const jt::Mesh big = jt::asset_world_mesh(
      jt::read_gltf_asset(jt::test::skinned_tube_and_box(dir.path() / "a", 100).path.string()));
  const jt::Mesh small = jt::asset_world_mesh(
      jt::read_gltf_asset(jt::test::skinned_tube_and_box(dir.path() / "b", 0.01).path.string()));
  ASSERT_EQ(big.positions.size(), small.positions.size());
  Eigen::Vector3d lo = big.positions.front(), hi = lo;
  for (std::size_t v = 0; v < big.positions.size(); ++v) {
    EXPECT_LT((big.positions[v] - small.positions[v]).norm(), 1e-5) << v;
    lo = lo.cwiseMin(big.positions[v]), hi = hi.cwiseMax(big.positions[v]);
  }
  // The bent tube's top ring reaches furthest left and highest; the box ends at x = 2.
  EXPECT_NEAR(lo.x(), -0.25 * std::cos(M_PI / 6) - std::sin(M_PI / 6), 1e-5);
  EXPECT_NEAR(hi.x(), 2.0, 1e-6);
  EXPECT_NEAR(hi.y(), 1.0 + 0.25 * std::sin(M_PI / 6) + std::cos(M_PI / 6), 1e-5);
  // The skinned seam column welds like any other: one tube of 33 x 24 positions, plus the box's 8.
  EXPECT_EQ(big.positions.size(), 33u * 24u + 8u);
}

TEST(GltfSkin, MeshesOnlyOtherScenesDrawAreCopiedAsRead) {
  jt::test::TempDir dir;
  const jt::GltfAsset asset = jt::read_gltf_asset(jt::test::two_scenes(dir.path()).path.string());
  ASSERT_EQ(asset.instances.size(), 1u);
  EXPECT_EQ(asset.instances[0].mesh, 0u);
  ASSERT_EQ(asset.primitives.size(), 2u);
  EXPECT_TRUE(asset.primitives[0].tuned) << asset.primitives[0].reason;
  EXPECT_FALSE(asset.primitives[1].tuned);
  EXPECT_EQ(asset.primitives[1].reason, "not drawn by the default scene; copied as read");
  EXPECT_EQ(jt::asset_world_mesh(asset).num_faces(), 32u);
}

TEST(GltfSkin, VariantMaterialsAreRead) {
  jt::test::TempDir dir;
  const fs::path path = jt::test::material_variants(dir.path()).path;
  const jt::GltfAsset asset = jt::read_gltf_asset(path.string());
  ASSERT_EQ(asset.primitives.size(), 1u);
  EXPECT_TRUE(asset.primitives[0].tuned) << asset.primitives[0].reason;
  EXPECT_EQ(asset.primitives[0].variant_materials, std::vector<std::size_t>{1});
  const fs::path bad = mutated(path, dir.file("bad.glb"), [](json& d) {
    d["meshes"][0]["primitives"][0]["extensions"]["KHR_materials_variants"]["mappings"][0]["material"] = 9;
  });
  const std::string err = error_of([&] { jt::read_gltf_asset(bad.string()); });
  EXPECT_NE(err.find("mesh 0 primitive 0 KHR_materials_variants mapping: material 9"), std::string::npos)
      << err;
}

}  // namespace

namespace {

// Seams weld within the tolerance, at the mean of their sides; interior vertices as close together
// stay apart. Two unit squares side by side, the right one's shared edge moved by 0.01 and one
// interior vertex of a fan 0.01 from another.
TEST(WeldSeams, BoundaryCopiesMergeAtTheirMeanInteriorNeighboursStayApart) {
  const std::vector<jt::Vec3> points = {
      {0, 0, 0},     {1, 0, 0}, {1, 1, 0}, {0, 1, 0},     // left square
      {1.01, 0, 0},  {2, 0, 0}, {2, 1, 0}, {1.01, 1, 0},  // right square, its left edge off by 0.01
      {5, 5, 0},     {6, 5, 0}, {6, 6, 0}, {5, 6, 0},    {5.5, 5.5, 0},  // a fan around an interior vertex
      {5.51, 5.5, 0}};                                                   // ...and a second one beside it
  const std::vector<jt::Tri> faces = {{0, 1, 2},   {0, 2, 3},    {4, 5, 6},   {4, 6, 7},   {8, 9, 12},
                                      {9, 10, 13}, {10, 11, 12}, {11, 8, 12}, {9, 13, 12}, {10, 12, 13}};
  std::vector<jt::Vec3> unique;
  const std::vector<std::uint32_t> w = jt::weld_seams(points, faces, 0.02, unique);
  EXPECT_EQ(w[1], w[4]);
  EXPECT_EQ(w[2], w[7]);
  EXPECT_TRUE(unique[w[1]].isApprox(jt::Vec3(1.005, 0, 0)));
  EXPECT_NE(w[12], w[13]);  // interior: within the tolerance, yet kept
  EXPECT_EQ(unique.size(), points.size() - 2);
}

}  // namespace

namespace {

// Points far beyond 2^62 tolerances from the origin, and NaN points, are binned without overflow
// (the cells saturate) and welded only where the distance says so: the two far points 0.5 apart
// weld at tolerance 1, the NaN point welds with nothing.
TEST(WeldWithin, FarAndNanPointsAreBinnedSafelyAndWeldOnlyByDistance) {
  const double nan = std::nan("");
  const std::vector<jt::Vec3> points = {{1e32, 0, 0}, {1e32, 0.5, 0}, {nan, 0, 0}, {0, 0, 0}, {-1e32, 0, 0}};
  std::vector<jt::Vec3> unique;
  const std::vector<std::uint32_t> index = jt::weld_within(points, 1.0, unique);
  ASSERT_EQ(index.size(), points.size());
  EXPECT_EQ(index[0], index[1]);
  EXPECT_EQ(unique.size(), 4u);
  for (std::size_t i : {std::size_t(0), std::size_t(3), std::size_t(4)}) EXPECT_NE(index[2], index[i]);
}

}  // namespace
