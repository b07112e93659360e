#include "tuner/decode_cost.h"

#include <draco/compression/decode.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <string_view>
#include <vector>

#include "core/mesh_io.h"
#include "core/meshopt_views.h"
#include "core/seconds_since.h"

namespace jt::tuner {

namespace {

using nlohmann::json;

// One compressed view as EXT_meshopt_compression describes it.
struct MeshoptJob {
  std::string_view stream;
  std::size_t count = 0, stride = 0;
  std::string mode, filter;
};

// One KHR_draco_mesh_compression stream.
std::vector<std::string_view> draco_streams(const GltfAsset& asset) {
  std::vector<std::string_view> out;
  const json& views = asset.doc.value("bufferViews", json::array());
  for (const json& mesh : asset.doc.value("meshes", json::array()))
    for (const json& prim : mesh.value("primitives", json::array())) {
      if (!prim.contains("extensions") || !prim["extensions"].contains("KHR_draco_mesh_compression"))
        continue;
      const json& view =
          views.at(prim["extensions"]["KHR_draco_mesh_compression"]["bufferView"].get<std::size_t>());
      const std::string& buffer = asset.buffers.at(view.value("buffer", std::size_t(0)));
      out.push_back(std::string_view(buffer).substr(view.value("byteOffset", std::size_t(0)),
                                                    view["byteLength"].get<std::size_t>()));
    }
  return out;
}

std::vector<MeshoptJob> meshopt_jobs(const GltfAsset& asset) {
  std::vector<MeshoptJob> out;
  for (const json& view : asset.doc.value("bufferViews", json::array())) {
    if (!gltf::is_meshopt_view(view)) continue;
    const json& ext = view["extensions"]["EXT_meshopt_compression"];
    MeshoptJob j;
    j.stream = gltf::meshopt_stream(view, asset.buffers);
    j.count = ext["count"].get<std::size_t>();
    j.stride = ext["byteStride"].get<std::size_t>();
    j.mode = ext.value("mode", std::string("ATTRIBUTES"));
    j.filter = ext.value("filter", std::string("NONE"));
    out.push_back(j);
  }
  return out;
}

void decode_draco(std::string_view stream, const std::string& name) {
  draco::DecoderBuffer in;
  in.Init(stream.data(), stream.size());
  draco::Decoder decoder;
  if (!decoder.DecodeMeshFromBuffer(&in).ok())
    throw MeshIoError(name + ": a Draco stream did not decode when its cost was measured");
}

void decode_meshopt(const MeshoptJob& j, std::vector<unsigned char>& out, const std::string& name) {
  out.resize(j.count * j.stride);
  const auto* data = reinterpret_cast<const unsigned char*>(j.stream.data());
  int rc = 0;
  if (j.mode == "ATTRIBUTES") {
    rc = meshopt_decodeVertexBuffer(out.data(), j.count, j.stride, data, j.stream.size());
    if (rc == 0 && j.filter == "OCTAHEDRAL") meshopt_decodeFilterOct(out.data(), j.count, j.stride);
    if (rc == 0 && j.filter == "QUATERNION") meshopt_decodeFilterQuat(out.data(), j.count, j.stride);
    if (rc == 0 && j.filter == "EXPONENTIAL") meshopt_decodeFilterExp(out.data(), j.count, j.stride);
  } else if (j.mode == "TRIANGLES") {
    rc = meshopt_decodeIndexBuffer(out.data(), j.count, j.stride, data, j.stream.size());
  } else {
    rc = meshopt_decodeIndexSequence(out.data(), j.count, j.stride, data, j.stream.size());
  }
  if (rc != 0) throw MeshIoError(name + ": a meshopt view did not decode when its cost was measured");
}

}  // namespace

DecodeSeconds measure_decode_seconds(const GltfAsset& asset, int repeats) {
  const std::vector<std::string_view> draco = draco_streams(asset);
  const std::vector<MeshoptJob> meshopt = meshopt_jobs(asset);
  DecodeSeconds out;
  out.draco_streams = draco.size();
  out.meshopt_views = meshopt.size();
  double best_draco = std::numeric_limits<double>::infinity(), best_meshopt = best_draco;
  std::vector<unsigned char> scratch;
  for (int r = 0; r < std::max(1, repeats); ++r) {
    auto start = std::chrono::steady_clock::now();
    for (std::string_view s : draco) decode_draco(s, asset.name);
    best_draco = std::min(best_draco, seconds_since(start));
    start = std::chrono::steady_clock::now();
    for (const MeshoptJob& j : meshopt) decode_meshopt(j, scratch, asset.name);
    best_meshopt = std::min(best_meshopt, seconds_since(start));
  }
  out.draco = draco.empty() ? 0.0 : best_draco;
  out.meshopt = meshopt.empty() ? 0.0 : best_meshopt;
  return out;
}

}  // namespace jt::tuner
