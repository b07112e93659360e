// Draco and EXT_meshopt_compression round trips of one attribute (see the header).
#include "codecs/attribute_round_trip.h"

#include <draco/compression/decode.h>
#include <draco/compression/expert_encode.h>
#include <draco/point_cloud/point_cloud.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace jt::codecs {

VertexAttribute draco_round_trip(const VertexAttribute& a, int bits) {
  if (a.component_type != ComponentType::Float)
    throw std::invalid_argument("draco_round_trip: " + a.semantic + " is not a float attribute");
  if (bits < 0 || bits > 30)
    throw std::invalid_argument("draco_round_trip: bits must be 0-30, got " + std::to_string(bits));
  VertexAttribute out = a;
  const std::size_t n = a.count();
  if (n == 0) return out;
  draco::PointCloud cloud;
  cloud.set_num_points(static_cast<std::uint32_t>(n));
  draco::GeometryAttribute ga;
  // GENERIC, not NORMAL: any other type is quantized the same way; NORMAL alone is octahedral.
  ga.Init(draco::GeometryAttribute::GENERIC, nullptr, static_cast<std::uint8_t>(a.components),
          draco::DT_FLOAT32, false, static_cast<std::int64_t>(sizeof(float)) * a.components, 0);
  const int att = cloud.AddAttribute(ga, /*identity_mapping=*/true, static_cast<std::uint32_t>(n));
  std::memcpy(cloud.attribute(att)->GetAddress(draco::AttributeValueIndex(0)), a.values.data(),
              a.values.size() * sizeof(float));

  draco::ExpertEncoder encoder(cloud);
  encoder.SetEncodingMethod(draco::POINT_CLOUD_SEQUENTIAL_ENCODING);
  if (bits) encoder.SetAttributeQuantization(att, bits);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeToBuffer(&buffer);
  if (!status.ok())
    throw std::runtime_error("draco_round_trip: Draco could not encode " + a.semantic + ": " +
                             status.error_msg());
  draco::DecoderBuffer in;
  in.Init(buffer.data(), buffer.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodePointCloudFromBuffer(&in);
  if (!decoded.ok() || decoded.value()->num_points() != n || decoded.value()->num_attributes() != 1)
    throw std::runtime_error("draco_round_trip: Draco could not decode its own " + a.semantic);
  const draco::PointAttribute* back = decoded.value()->attribute(0);
  for (std::size_t i = 0; i < n; ++i)
    back->ConvertValue<float>(back->mapped_index(draco::PointIndex(static_cast<std::uint32_t>(i))),
                              static_cast<std::int8_t>(a.components), out.values.data() + i * a.components);
  return out;
}

VertexAttribute meshopt_round_trip(const VertexAttribute& a, const MeshoptBits& bits) {
  PrimitiveGeometry g;
  VertexAttribute position;
  position.semantic = "POSITION";
  position.components = 3;
  position.values.assign(3 * a.count(), 0.0f);
  g.attributes = {std::move(position), a};
  MeshoptBits b = bits;
  b.position = 0;
  b.grid.reset();
  b.reorder = false;
  return std::move(encode_meshopt_primitive(g, b).decoded.attributes[1]);
}

MeshoptBits meshopt_with(int MeshoptBits::*kind, int bits) {
  MeshoptBits b;
  b.*kind = bits;
  return b;
}

}  // namespace jt::codecs
