#include "codecs/draco_codec.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>

#include <chrono>
#include <stdexcept>

#include "codecs/draco_glb.h"
#include "core/draco_convert.h"
#include "core/file_bytes.h"
#include "core/mesh_readers.h"
#include "core/mesh_writers.h"
#include "core/seconds_since.h"

namespace jt::codecs {

namespace {

std::vector<std::uint8_t> encode_drc(const draco::Mesh& dm, const EncodeOptions& o) {
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, o.qp);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, o.qn);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, o.qt);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::COLOR, o.qc);
  encoder.SetSpeedOptions(o.speed, o.speed);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(dm, &buffer);
  if (!status.ok()) throw std::runtime_error(std::string("Draco encoding failed: ") + status.error_msg());
  return std::vector<std::uint8_t>(buffer.data(), buffer.data() + buffer.size());
}

jt::Mesh decode_drc(const std::vector<std::uint8_t>& drc, jt::CleanReport& report) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(drc.data()), drc.size());
  draco::Decoder decoder;
  auto result = decoder.DecodeMeshFromBuffer(&buffer);
  if (!result.ok())
    throw std::runtime_error(std::string("Draco could not decode its own bitstream: ") +
                             result.status().error_msg());
  const std::string name = "Draco mesh decoded at its quantization";
  jt::Mesh mesh = jt::from_draco_mesh(*result.value(), name);
  jt::clean_mesh(mesh, name, report);
  return mesh;
}

}  // namespace

Encoded encode(const jt::Mesh& mesh, const EncodeOptions& options) {
  check_options(options);
  if (mesh.faces.empty()) throw std::runtime_error("encode: the mesh has no triangles");
  Encoded out;
  out.qp = options.qp;
  const std::unique_ptr<draco::Mesh> dm = jt::to_draco_mesh(mesh);
  const auto t0 = std::chrono::steady_clock::now();
  out.drc = encode_drc(*dm, options);
  out.encode_seconds = seconds_since(t0);
  out.drc_bytes = out.drc.size();
  const auto t1 = std::chrono::steady_clock::now();
  jt::CleanReport report;
  out.decoded = decode_drc(out.drc, report);
  out.decode_seconds = seconds_since(t1);
  out.collapsed_faces = report.dropped_degenerate_faces;
  out.collapsed_vertices = report.dropped_unreferenced_vertices;
  // The GLB is a second Draco encode of the same mesh with the same settings, not a wrapper around
  // out.drc: Draco's glTF encoder stores texture coordinates flipped to glTF's convention (v -> 1 - v)
  // inside its bitstream, so that bitstream would not be a faithful .drc. Positions quantize on the
  // same grid in both, so the geometry read back from either file is the same.
  out.glb_bytes = draco_glb_bytes(*dm, options).size();  // last: it marks dm for compression
  return out;
}

std::vector<std::uint8_t> make_draco_glb(const jt::Mesh& mesh, const EncodeOptions& options) {
  check_options(options);
  if (mesh.faces.empty()) throw std::runtime_error("encode: the mesh has no triangles");
  return draco_glb_bytes(*jt::to_draco_mesh(mesh), options);
}

std::size_t uncompressed_glb_size(const jt::Mesh& mesh) { return jt::uncompressed_glb_bytes(mesh).size(); }

void write_encoded(const jt::Mesh& mesh, const EncodeOptions& options, const std::string& path) {
  const std::string ext = jt::lower_extension(path);
  if (ext != "glb" && ext != "drc")
    throw std::runtime_error(path + ": output must end in .glb or .drc, not '." + ext + "'");
  std::vector<std::uint8_t> bytes;
  try {
    if (ext == "glb") {
      bytes = make_draco_glb(mesh, options);
    } else {
      check_options(options);
      if (mesh.faces.empty()) throw std::runtime_error("the mesh has no triangles");
      bytes = encode_drc(*jt::to_draco_mesh(mesh), options);
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  jt::write_file_atomically(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace jt::codecs
