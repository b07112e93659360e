// Small, valid glTF 2.0 assets (Khronos glTF 2.0 specification; GLB container per its section 4.4)
// written by the tests themselves, for the tests of readers, writers, validators and renderers.
// Each one exercises a part of glTF the real sample assets use: textures, node hierarchies,
// cameras, skins, animations, morph targets, extensions, external and data-URI resources.
//
// Shared conventions: grids lie in the z = 0 plane, cell (i, j) spanning x in [i/n, (i+1)/n] and
// y in [j/n, (j+1)/n] of a unit square, facing +z (normal (0, 0, 1), counter-clockwise seen from
// +z), TEXCOORD_0 = (x, 1 - y) because glTF's UV origin is the image's top-left corner. Vertex
// (i, j) has index j * (n + 1) + i; indices are uint16. Every vertex attribute has its own
// bufferView (target 34962), indices theirs (target 34963); everything is 4-byte aligned.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace jt::test {

// Every writer below creates `dir` when it is missing.
struct GltfAsset {
  std::filesystem::path path;                // the .glb or .gltf to open
  std::vector<std::filesystem::path> files;  // every file written, `path` first
};

// The 64x64 RGB PNG the textured assets use: 8-pixel checkerboard squares of
// kCheckerA (top-left) and kCheckerB.
inline constexpr std::uint8_t kCheckerA[3] = {230, 70, 40};
inline constexpr std::uint8_t kCheckerB[3] = {40, 90, 220};
std::string checker_png();

// dir/textured_grid.glb: one mesh "grid" of n x n cells ((n + 1)^2 vertices, 2 n^2 triangles;
// 1 <= n <= 254 so indices fit uint16) with POSITION (min/max), NORMAL, TEXCOORD_0 and indices;
// material "checker" whose baseColorTexture is texture 0 -> sampler 0 (linear, repeat) + image 0,
// the checker_png() in a bufferView with mimeType image/png; one node "grid", one scene.
GltfAsset textured_grid(const std::filesystem::path& dir, int n);
// dir/textured_grid.glb: textured_grid(n) with `png` (any PNG) as its image instead of the checker.
GltfAsset textured_grid_with_png(const std::filesystem::path& dir, int n, const std::string& png);
// dir/textured_quad.glb: textured_grid with n = 1: a quad of 2 triangles and 4 vertices.
GltfAsset textured_quad(const std::filesystem::path& dir);

// dir/two_mesh_scene.glb: mesh 0 "grid" (4 x 4 cells: 25 vertices, 32 triangles) and mesh 1 "box"
// (unit cube centred on the origin, 24 vertices with face normals, 12 triangles), both
// POSITION + NORMAL. Nodes: 0 "root" (translation [1, 2, 3], rotation 30 degrees about +y,
// scale [2, 2, 2], extras {"role": "root", "index": 7}) with children 1 "grid_node" (mesh 0, a
// column-major `matrix`: scale 0.5 then translation (0, 0, -1)) and 2 "box_node" (mesh 1,
// translation [2, 0, 0]); node 3 "camera_node" (camera 0, perspective yfov 0.8, aspectRatio 1.5,
// znear 0.1, zfar 100; translation [0, 0, 5]). Scene 0 "scene" has roots [0, 3]. asset.extras
// {"test_asset": "two_mesh_scene"}. Material 0 "tagged" carries extensions.EXT_jodtune_test_unknown
// {"note": ...}, listed in extensionsUsed only; material 1 "plain" is on the box.
GltfAsset two_mesh_scene(const std::filesystem::path& dir);

// dir/skinned_strip.glb: a strip of 2 x 8 cells (3 x 9 vertices, x in [0, 0.5], y in [0, 2]) with
// POSITION, NORMAL, JOINTS_0 (uint8 VEC4) and WEIGHTS_0 (float VEC4; multiples of 0.25 summing to
// exactly 1; unused slots are joint 0 with weight 0). Skin 0 "skin": joints [1, 2, 3] =
// nodes "joint0" (origin) -> "joint1" (translation [0, 1, 0]) -> "joint2" (translation [0, 1, 0]),
// inverseBindMatrices a MAT4 float accessor (translations by 0, -1, -2 in y), skeleton node 1.
// A vertex at height y is weighted between the joints at floor(y) and ceil(y). Node 0 "strip"
// (mesh 0, skin 0, no transform) and node 1 are the scene roots. Animation 0 "bend": a LINEAR
// rotation channel on node 2 ("joint1"), input times [0, 0.5, 1] (min/max given), output
// quaternions identity, 45 degrees about +z, identity.
GltfAsset skinned_strip(const std::filesystem::path& dir);

