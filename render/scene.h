// What the renderer draws: world-space triangles with per-vertex shading attributes and one material
// per drawn primitive, gathered from a glTF asset (instances of its primitives, node transforms
// applied) or from a bare mesh. Materials and decoded textures live in a MaterialSet built once per
// asset and shared by the scenes of all its candidates, so textures are decoded once.
//
// What is drawn of a glTF asset, as three.js (GLTFLoader, MeshStandardMaterial) draws it when
// nothing animates it:
//  - each mesh instance of the default scene: a node's mesh, once per EXT_mesh_gpu_instancing
//    instance; skinned ones skinned at the rest pose (the nodes' stored TRS) into world space,
//    ignoring the skinned node's own transform (core/gltf_skin.h), or at a given pose (node worlds
//    from an animation at a time: skinned and rigid nodes alike).
//  - tuned primitives with the candidate's geometry; every other triangle primitive (morph
//    targets, unknown primitive extensions, attributes the tuner cannot carry) as read
//    (core/gltf_drawable.h), morph targets applied with the node's or mesh's default `weights`.
//  - points and lines (modes 0-3) are NOT drawn: three.js draws them one pixel wide, which a
//    ray caster of surfaces cannot show; they hide nothing and show nothing here, and a warning
//    names each one. Neither are untuned Draco primitives, nor ones whose POSITION, indices or
//    weighted morph-target displacement is a sparse or data-less accessor (warned, naming it); any
//    other attribute stored that way is left out of the drawn primitive.
//  - KTX2 (KHR_texture_basisu) images cannot be decoded: a texture slot that has only a KTX2 image
//    is drawn as if absent (the material's factors alone), and a warning names the image.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/gltf_asset.h"
#include "core/mesh.h"
#include "core/primitive_geometry.h"
#include "render/texture.h"

namespace jt::render {

struct AcceleratorSlot;  // the ray caster's acceleration structure, built on demand (render/accelerator.h)

// glTF 2.0 §3.9.4 alpha modes.
enum class AlphaMode : std::uint8_t { Opaque, Mask, Blend };

// The texture slots a material can use, indexing Scene::uv.
enum TextureSlot : int { kBaseColorSlot, kNormalSlot, kMetallicRoughnessSlot, kOcclusionSlot, kEmissiveSlot };
constexpr int kTextureSlots = 5;

// The glTF metallic-roughness material as the renderer reads it (renderer.h says how it shades).
struct Material {
  Eigen::Vector4f base_color_factor = {1, 1, 1, 1};
  TextureRef base_color;  // sRGB
  TextureRef normal;      // tangent-space normal map, linear
  float normal_scale = 1;
  TextureRef metallic_roughness;  // linear; G = roughness, B = metallic
  float metallic = 1, roughness = 1;
  // KHR_materials_specular's specularFactor: scales the dielectric specular lobe (0 = Lambert only).
  float specular = 1;
  bool double_sided = false;
  // emissiveFactor times KHR_materials_emissive_strength's emissiveStrength, linear RGB.
  Eigen::Vector3f emissive_factor = {0, 0, 0};
  TextureRef emissive;   // sRGB
  TextureRef occlusion;  // linear; R = occlusion
  float occlusion_strength = 1;
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;  // MASK: drawn where alpha >= cutoff
  const TextureRef& slot(int k) const {
    const TextureRef* slots[kTextureSlots] = {&base_color, &normal, &metallic_roughness, &occlusion,
                                              &emissive};
    return *slots[k];
  }
};

struct MaterialSet {
  std::vector<TextureImage> images;  // one per glTF image (empty when it could not be decoded)
  std::vector<Material> materials;   // one per glTF material, then the default material last
  std::vector<std::string> warnings;
  std::size_t default_material() const { return materials.size() - 1; }
};

// Decodes every image a material uses (PNG, JPEG, WebP) and reads every material. Images that cannot
// be decoded here (KTX2 / KHR_texture_basisu) leave the texture out: the base colour factor alone is
// drawn and a warning names the image. A damaged PNG/JPEG/WebP throws MeshIoError naming the file.
std::shared_ptr<const MaterialSet> load_materials(const GltfAsset& asset);
// The grey material bare meshes are drawn with: base colour 0.8, dielectric, roughness 0.6,
// double-sided (mesh files often mix orientations).
std::shared_ptr<const MaterialSet> default_materials();

// The drawn triangles, flattened: vertices are unique per drawn instance of a primitive.
struct Scene {
  std::shared_ptr<const MaterialSet> materials;
  // Per vertex, world space (float: what the ray caster takes, and precise enough for shading).
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;   // unit; unused for flat-shaded triangles
  std::vector<Eigen::Vector4f> tangents;  // xyz unit, w = bitangent handedness; zero without normal map
  // The UV each texture slot reads (its TEXCOORD_n, KHR_texture_transform applied per vertex, which
  // is exact because the transform is affine), indexed by TextureSlot.
  std::vector<Eigen::Vector2f> uv[kTextureSlots];
  std::vector<Eigen::Vector4f> colors;  // COLOR_0 (rgba; a = 1 for VEC3) or 1
  // Triangles counter-clockwise seen from their front in world space (mirroring transforms are
  // undone here), in three groups: [0, single_sided) opaque single-sided (back-face culled),
  // [single_sided, first_alpha) opaque double-sided, [first_alpha, end) MASK or BLEND (the only ones
  // whose hits need their alpha looked up).
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> triangle_material;
  std::vector<std::uint8_t> triangle_flat;  // 1: the primitive had no NORMAL (glTF: flat shading)
  std::size_t single_sided = 0;
  std::size_t first_alpha = 0;
  std::vector<std::string> warnings;  // the material set's, and primitives left out

