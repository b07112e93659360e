// The .glb container goes through Draco's own glTF encoder (KHR_draco_mesh_compression), so the file
// is exactly what Draco's tools and the viewers that bundle Draco's decoder expect.
#include "codecs/draco_glb.h"

#include <draco/compression/draco_compression_options.h>
#include <draco/io/gltf_encoder.h>

#include <stdexcept>
#include <string>

namespace jt::codecs {

std::vector<std::uint8_t> draco_glb_bytes(draco::Mesh& dm, const EncodeOptions& o) {
  draco::DracoCompressionOptions settings;
  settings.compression_level = 10 - o.speed;
  settings.quantization_position.SetQuantizationBits(o.qp);
  settings.quantization_bits_normal = o.qn;
  settings.quantization_bits_tex_coord = o.qt;
  settings.quantization_bits_color = o.qc;
  dm.SetCompressionEnabled(true);
  dm.SetCompressionOptions(settings);
  draco::GltfEncoder encoder;
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeToBuffer(dm, &buffer);
  if (!status.ok())
    throw std::runtime_error(std::string("Draco glTF encoding failed: ") + status.error_msg());
  return std::vector<std::uint8_t>(buffer.data(), buffer.data() + buffer.size());
}

}  // namespace jt::codecs
