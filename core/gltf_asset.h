// A whole glTF 2.0 document (.glb, or .gltf with external or data: resources), kept as the source of
// truth so that everything jodtune does not tune is written back as it came in. Reading checks every
// index, range and count against what the file can back before anything is decoded (Draco's own
// glTF importer trusts them and has crashed on malformed input, so it is not used).
// Specification: The Khronos Group, "glTF 2.0 Specification" (2021), and the KHR_draco_mesh_compression,
// EXT_meshopt_compression, KHR_mesh_quantization and KHR_texture_transform extension specifications.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/gltf_animation.h"
#include "core/gltf_uri.h"
#include "core/mesh.h"
#include "core/primitive_geometry.h"

namespace jt {

// One primitive of one mesh, as read. A primitive is tuned only when it can be written back without
// loss; otherwise it is copied byte for byte and `reason` says why.
struct AssetPrimitive {
  std::size_t mesh = 0, primitive = 0;
  int mode = 4;  // as written (strips and fans are triangulated in `geometry`)
  std::optional<std::size_t> material;
  // KHR_materials_variants: the materials its variants' mappings can show instead of `material`.
  std::vector<std::size_t> variant_materials;
  std::size_t morph_targets = 0;
  bool draco = false;  // stored with KHR_draco_mesh_compression (geometry is the decoded stream)
  bool tuned = false;
  std::string reason;          // why it is not tuned (empty when tuned)
  PrimitiveGeometry geometry;  // local space; empty when the primitive is not tuned
  // The bytes its geometry occupies: (bufferView, first byte, end) of every accessor or Draco stream
  // it reads, and their union's size. Interleaved or shared views are counted once.
  std::vector<std::array<std::size_t, 3>> geometry_ranges;
  std::size_t geometry_bytes = 0;
};

// The size of the union of byte ranges (bufferView, first, end).
std::size_t union_bytes(std::vector<std::array<std::size_t, 3>> ranges);

// One drawing of a mesh by a node of the default scene (one per EXT_mesh_gpu_instancing instance).
// Where glTF draws the mesh's vertices: without a skin, at world · v; with a skin (glTF 2.0
// §3.7.3), at instance · skinned(v), the joints placing the vertices (core/gltf_skin.h) and the
// node's own transform ignored.
struct MeshInstance {
  std::size_t node = 0, mesh = 0;
  // The node's world transform at rest, times the GPU instance's TRS when there is one.
  Eigen::Matrix4d world = Eigen::Matrix4d::Identity();
  std::optional<std::size_t> skin;  // the node's skin, index into GltfAsset::skins
  // EXT_mesh_gpu_instancing: which of the node's instances this is, and that instance's TRS alone
  // (identity without instancing), applied after skinning to a skinned mesh.
  std::optional<std::size_t> gpu_instance;
  Eigen::Matrix4d instance = Eigen::Matrix4d::Identity();
};

// A node of the document, whatever scene holds it (a skin's joints need not be in any scene).
struct AssetNode {
  std::optional<std::size_t> parent;
  Eigen::Matrix4d local = Eigen::Matrix4d::Identity();  // its matrix, or T · R · S, as stored
  Eigen::Matrix4d world = Eigen::Matrix4d::Identity();  // at rest: the locals from its root down
};

// A skin as stored (glTF 2.0 §3.7.3): its joint nodes and one inverse bind matrix per joint
// (identity when the skin has none).
struct AssetSkin {
  std::vector<std::size_t> joints;
  std::vector<Eigen::Matrix4d> inverse_bind;
};

struct AssetImage {
  std::string bytes;  // exactly as stored
  std::string mime;   // from the header (image/png, image/jpeg, image/webp, image/avif, image/ktx2)
  std::uint32_t width = 0, height = 0;
  bool external = false;  // came from a file next to a .gltf
  // An external image's path relative to the .gltf's folder, percent-decoded (core/gltf_uri.h).
  std::filesystem::path relative_path;
};

struct GltfAsset {
  std::string name;  // the path it was read from (labels messages)
  bool binary = false;
  std::filesystem::path folder;  // of a .gltf, where its relative URIs resolve
  nlohmann::json doc;
  // Bytes of every buffer; EXT_meshopt_compression's views already decoded into them (a fallback
  // buffer with no data holds its views' decoded bytes, zeros elsewhere), their streams kept.
  std::vector<std::string> buffers;
  std::vector<AssetImage> images;  // one per doc["images"]
  std::vector<AssetPrimitive> primitives;
  std::vector<MeshInstance> instances;  // default scene (or every root node when there is none)
  std::vector<AssetNode> nodes;         // one per doc["nodes"]
  std::vector<AssetSkin> skins;         // one per doc["skins"]
  std::vector<AssetAnimation> animations;  // one per doc["animations"] (core/gltf_animation.h)
  std::size_t input_bytes = 0;          // the file, plus external buffers and images
  // Every external file read (buffers and images, as opened), for fingerprinting the input.
  std::vector<std::filesystem::path> external_files;
  // What was read but deserves a word (one line each, naming the file): URIs outside the folder.
  std::vector<std::string> warnings;