// dir/morph_primitive.glb: a 4 x 4 grid (POSITION, NORMAL, indices) with one morph target whose
// POSITION displacement (min/max given) lifts each interior vertex by 0.25 in z and leaves the
// border in place; mesh weights [0.5]; mesh extras {"targetNames": ["bump"]}.
GltfAsset morph_primitive(const std::filesystem::path& dir);

// dir/texture_transform.glb: textured_grid(4)'s content, with the baseColorTexture carrying
// extensions.KHR_texture_transform {offset [0.25, 0.5], rotation 0.3, scale [2, 2]};
// KHR_texture_transform is in extensionsUsed and extensionsRequired.
GltfAsset texture_transform_material(const std::filesystem::path& dir);
// dir/grazing_checker.glb: texture_transform_material's grid with the checker repeated 16 times a
// side (128 squares across the plane): far and grazing views minify it many times, where a GPU
// reads its mipmaps.
GltfAsset grazing_checker(const std::filesystem::path& dir);

// The material assets below share one layout: node "front", a grid of 4 x 4 cells in the unit square
// at z = 0 (POSITION, NORMAL, TEXCOORD_0, indices; the shared conventions above), and, where a
// surface behind it is asked for, node "behind": the unit box of two_mesh_scene scaled to 0.6 and
// centred at (0.5, 0.5, -0.6), material "behind" (baseColorFactor [0.8, 0.4, 0.1, 1], metallic 0,
// roughness 1). Every material is metallic 0, roughness 1.

// dir/emissive.glb: "front" with material "glow_textured" (baseColorFactor [0.2, 0.2, 0.2, 1],
// emissiveFactor [0.6, 0.5, 0.4], emissiveTexture = the checker_png() (sRGB),
// KHR_materials_emissive_strength {emissiveStrength 1.5}), and "behind" carrying material
// "glow_white" instead (baseColorFactor [0.5, 0.5, 0.5, 1], emissiveFactor [1, 1, 1]: white in any
// light), translated to z = -0.6 and offset so both show from the front.
GltfAsset emissive_material(const std::filesystem::path& dir);

// dir/occlusion.glb: "front" (with TEXCOORD_1 = 2 x TEXCOORD_0) with material "occluded":
// baseColorFactor [0.9, 0.9, 0.9, 1], occlusionTexture = checker_png() with texCoord 1, strength
// 0.8 and KHR_texture_transform {offset [0.125, 0], scale [0.5, 0.5]}: the checker as TEXCOORD_0
// would lay it, shifted by one cell (8 texels) to the left.
GltfAsset occlusion_material(const std::filesystem::path& dir);

// dir/alpha_mask.glb: "front" with material "cutout" (alphaMode MASK, alphaCutoff 0.4, doubleSided,
// baseColorFactor [1, 1, 1, 0.9], baseColorTexture a 64x64 RGBA PNG of the checker_png() colours
// whose kCheckerB squares have alpha 80: alpha 0.9 where kCheckerA is, 0.28 -- cut away -- where
// kCheckerB is), over "behind".
GltfAsset alpha_mask_material(const std::filesystem::path& dir);

// dir/alpha_blend.glb: "front" with material "glass" (alphaMode BLEND, baseColorFactor
// [0.2, 0.6, 1, 0.5]) and COLOR_0 a VEC4 float (1, 1, 1, 0.8) at every vertex: alpha 0.4, over
// "behind".
GltfAsset alpha_blend_material(const std::filesystem::path& dir);

// dir/asset.gltf + dir/asset.bin + dir/texture.png: textured_grid(4)'s content with the buffer
// and the image referenced by relative URIs (the image has mimeType image/png).
GltfAsset external_gltf(const std::filesystem::path& dir);

// dir/data_uri.gltf: textured_grid(4)'s content as one text file, the buffer a
// data:application/octet-stream;base64 URI and the image a data:image/png;base64 URI.
GltfAsset data_uri_gltf(const std::filesystem::path& dir);

// RFC 4648 base64 with padding, for data URIs.
std::string base64(const std::string& bytes);

// A GLB of JSON text and a BIN chunk (each padded to 4 bytes), laid out as write_glb lays it out.
std::string glb_of_text(std::string text, std::string bin);

// dir/<gltf> (a path relative to dir) with textured_grid(4)'s content, its buffer written to
// dir/<bin> and its image to dir/<png> (paths relative to dir, folders created), referenced by the
// URIs `bin_uri` and `png_uri` exactly as given: for percent-encoded URIs ("my%20tex.png") and
// URIs that leave the .gltf's folder ("../textures/wood.png"). `files` lists the three files.
GltfAsset external_gltf_at(const std::filesystem::path& dir, const std::string& gltf, const std::string& bin,
                           const std::string& bin_uri, const std::string& png, const std::string& png_uri);

