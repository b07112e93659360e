// EXT_meshopt_compression buffer views read (EXT_meshopt_compression specification: the extension
// object's rules, fallback buffers, Appendix A bitstreams, Appendix B filters). meshoptimizer's
// decoders check their streams' lengths themselves but assert on strides, counts and index sizes,
// so every such parameter is checked here first, and every count against the stream's length.
#include "core/meshopt_views.h"

#include <meshoptimizer.h>

#include <cstring>

#include "core/mesh_io.h"

namespace jt {

using nlohmann::json;

const char* meshopt_mode_name(MeshoptMode mode) {
  switch (mode) {
    case MeshoptMode::Triangles:
      return "TRIANGLES";
    case MeshoptMode::Indices:
      return "INDICES";
    default:
      return "ATTRIBUTES";
  }
}

const char* meshopt_filter_name(MeshoptFilter filter) {
  switch (filter) {
    case MeshoptFilter::Octahedral:
      return "OCTAHEDRAL";
    case MeshoptFilter::Quaternion:
      return "QUATERNION";
    case MeshoptFilter::Exponential:
      return "EXPONENTIAL";
    default:
      return "NONE";
  }
}

namespace gltf {

namespace {

constexpr const char* kExt = "EXT_meshopt_compression";

struct Checked {
  std::size_t view = 0, buffer = 0, offset = 0;                  // where the decoded bytes go
  std::size_t source = 0, source_offset = 0, source_length = 0;  // the stream
  std::size_t count = 0, stride = 0;
  MeshoptMode mode = MeshoptMode::Attributes;
  MeshoptFilter filter = MeshoptFilter::None;
};

class ViewReader {
 public:
  ViewReader(const json& doc, std::vector<std::string>& buffers, const std::vector<char>& dataless,
             const std::string& name)
      : doc_(doc), buffers_(buffers), dataless_(dataless), name_(name) {}

  void run() {
    const json& views = doc_.contains("bufferViews") ? doc_["bufferViews"] : json::array();
    if (!views.is_array()) return;  // the document check names this fault
    std::size_t real_bytes = 0;
    for (std::size_t b = 0; b < buffers_.size(); ++b)
      if (!dataless_[b]) real_bytes += buffers_[b].size();
    // Every decoded byte must come from a stream byte in the file (kMeshoptMaxExpansion), so a
    // file of n bytes can make the reader hold at most 64 n decoded bytes, however its views
    // share streams.
    const std::size_t limit = kMeshoptMaxExpansion * real_bytes + 4096;
    std::vector<Checked> checked;
    std::vector<char> decode_target(buffers_.size(), 0);
    std::size_t total = 0;
    for (std::size_t v = 0; v < views.size(); ++v) {
      if (!views[v].is_object()) continue;
      if (!is_meshopt_view(views[v])) {
        if (views[v].contains("buffer") && views[v]["buffer"].is_number_unsigned() &&
            views[v]["buffer"].get<std::uint64_t>() < buffers_.size() &&
            dataless_[views[v]["buffer"].get<std::size_t>()])
          fail("bufferView " + std::to_string(v) + " lies in buffer " + views[v]["buffer"].dump() +
               ", which has no data, but is not compressed with " + kExt);
        continue;
      }
      checked.push_back(check(views[v], v));
      decode_target[checked.back().buffer] = 1;
      total += checked.back().count * checked.back().stride;
      if (total > limit)
        fail(std::string(kExt) + " views decode to more than " + std::to_string(limit) +
             " bytes, more than the file's streams can hold");
    }
    for (const Checked& c : checked)
      if (decode_target[c.source])
        fail("bufferView " + std::to_string(c.view) + ": " + kExt + " reads its stream from buffer " +
             std::to_string(c.source) + ", which compressed views also decode into");
    for (std::size_t b = 0; b < buffers_.size(); ++b) {
      if (!dataless_[b]) continue;
      const std::uint64_t declared = doc_["buffers"][b]["byteLength"].get<std::uint64_t>();
      if (declared > limit)
        fail("buffer " + std::to_string(b) + " (no data, for " + kExt + ") declares " +
             std::to_string(declared) + " bytes, more than the file's streams can decode to (" +
             std::to_string(limit) + ")");
      buffers_[b].assign(static_cast<std::size_t>(declared), '\0');
    }
    for (const Checked& c : checked) decode(c);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw MeshIoError(name_ + ": glTF: " + what); }