  const AssetPrimitive* find(std::size_t mesh, std::size_t primitive) const;
  std::size_t image_bytes() const;
  std::size_t tuned_geometry_bytes() const;  // the union over every tuned primitive
};

// Reads a .glb or .gltf by extension. Throws MeshIoError with one line naming the file and the fault.
// `uris` says whether a .gltf's files may lie outside its folder (core/gltf_uri.h).
GltfAsset read_gltf_asset(const std::string& path, const UriPolicy& uris = {});
// The same on bytes already in memory: a GLB, or a .gltf JSON text whose resources are all data URIs.
GltfAsset parse_gltf_asset(std::string_view bytes, const std::string& name);

// Required extensions whose meaning leaves geometry alone or that the reader decodes; any other
// required extension is refused by name.
bool is_supported_required_extension(const std::string& name);

// Boundary vertices (on edges one triangle uses) closer than this fraction of the asset's largest
// side are one vertex to the metrics: the two sides of a seam, where an exporter or a per-primitive
// quantization left them apart (the sample BrainStem's primitives meet up to 8 steps of a 16-bit
// grid apart). A crack that narrow is under a pixel unless the asset spans 4096 of them, and 16 steps
// of the finest grid the tuner tries (qp 16) is far more than a candidate moves a vertex, so which
// sides merge does not depend on the candidate. Interior vertices merge only when equal.
inline constexpr double kNearCoincidentFraction = 1.0 / 4096.0;

// The world-space triangles of every tuned primitive of every instance, merged: positions where glTF
// draws them (skinned instances at the rest pose, core/gltf_skin.h; every EXT_mesh_gpu_instancing
// instance), equal positions welded and seams within kNearCoincidentFraction of the largest side
// (core/weld.h weld_seams), normals and TEXCOORD_0 kept
// per corner when every primitive has them, COLOR_0 per vertex. `geometry_of(i)` gives the geometry
// to use for primitives[i] (the read one, or a candidate's). Throws MeshIoError when nothing is left
// to tune.
template <typename GeometryOf>
Mesh asset_world_mesh(const GltfAsset& asset, GeometryOf geometry_of);
Mesh asset_world_mesh(const GltfAsset& asset);

// The same for chosen primitives: `geometries[i]` for primitives[i], nullptr to leave it out.
Mesh instances_world_mesh(const GltfAsset& asset, const std::vector<const PrimitiveGeometry*>& geometries);

// Implementation detail of asset_world_mesh: one primitive as one instance draws it. Unskinned,
// `world` takes it to world space; skinned, `joints` are its skin's joint matrices and `world` is
// applied after skinning (a GPU instance's TRS).
struct WorldPiece {
  const PrimitiveGeometry* geometry;
  const Eigen::Matrix4d* world;
  const std::vector<Eigen::Matrix4d>* joints = nullptr;
};
Mesh merge_world_pieces(const std::vector<WorldPiece>& pieces, const std::string& name);
// MeshIoError saying why no primitive of the scene can be tuned.
[[noreturn]] void throw_nothing_to_tune(const GltfAsset& asset);

template <typename GeometryOf>
Mesh asset_world_mesh(const GltfAsset& asset, GeometryOf geometry_of) {
  std::vector<const PrimitiveGeometry*> geometries(asset.primitives.size(), nullptr);
  for (std::size_t i = 0; i < asset.primitives.size(); ++i)
    if (asset.primitives[i].tuned) geometries[i] = &geometry_of(i);
  return instances_world_mesh(asset, geometries);
}

}  // namespace jt