// dir/structural_metadata.glb: mesh 0 a 4 x 4 grid (POSITION, NORMAL, indices; its bufferViews
// 0-2) and mesh 1 a 1 x 1 grid carrying _FEATURE_ID_0 (float SCALAR, features 0 and 1) and
// EXT_mesh_features {featureIds: [{featureCount 2, attribute 0, propertyTable 0}]}; a root
// EXT_structural_metadata with schema class "tile" (property "height", FLOAT32) and property table
// 0 (count 2) whose values are the last bufferView, holding float32 [1.5, 2.5] and referenced by
// nothing else. Both extensions are in extensionsUsed. Nodes 0 (mesh 0) and 1 (mesh 1), one scene.
GltfAsset structural_metadata_grid(const std::filesystem::path& dir);
// The float32 values of structural_metadata_grid's property table.
inline constexpr float kMetadataHeights[2] = {1.5f, 2.5f};

// dir/unknown_extension_refs.glb: a 4 x 4 grid (POSITION, NORMAL, indices) and a root extension
// EXT_jodtune_test_refs {"accessor": A, "bufferView": V} (in extensionsUsed) naming the last
// accessor (float VEC3, 2 elements: the kUnknownRefValues) and its bufferView, which nothing else
// references; both come after the grid's.
GltfAsset unknown_extension_refs(const std::filesystem::path& dir);
inline constexpr float kUnknownRefValues[6] = {7, 8, 9, 10, 11, 12};

// A file no reader should accept, and what it exercises.
struct HostileFile {
  std::string name;  // e.g. "node-cycle"
  std::filesystem::path path;
  std::vector<std::string> extra_args;  // flags the case needs (--confine-uris for ../ URIs)
};
// The hostile-file corpus, written under dir: truncated and lying GLB containers, lying buffer and
// accessor lengths, huge counts, references to nothing, node cycles, out-of-range vertex indices,
// JSON nested 100000 deep, image headers claiming 100000 x 100000 pixels, URIs that are absolute,
// file:, have a scheme or leave the folder, and EXT_meshopt_compression views that lie or whose
// streams are cut short. Each is derived from a valid textured_grid(4) (or its meshopt_grid).
std::vector<HostileFile> hostile_files(const std::filesystem::path& dir);

// dir/skinned_tube_and_box.glb: mesh 0 "tube", a skinned tube of radius 0.25 around the y axis
// (y in [0, 2], 32 rings x 24 segments, the seam column doubled; POSITION, NORMAL, JOINTS_0 uint8,
// WEIGHTS_0 float, weighted between the joints at floor(y) and ceil(y)) drawn by node 1 "tube"
// (skin 0), the child of node 0 "scaled" whose scale [node_scale x 3] skinning ignores; skin 0:
// joints [2, 3, 4] = "joint0" (origin) -> "joint1" (translation [0, 1, 0], rotation 30 degrees about
// +z: the tube is bent at rest) -> "joint2" (translation [0, 1, 0]), inverse bind matrices for the
// straight tube (translations by 0, -1, -2 in y). Mesh 1 "box" (make_box: unit cube, face normals)
// on root node 5 at translation [1.5, 0.5, 0], unskinned. Scene roots [0, 2, 5].
GltfAsset skinned_tube_and_box(const std::filesystem::path& dir, double node_scale);

// dir/gpu_instanced_boxes.glb: the unit box (mesh 0) on node 0 "boxes" (translation [0, 0, -1]) with
// EXT_mesh_gpu_instancing (in extensionsUsed): 3 instances, TRANSLATION (0,0,0) (2,0,0) (0,3,0),
// ROTATION identity, 90 degrees about +y, identity, SCALE 1, 1, (1, 1, 0.5); float accessors.
GltfAsset gpu_instanced_boxes(const std::filesystem::path& dir);

// dir/two_scenes.glb: mesh 0 "grid" (4 x 4 cells) on node 0 in scene 0 "shown" (the default), mesh 1
// "box" on node 1 (translation [2, 0, 0]) in scene 1 "other" only; POSITION + NORMAL.
GltfAsset two_scenes(const std::filesystem::path& dir);

// dir/material_variants.glb: textured_grid(4) (material 0 "checker", 64 x 64 texture) whose primitive
// carries KHR_materials_variants mapping variant 0 "large" to material 1 "large", a 512 x 512
// checker read through TEXCOORD_0; KHR_materials_variants in extensionsUsed.
GltfAsset material_variants(const std::filesystem::path& dir);

}  // namespace jt::test
