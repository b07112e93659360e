#include "codecs/draco_primitive_codec.h"

#include <draco/compression/decode.h>
#include <draco/compression/expert_encode.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/seconds_since.h"

namespace jt::codecs {

namespace {

void check_bits(int bits, const char* what) {
  if (bits < 0 || bits > 30)
    throw std::invalid_argument(std::string("encode_primitive: ") + what + " bits must be 0-30, got " +
                                std::to_string(bits));
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// Bits for a float attribute by its semantic; 0 (lossless) for semantics without a setting.
int float_bits(const std::string& semantic, const PrimitiveBits& b) {
  for (const auto& [name, bits] : b.per_semantic)
    if (name == semantic) return bits;
  if (semantic == "POSITION") return b.position;
  if (semantic == "NORMAL") return b.normal;
  if (semantic == "TANGENT") return b.tangent;
  if (starts_with(semantic, "TEXCOORD_")) return b.texcoord;
  if (starts_with(semantic, "COLOR_")) return b.color;
  if (starts_with(semantic, "WEIGHTS_")) return b.weights;
  return 0;
}

void check_grid(const PositionGrid& grid, const VertexAttribute& position) {
  if (!(grid.range > 0) || !std::isfinite(grid.range))
    throw std::invalid_argument("encode_primitive: the position grid's range must be positive");
  // A position outside the box would overflow the quantized range and wrap, not just lose precision.
  for (std::size_t i = 0; i < position.values.size(); ++i) {
    const int k = int(i % 3);
    const float v = position.values[i];
    if (!(v >= grid.origin[k] && v <= grid.origin[k] + grid.range))
      throw std::invalid_argument("encode_primitive: position " + std::to_string(i / 3) +
                                  " lies outside the shared position grid");
  }
}

// JOINTS_n in the smallest unsigned type glTF allows for them that holds every index (UNSIGNED_BYTE
// below 256, else UNSIGNED_SHORT): Draco stores the integers in that type, and the accessor the
// writer makes from the decoded shape declares it. The values are unchanged.
ComponentType smallest_joint_type(const VertexAttribute& joints) {
  const float top =
      joints.values.empty() ? 0.0f : *std::max_element(joints.values.begin(), joints.values.end());
  return top < 256.0f ? ComponentType::Uint8 : ComponentType::Uint16;
}

bool narrows(const VertexAttribute& a) {
  return starts_with(a.semantic, "JOINTS_") && a.component_type != ComponentType::Float && !a.normalized &&
         a.component_type != smallest_joint_type(a) &&
         (a.component_type == ComponentType::Uint16 || a.component_type == ComponentType::Uint32);
}

}  // namespace

EncodedPrimitive encode_primitive(const PrimitiveGeometry& input, const PrimitiveBits& bits) {
  PrimitiveGeometry narrowed;
  const bool narrow = std::any_of(input.attributes.begin(), input.attributes.end(), narrows);
  if (narrow) {
    narrowed = input;
    for (VertexAttribute& a : narrowed.attributes)
      if (narrows(a)) a.component_type = smallest_joint_type(a);
  }
  const PrimitiveGeometry& g = narrow ? narrowed : input;
  check_bits(bits.position, "position");
  check_bits(bits.normal, "normal");
  check_bits(bits.texcoord, "texcoord");
  check_bits(bits.color, "color");
  check_bits(bits.tangent, "tangent");
  check_bits(bits.weights, "weights");
  for (const auto& [name, value] : bits.per_semantic) check_bits(value, name.c_str());
  if (bits.speed < 0 || bits.speed > 10)
    throw std::invalid_argument("encode_primitive: speed must be 0-10, got " + std::to_string(bits.speed));
  if (g.num_triangles() == 0) throw std::runtime_error("encode_primitive: the primitive has no triangles");

  EncodedPrimitive out;
  const std::unique_ptr<draco::Mesh> dm = primitive_to_draco(g, out.attribute_ids);
  if (bits.grid) {
    if (bits.position == 0)
      throw std::invalid_argument("encode_primitive: a position grid needs position quantization bits");
    const VertexAttribute& pos = g.attributes.front();
    if (pos.components != 3 || pos.component_type != ComponentType::Float)
      throw std::invalid_argument("encode_primitive: a position grid needs float VEC3 positions");
    check_grid(*bits.grid, pos);
  }

  const auto t0 = std::chrono::steady_clock::now();
  // ExpertEncoder addresses attributes by id, not by type: TEXCOORD_0 and TEXCOORD_1, or TANGENT and
  // WEIGHTS_0 (both GENERIC), each get their own setting.
  draco::ExpertEncoder encoder(*dm);
  encoder.SetSpeedOptions(bits.speed, bits.speed);
  for (std::size_t a = 0; a < g.attributes.size(); ++a) {
    const VertexAttribute& va = g.attributes[a];
    if (va.component_type != ComponentType::Float) continue;  // integers: always lossless
    const int q = float_bits(va.semantic, bits);
    if (q == 0) continue;
    const int att = dm->GetAttributeIdByUniqueId(out.attribute_ids[a].second);
    if (va.semantic == "POSITION" && bits.grid)
      encoder.SetAttributeExplicitQuantization(att, q, 3, bits.grid->origin.data(), bits.grid->range);
    else
      encoder.SetAttributeQuantization(att, q);
  }
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeToBuffer(&buffer);
  if (!status.ok())
    throw std::runtime_error(std::string("encode_primitive: Draco encoding failed: ") + status.error_msg());
  out.stream.assign(buffer.data(), buffer.data() + buffer.size());
  out.encode_seconds = seconds_since(t0);

  // Our own stream, just made: decoding it in process is safe (untrusted streams go through
  // core's decode_draco_mesh, which isolates Draco in a child process).
  const auto t1 = std::chrono::steady_clock::now();
  draco::DecoderBuffer in;
  in.Init(reinterpret_cast<const char*>(out.stream.data()), out.stream.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&in);
  if (!decoded.ok())
    throw std::runtime_error(std::string("encode_primitive: Draco could not decode its own stream: ") +
                             decoded.status().error_msg());
  std::vector<VertexAttribute> templates;
  templates.reserve(g.attributes.size());
  for (const VertexAttribute& va : g.attributes) {
    VertexAttribute t;
    t.semantic = va.semantic;
    t.components = va.components;
    t.component_type = va.component_type;
    t.normalized = va.normalized;
    templates.push_back(std::move(t));
  }
  out.decoded = primitive_from_draco(*decoded.value(), out.attribute_ids, templates, "encoded primitive");
  out.decode_seconds = seconds_since(t1);
  return out;
}

}  // namespace jt::codecs
