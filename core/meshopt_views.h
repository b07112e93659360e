// EXT_meshopt_compression buffer views: their JSON read and checked, their streams decoded with
// meshoptimizer into the bytes the views describe, and the form in which the writer stores a
// primitive as such views.
// Specification: The Khronos Group, "EXT_meshopt_compression" (glTF 2.0 extension, ratified),
// including Appendix A (bitstreams: attributes, triangles, indices) and Appendix B (filters).
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace jt {

enum class MeshoptMode { Attributes, Triangles, Indices };
enum class MeshoptFilter { None, Octahedral, Quaternion, Exponential };

const char* meshopt_mode_name(MeshoptMode mode);        // "ATTRIBUTES", ...
const char* meshopt_filter_name(MeshoptFilter filter);  // "NONE", ...

// One compressed buffer view as the writer stores it: the stream and what it decodes to (`count`
// elements of `byte_stride` bytes, the view's byteLength).
struct MeshoptView {
  std::vector<std::uint8_t> stream;
  std::size_t count = 0, byte_stride = 0;
  MeshoptMode mode = MeshoptMode::Attributes;
  MeshoptFilter filter = MeshoptFilter::None;
  int target = 0;  // bufferView.target: 34962 vertex data, 34963 indices, 0 none
  std::size_t decoded_bytes() const { return count * byte_stride; }
};

// A primitive as EXT_meshopt_compression views: views[i] holds the i-th attribute of the
// replacement's decoded geometry (its accessor's shape is that attribute's), the last view the
// triangle list (index size = its byte_stride).
struct MeshoptPrimitive {
  std::vector<MeshoptView> views;
};

// The most bytes a stream can decode to, per byte of stream: the attribute codec spends at least
// 2 header bits on each group of 16 bytes of a byte column (a block of 256 elements costs
// byteStride * 4 bytes of headers), the triangle codec at least one byte per triangle and the
// index codec one per index. A count beyond this is refused before anything is allocated.
inline constexpr std::size_t kMeshoptMaxExpansion = 64;

namespace gltf {

// True when `view` (a bufferView object) carries EXT_meshopt_compression.
bool is_meshopt_view(const nlohmann::json& view);

// Checks every compressed view's extension against the buffers and the specification's rules,
// sizes each data-less buffer (`dataless[b]`: a buffer with no data of its own, only there for
// compressed views to decode into), and decodes every compressed view into its place in its buffer,
// so that accessors read decoded bytes. A data-less buffer may be no larger than the streams in the file
// can decode to, and only compressed views may lie in one. Throws MeshIoError naming `name`.
void decode_meshopt_views(const nlohmann::json& doc, std::vector<std::string>& buffers,
                          const std::vector<char>& dataless, const std::string& name);

// The compressed bytes of a view that is_meshopt_view (after decode_meshopt_views checked it).
std::string_view meshopt_stream(const nlohmann::json& view, const std::vector<std::string>& buffers);

}  // namespace gltf
}  // namespace jt