  // The bounding sphere that frames the camera: centre of the bounding box, radius to the farthest
  // vertex.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0;

  // The ray caster's structure over `triangles`, built the first time a ray is cast
  // (ray_accelerator in render/accelerator.h): a rasterized render never needs it. Copies of the
  // scene share it.
  std::shared_ptr<AcceleratorSlot> accel;

  std::size_t num_triangles() const { return triangles.size(); }
};

// The asset's default scene, each tuned primitive of each instance with `geometry_of(i)` as the
// geometry of asset.primitives[i] (the read one, or a candidate's), every other one as read (see
// the top of this file). Throws MeshIoError naming the asset when nothing is left to draw.
using GeometryOf = std::function<const PrimitiveGeometry&(std::size_t primitive)>;
Scene build_scene(const GltfAsset& asset, const GeometryOf& geometry_of);
Scene build_scene(const GltfAsset& asset, const GeometryOf& geometry_of,
                  std::shared_ptr<const MaterialSet> materials);
Scene build_scene(const GltfAsset& asset);  // the geometry as read
// The same at a pose: `node_worlds` (one per asset.nodes, e.g. node_world_transforms of
// animated_locals, core/gltf_animation.h) place every instance (its node's world times its GPU
// instance's TRS) and every skin's joints; nullptr is the rest pose. Morph weights stay the defaults.
Scene build_scene(const GltfAsset& asset, const GeometryOf& geometry_of,
                  std::shared_ptr<const MaterialSet> materials,
                  const std::vector<Eigen::Matrix4d>* node_worlds);
// A bare mesh with the default grey material; per-corner normals when it has them, otherwise flat
// shading, as glTF draws a primitive without NORMAL (jodtune's GLB of such a mesh has none, so
// that is how what it ships looks); COLOR_0 from Mesh::colors; texture coordinates are not used (there is no
// texture).
Scene build_scene(const Mesh& mesh, const std::string& name);
// The same with another material (untextured: its texture refs are ignored).
Scene build_scene(const Mesh& mesh, const std::string& name, const Material& material);

}  // namespace jt::render
