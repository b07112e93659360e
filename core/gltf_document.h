// The glTF container and resource layer (internal to core/): the GLB chunks, the JSON, and the bytes
// behind every buffer and image URI, each checked before use.
// Specification: glTF 2.0 §4.4 (GLB), §3.6.1 (buffers), §3.8 (URIs), RFC 2397 (data URIs).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace jt::gltf {

struct Container {
  std::string_view json_text;
  std::string_view bin;  // the BIN chunk (empty view when there is none)
  bool has_bin = false;
};

// Splits a GLB into its JSON and BIN chunks. Throws MeshIoError naming `name` and the byte offset.
Container split_glb(std::string_view bytes, const std::string& name);

nlohmann::json parse_json_text(std::string_view text, const std::string& name);

// The bytes a URI names: a base64 data URI, or a file relative to `folder` that stays inside it
// (no absolute paths, no '..' that climbs out). `folder` empty means no external files are allowed
// (a GLB given as bytes). `what` labels messages ("buffer 0", "image 2").
std::string resolve_uri(const std::string& uri, const std::filesystem::path& folder, const std::string& name,
                        const std::string& what, std::size_t* file_bytes = nullptr);

// Decodes standard or URL-safe base64; throws MeshIoError on any other character or bad padding.
std::string decode_base64(std::string_view text, const std::string& name, const std::string& what);
std::string encode_base64(std::string_view bytes);

}  // namespace jt::gltf