  std::uint64_t uint_field(const json& obj, const char* key, const std::string& what, bool required,
                           std::uint64_t fallback = 0) const {
    if (!obj.contains(key)) {
      if (required) fail(what + " has no " + key);
      return fallback;
    }
    if (!obj[key].is_number_unsigned()) fail(what + ": " + key + " is not a non-negative integer");
    return obj[key].get<std::uint64_t>();
  }

  Checked check(const json& view, std::size_t v) const {
    const std::string what = "bufferView " + std::to_string(v) + " " + kExt;
    const json& ext = view["extensions"][kExt];
    if (!ext.is_object()) fail(what + " is not an object");
    Checked c;
    c.view = v;
    c.source = uint_field(ext, "buffer", what, true);
    if (c.source >= buffers_.size())
      fail(what + ": buffer " + std::to_string(c.source) + " is not one of the " +
           std::to_string(buffers_.size()) + " buffers");
    if (dataless_[c.source])
      fail(what + ": buffer " + std::to_string(c.source) + " has no data to read a stream from");
    const std::uint64_t offset = uint_field(ext, "byteOffset", what, false),
                        length = uint_field(ext, "byteLength", what, true);
    const std::size_t size = buffers_[c.source].size();
    if (offset > size || length > size - offset)
      fail(what + " (bytes " + std::to_string(offset) + "+" + std::to_string(length) +
           ") runs past the end of buffer " + std::to_string(c.source) + " (" + std::to_string(size) +
           " bytes)");
    c.source_offset = offset;
    c.source_length = length;
    const std::uint64_t stride = uint_field(ext, "byteStride", what, true),
                        count = uint_field(ext, "count", what, true);
    if (count == 0) fail(what + ": count must be at least 1");
    if (!ext.contains("mode") || !ext["mode"].is_string()) fail(what + " has no mode");
    const std::string mode = ext["mode"].get<std::string>();
    if (mode == "ATTRIBUTES")
      c.mode = MeshoptMode::Attributes;
    else if (mode == "TRIANGLES")
      c.mode = MeshoptMode::Triangles;
    else if (mode == "INDICES")
      c.mode = MeshoptMode::Indices;
    else
      fail(what + ": mode \"" + mode + "\" is not ATTRIBUTES, TRIANGLES or INDICES");
    if (ext.contains("filter")) {
      if (!ext["filter"].is_string()) fail(what + ": filter is not a string");
      const std::string filter = ext["filter"].get<std::string>();
      if (filter == "OCTAHEDRAL")
        c.filter = MeshoptFilter::Octahedral;
      else if (filter == "QUATERNION")
        c.filter = MeshoptFilter::Quaternion;
      else if (filter == "EXPONENTIAL")
        c.filter = MeshoptFilter::Exponential;
      else if (filter != "NONE")
        fail(what + ": filter \"" + filter + "\" is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL");
    }
    const std::string bad_stride = what + ": byteStride " + std::to_string(stride);
    if (c.mode == MeshoptMode::Attributes) {
      if (stride == 0 || stride % 4 != 0 || stride > 256)
        fail(bad_stride + " is not a multiple of 4 in 4..256 (mode ATTRIBUTES)");
    } else {
      if (stride != 2 && stride != 4) fail(bad_stride + " is not 2 or 4 (mode " + mode + ")");
      if (c.filter != MeshoptFilter::None) fail(what + ": mode " + mode + " takes no filter");
      if (c.mode == MeshoptMode::Triangles && count % 3 != 0)
        fail(what + ": count " + std::to_string(count) + " is not a multiple of 3 (mode TRIANGLES)");
    }
    if ((c.filter == MeshoptFilter::Octahedral && stride != 4 && stride != 8) ||
        (c.filter == MeshoptFilter::Quaternion && stride != 8))
      fail(bad_stride + " does not suit filter " + meshopt_filter_name(c.filter));
    // Before count * stride is formed (or allocated): no stream can decode to more than this.
    if (count > kMeshoptMaxExpansion * length / stride)
      fail(what + ": " + std::to_string(count) + " elements of " + std::to_string(stride) +
           " bytes cannot come from a " + std::to_string(length) + "-byte stream (truncated?)");
    c.count = static_cast<std::size_t>(count);
    c.stride = static_cast<std::size_t>(stride);
    const std::string vwhat = "bufferView " + std::to_string(v);
    c.buffer = uint_field(view, "buffer", vwhat, true);
    if (c.buffer >= buffers_.size())
      fail(vwhat + ": buffer " + std::to_string(c.buffer) + " is not one of the " +
           std::to_string(buffers_.size()) + " buffers");
    c.offset = uint_field(view, "byteOffset", vwhat, false);
    if (uint_field(view, "byteLength", vwhat, true) != count * stride)
      fail(vwhat + ": byteLength " + view["byteLength"].dump() + " is not " + kExt +
           "'s count × byteStride (" + std::to_string(count * stride) + ")");
    if (view.contains("byteStride") && uint_field(view, "byteStride", vwhat, false) != stride)
      fail(vwhat + ": byteStride " + view["byteStride"].dump() + " differs from " + kExt + "'s (" +
           std::to_string(stride) + ")");
    return c;
  }

