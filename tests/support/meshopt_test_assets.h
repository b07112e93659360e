// glTF test assets whose buffer views are compressed with EXT_meshopt_compression (EXT_meshopt_
// compression specification; glTF 2.0 §4.4 for the GLB), written by the tests themselves, and the
// hostile variants of them.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/gltf_test_assets.h"

namespace jt::test {

// dir/meshopt_grid.glb: textured_grid(4) with its primitive written by jodtune's writer as
// EXT_meshopt_compression views (codecs/meshopt_primitive_codec.h at default bits): POSITION on a
// power-of-two grid (EXPONENTIAL), NORMAL int8 octahedral (KHR_mesh_quantization), TEXCOORD_0
// unorm16, indices with the triangle codec; streams in buffer 0, a fallback buffer 1 without data.
GltfAsset meshopt_grid(const std::filesystem::path& dir);

// dir/meshopt_skinned_strip.glb: skinned_strip() as a compressor such as gltfpack lays it out:
// every buffer view but the indices through the attribute codec unfiltered (its bytes exactly),
// the indices through the index-sequence codec (INDICES), the rotation keyframes as int16
// quaternions with the QUATERNION filter (12 bits); streams in buffer 0, fallback buffer 1.
GltfAsset meshopt_skinned_strip(const std::filesystem::path& dir);

// A GLB's JSON and BIN chunk, and back (the JSON's buffers kept, buffer 0 sized to the chunk).
struct GlbParts {
  nlohmann::json doc;
  std::string bin;
};
GlbParts split_glb_file(const std::filesystem::path& path);
std::string join_glb(const GlbParts& parts);

// Hostile variants of meshopt_grid (stream ranges, counts, strides, modes, filters and fallback
// buffers that lie; truncated and garbled streams), added to hostile_files().
void add_meshopt_hostile_files(const std::filesystem::path& dir, std::vector<HostileFile>& out);

}  // namespace jt::test
