// What the renderer draws: world-space triangles with per-vertex shading attributes and one material
// per drawn primitive, gathered from a glTF asset (instances of its primitives, node transforms
// applied) or from a bare mesh. Materials and decoded textures live in a MaterialSet built once per
// asset and shared by the scenes of all its candidates, so textures are decoded once.
#pragma once

#include <Eigen/Core>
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

struct Accelerator;  // the ray caster's acceleration structure (render/accelerator.h)

// The glTF metallic-roughness material as the renderer reads it. Alpha (alphaMode, the base colour's
// alpha) is ignored: every surface is drawn opaque, because the tuner compares geometry and
// texture-coordinate changes and blending would make that comparison depend on draw order.
// Emission and occlusion textures are not drawn.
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
  // is exact because the transform is affine): 0 base colour, 1 normal, 2 metallic-roughness.
  std::vector<Eigen::Vector2f> uv[3];
  std::vector<Eigen::Vector3f> colors;  // COLOR_0 (rgb) or 1
  // Triangles counter-clockwise seen from their front in world space (mirroring transforms are
  // undone here); single-sided ones first, so that only those need back-face culling.
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> triangle_material;
  std::vector<std::uint8_t> triangle_flat;  // 1: the primitive had no NORMAL (glTF: flat shading)
  std::size_t single_sided = 0;             // triangles[0, single_sided) are single-sided
  std::vector<std::string> warnings;        // the material set's, and primitives left out

  // The bounding sphere that frames the camera: centre of the bounding box, radius to the farthest
  // vertex.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0;

  std::shared_ptr<const Accelerator> accel;  // built by build_scene over `triangles`

  std::size_t num_triangles() const { return triangles.size(); }
};

// The asset's default scene, each tuned primitive of each instance with `geometry_of(i)` as the
// geometry of asset.primitives[i] (the read one, or a candidate's). Primitives with no geometry
// (not tuned: points, lines, morph targets ...) are left out with a warning. Throws MeshIoError naming
// the asset when nothing is left to draw.
using GeometryOf = std::function<const PrimitiveGeometry&(std::size_t primitive)>;
Scene build_scene(const GltfAsset& asset, const GeometryOf& geometry_of);
Scene build_scene(const GltfAsset& asset, const GeometryOf& geometry_of,
                  std::shared_ptr<const MaterialSet> materials);
Scene build_scene(const GltfAsset& asset);  // the geometry as read
// A bare mesh with the default grey material; per-corner normals when it has them, otherwise flat
// shading, as glTF draws a primitive without NORMAL (jodtune's GLB of such a mesh has none, so
// that is how what it ships looks); COLOR_0 from Mesh::colors; texture coordinates are not used (there is no
// texture).
Scene build_scene(const Mesh& mesh, const std::string& name);
// The same with another material (untextured: its texture refs are ignored).
Scene build_scene(const Mesh& mesh, const std::string& name, const Material& material);

}  // namespace jt::render