  void decode(const Checked& c) const {
    std::string& target = buffers_[c.buffer];
    const std::size_t bytes = c.count * c.stride;
    if (c.offset > target.size() || bytes > target.size() - c.offset)
      fail("bufferView " + std::to_string(c.view) + " (bytes " + std::to_string(c.offset) + "+" +
           std::to_string(bytes) + ") runs past the end of buffer " + std::to_string(c.buffer) + " (" +
           std::to_string(target.size()) + " bytes)");
    const auto* src = reinterpret_cast<const unsigned char*>(buffers_[c.source].data()) + c.source_offset;
    std::vector<unsigned char> out(bytes);
    int rc = 0;
    switch (c.mode) {
      case MeshoptMode::Attributes:
        rc = meshopt_decodeVertexBuffer(out.data(), c.count, c.stride, src, c.source_length);
        break;
      case MeshoptMode::Triangles:
        rc = meshopt_decodeIndexBuffer(out.data(), c.count, c.stride, src, c.source_length);
        break;
      case MeshoptMode::Indices:
        rc = meshopt_decodeIndexSequence(out.data(), c.count, c.stride, src, c.source_length);
        break;
    }
    if (rc != 0)
      fail("bufferView " + std::to_string(c.view) + ": the " + meshopt_mode_name(c.mode) + " stream of " +
           kExt + " does not decode (malformed, truncated or of an unknown version; code " +
           std::to_string(rc) + ")");
    switch (c.filter) {
      case MeshoptFilter::Octahedral:
        meshopt_decodeFilterOct(out.data(), c.count, c.stride);
        break;
      case MeshoptFilter::Quaternion:
        meshopt_decodeFilterQuat(out.data(), c.count, c.stride);
        break;
      case MeshoptFilter::Exponential:
        meshopt_decodeFilterExp(out.data(), c.count, c.stride);
        break;
      default:
        break;
    }
    std::memcpy(&target[c.offset], out.data(), bytes);
  }

  const json& doc_;
  std::vector<std::string>& buffers_;
  const std::vector<char>& dataless_;
  const std::string& name_;
};

}  // namespace

bool is_meshopt_view(const json& view) {
  return view.is_object() && view.contains("extensions") && view["extensions"].is_object() &&
         view["extensions"].contains(kExt);
}

void decode_meshopt_views(const json& doc, std::vector<std::string>& buffers,
                          const std::vector<char>& dataless, const std::string& name) {
  ViewReader(doc, buffers, dataless, name).run();
}

std::string_view meshopt_stream(const json& view, const std::vector<std::string>& buffers) {
  const json& ext = view["extensions"][kExt];
  return std::string_view(buffers[ext["buffer"].get<std::size_t>()])
      .substr(ext.value("byteOffset", std::size_t(0)), ext["byteLength"].get<std::size_t>());
}

}  // namespace gltf
}  // namespace jt
