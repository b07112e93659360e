#include <draco/compression/encode.h>

#include "core/draco_convert.h"
#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "core/mesh_writers.h"

namespace jt {

std::vector<std::uint8_t> drc_bytes(const Mesh& mesh, const DrcWriteOptions& options) {
  if (mesh.faces.empty()) throw MeshIoError("DRC: mesh has no triangles");
  const std::unique_ptr<draco::Mesh> dm = to_draco_mesh(mesh);
  draco::Encoder encoder;
  auto quantize = [&](draco::GeometryAttribute::Type type, int bits) {
    if (bits > 0) encoder.SetAttributeQuantization(type, bits);
  };
  quantize(draco::GeometryAttribute::POSITION, options.position_bits);
  quantize(draco::GeometryAttribute::NORMAL, options.normal_bits);
  quantize(draco::GeometryAttribute::TEX_COORD, options.texcoord_bits);
  quantize(draco::GeometryAttribute::COLOR, options.color_bits);
  encoder.SetSpeedOptions(options.encoding_speed, options.encoding_speed);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(*dm, &buffer);
  if (!status.ok()) throw MeshIoError(std::string("DRC: Draco encoding failed: ") + status.error_msg());
  return std::vector<std::uint8_t>(buffer.data(), buffer.data() + buffer.size());
}

void save_drc(const Mesh& mesh, const std::string& path, const DrcWriteOptions& options) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = drc_bytes(mesh, options);
  } catch (const MeshIoError& e) {
    throw MeshIoError(path + ": " + e.what());
  }
  write_file_atomically(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace jt
