// Raw Draco bitstreams (.drc) through Draco's own decoder, under a time limit.
#include <draco/compression/decode.h>

#include <chrono>
#include <condition_variable>
#include <cstring>
#include <memory>
#include <mutex>
#include <thread>

#include "core/draco_convert.h"
#include "core/mesh_readers.h"

namespace jt {
namespace {

std::string one_line(const std::string& s) {
  std::string out;
  for (char c : s) out += (c == '\n' || c == '\r') ? ' ' : c;
  if (out.size() > 200) out = out.substr(0, 200) + "...";
  return out;
}

// Shared between the caller and a decoding thread that may outlive it.
struct DecodeJob {
  std::string bytes;
  std::mutex mutex;
  std::condition_variable done_cv;
  bool done = false;
  std::unique_ptr<draco::Mesh> mesh;
  std::string error;
};

}  // namespace

std::unique_ptr<draco::Mesh> decode_draco_mesh(std::string_view bytes, const std::string& name) {
  auto job = std::make_shared<DecodeJob>();
  job->bytes.assign(bytes.data(), bytes.size());
  std::thread([job] {
    std::unique_ptr<draco::Mesh> mesh;
    std::string error;
    try {
      draco::DecoderBuffer buffer;
      buffer.Init(job->bytes.data(), job->bytes.size());
      draco::Decoder decoder;
      auto result = decoder.DecodeMeshFromBuffer(&buffer);
      if (result.ok())
        mesh = std::move(result).value();
      else
        error = result.status().error_msg_string();
    } catch (const std::exception& e) {  // bad_alloc from a count in the stream
      error = e.what();
    }
    std::lock_guard<std::mutex> lock(job->mutex);
    job->mesh = std::move(mesh);
    job->error = std::move(error);
    job->done = true;
    job->done_cv.notify_all();
  }).detach();
  const auto limit = std::chrono::milliseconds(2000 + static_cast<long long>(bytes.size() / 2000));
  std::unique_lock<std::mutex> lock(job->mutex);
  if (!job->done_cv.wait_for(lock, limit, [&] { return job->done; }))
    throw MeshIoError(name + ": Draco decoding did not finish within " +
                      std::to_string(limit.count() / 1000.0).substr(0, 4) + " s (malformed bitstream)");
  if (!job->error.empty() || !job->mesh)
    throw MeshIoError(name +
                      ": Draco decode failed: " + one_line(job->error.empty() ? "no mesh" : job->error));
  return std::move(job->mesh);
}

Mesh read_drc(std::string_view bytes, const std::string& name, CleanReport&) {
  if (bytes.size() < 5 || std::memcmp(bytes.data(), "DRACO", 5) != 0)
    throw MeshIoError(name + ": byte 0: expected the 'DRACO' signature of a .drc file");
  draco::DecoderBuffer buffer;
  buffer.Init(bytes.data(), bytes.size());
  const auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
  if (!type.ok()) throw MeshIoError(name + ": Draco header: " + one_line(type.status().error_msg_string()));
  if (type.value() != draco::TRIANGULAR_MESH)
    throw MeshIoError(name + ": Draco file holds a point cloud, not a triangle mesh");
  const std::unique_ptr<draco::Mesh> dm = decode_draco_mesh(bytes, name);
  if (dm->num_faces() == 0) throw MeshIoError(name + ": Draco mesh has no triangles");
  return from_draco_mesh(*dm, name);
}

}  // namespace jt
