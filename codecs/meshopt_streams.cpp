// meshoptimizer's codecs and filters for EXT_meshopt_compression views (EXT_meshopt_compression
// specification, Appendix A and B).
#include "codecs/meshopt_streams.h"

#include <meshoptimizer.h>

#include <mutex>
#include <stdexcept>

#include "core/mesh_io.h"

namespace jt::codecs {

namespace {

// EXT_meshopt_compression requires triangle codec version 1; meshoptimizer 0.18 encodes version 0
// unless told otherwise, and the setting is global, so it is made once for the whole process.
void use_index_codec_v1() {
  static std::once_flag once;
  std::call_once(once, [] {
    meshopt_encodeIndexVersion(1);
    meshopt_encodeVertexVersion(0);
  });
}

}  // namespace

MeshoptView attribute_view(const std::vector<std::uint8_t>& bytes, std::size_t count, std::size_t stride,
                           MeshoptFilter filter, int target) {
  if (stride == 0 || stride % 4 != 0 || stride > 256 || bytes.size() != count * stride)
    throw std::invalid_argument("attribute_view: the attribute codec needs a stride that is a multiple of 4");
  use_index_codec_v1();
  MeshoptView v;
  v.stream.resize(meshopt_encodeVertexBufferBound(count, stride));
  v.stream.resize(meshopt_encodeVertexBuffer(v.stream.data(), v.stream.size(), bytes.data(), count, stride));
  v.count = count;
  v.byte_stride = stride;
  v.mode = MeshoptMode::Attributes;
  v.filter = filter;
  v.target = target;
  return v;
}

MeshoptView triangle_view(const std::vector<std::uint32_t>& indices, std::size_t vertices) {
  if (indices.size() % 3 != 0) throw std::invalid_argument("triangle_view: not a triangle list");
  use_index_codec_v1();
  MeshoptView v;
  v.stream.resize(meshopt_encodeIndexBufferBound(indices.size(), vertices));
  v.stream.resize(
      meshopt_encodeIndexBuffer(v.stream.data(), v.stream.size(), indices.data(), indices.size()));
  v.count = indices.size();
  // glTF forbids an index equal to its type's largest value (primitive restart), hence < 65535.
  v.byte_stride = vertices <= 65535 ? 2 : 4;
  v.mode = MeshoptMode::Triangles;
  v.target = 34963;
  return v;
}

MeshoptView index_sequence_view(const std::vector<std::uint32_t>& indices, std::size_t vertices,
                                std::size_t index_size) {
  if (index_size != 2 && index_size != 4)
    throw std::invalid_argument("index_sequence_view: index size 2 or 4");
  use_index_codec_v1();
  MeshoptView v;
  v.stream.resize(meshopt_encodeIndexSequenceBound(indices.size(), vertices));
  v.stream.resize(
      meshopt_encodeIndexSequence(v.stream.data(), v.stream.size(), indices.data(), indices.size()));
  v.count = indices.size();
  v.byte_stride = index_size;
  v.mode = MeshoptMode::Indices;
  v.target = 34963;
  return v;
}

std::vector<std::uint8_t> decode_view(const MeshoptView& view) {
  std::vector<std::uint8_t> out(view.decoded_bytes());
  int rc = 0;
  switch (view.mode) {
    case MeshoptMode::Attributes:
      rc = meshopt_decodeVertexBuffer(out.data(), view.count, view.byte_stride, view.stream.data(),
                                      view.stream.size());
      break;
    case MeshoptMode::Triangles:
      rc = meshopt_decodeIndexBuffer(out.data(), view.count, view.byte_stride, view.stream.data(),
                                     view.stream.size());
      break;
    case MeshoptMode::Indices:
      rc = meshopt_decodeIndexSequence(out.data(), view.count, view.byte_stride, view.stream.data(),
                                       view.stream.size());
      break;
  }
  if (rc != 0)
    throw MeshIoError("meshopt primitive: a stream does not decode (code " + std::to_string(rc) + ")");
  switch (view.filter) {
    case MeshoptFilter::Octahedral:
      meshopt_decodeFilterOct(out.data(), view.count, view.byte_stride);
      break;
    case MeshoptFilter::Quaternion:
      meshopt_decodeFilterQuat(out.data(), view.count, view.byte_stride);
      break;
    case MeshoptFilter::Exponential:
      meshopt_decodeFilterExp(out.data(), view.count, view.byte_stride);
      break;
    default:
      break;
  }
  return out;
}

std::uint32_t exponential_word(int e, std::int32_t m) {
  return (std::uint32_t(e) << 24) | (std::uint32_t(m) & 0xffffffu);
}

}  // namespace jt::codecs
