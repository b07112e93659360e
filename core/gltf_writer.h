// Writing a glTF asset back with only its tuned primitives changed: each replaced primitive becomes a
// KHR_draco_mesh_compression stream carrying all its attributes; scenes, nodes, materials, textures,
// images (same bytes), skins, animations, cameras, extras and every extension pass through; buffer
// views and accessors nothing references any more are dropped, so the buffer is compacted, unless
// an extension the writer does not know is present (it may refer to them: see writer_warnings).
// A .gltf's files all lie inside its folder, named from the input's URIs without any leading "..",
// their URIs percent-encoded. Images may be replaced too (ImageReplacements): PNG and JPEG in place,
// WebP and AVIF through the EXT_texture_webp / EXT_texture_avif texture extensions. Animation
// samplers may be replaced (AnimationReplacements, core/gltf_animation_replacement.h).
// Specification: glTF 2.0 (§3.6 buffers/accessors, §3.8 URIs, §4.4 GLB), EXT_structural_metadata
// (property tables name buffer views), KHR_draco_mesh_compression (accessors keep count,
// componentType, type and POSITION min/max, and have no bufferView), EXT_meshopt_compression
// (compressed views, a fallback buffer without data), KHR_mesh_quantization (integer normals),
// EXT_texture_webp and EXT_texture_avif (a texture's extension names the image; without a core
// `source` the extension must be in extensionsRequired).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/draco_primitive.h"
#include "core/gltf_animation_replacement.h"
#include "core/gltf_asset.h"
#include "core/gltf_image_replacement.h"
#include "core/meshopt_views.h"

namespace jt {

// A tuned primitive's new geometry: a Draco stream; or EXT_meshopt_compression views (`meshopt`
// set: one per attribute of `decoded`, in its order and component types, then the indices); or
// (neither) plain accessors written from `decoded` in each attribute's own component type.
struct DracoReplacement {
  std::vector<std::uint8_t> stream;            // the Draco bitstream; empty: write `decoded` uncompressed
  DracoAttributeIds attribute_ids;             // semantic -> Draco unique id
  const PrimitiveGeometry* decoded = nullptr;  // what the stream decodes to (counts, types, bounds)
  const MeshoptPrimitive* meshopt = nullptr;   // set: written as these views, `stream` unused
};

// by_primitive[i] replaces asset.primitives[i] (nullptr keeps it as it is).
using AssetReplacements = std::vector<const DracoReplacement*>;

enum class AssetFormat { Glb, Gltf };
AssetFormat asset_format_for(const std::string& path);  // by extension; throws MeshIoError otherwise

// The files of the written asset, in memory: for Glb one file; for Gltf the .gltf first, then its
// .bin and any external images (names relative to the output folder). A replaced image of a .gltf
// that came from a file or a data URI is written as a file named after it (or "<stem>_image<i>"),
// its extension the new format's (.png, .jpg, .webp, .avif).
struct AssetFiles {
  std::vector<std::pair<std::string, std::string>> files;
  std::size_t total_bytes() const;
  std::size_t geometry_bytes = 0;  // bytes of the Draco or meshopt streams written for replaced primitives
  std::size_t animation_bytes = 0;  // bytes written for replaced animation samplers (floats or streams)
};
AssetFiles serialize_asset(const GltfAsset& asset, const AssetReplacements& replacements, AssetFormat format,
                           const std::string& stem, const ImageReplacements& images = {},
                           const AnimationReplacements& animations = {});

// serialize_asset(...).total_bytes() without copying the buffer's bytes (for sizing candidates).
std::size_t serialized_size(const GltfAsset& asset, const AssetReplacements& replacements, AssetFormat format,
                            const std::string& stem, const ImageReplacements& images = {},
                            const AnimationReplacements& animations = {});

// One line each, naming the asset, about what the written file keeps and why (an extension the
// writer does not know stops compaction). Empty when there is nothing to say.
std::vector<std::string> writer_warnings(const GltfAsset& asset);

// Writes next to `path` (each file through a temporary name and a rename; on failure nothing new is
// left behind). Returns the bytes written, all files together.
std::size_t write_asset(const GltfAsset& asset, const AssetReplacements& replacements,
                        const std::string& path, const ImageReplacements& images = {},
                        const AnimationReplacements& animations = {});

}  // namespace jt
