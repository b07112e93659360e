#include "tuner/primitive_encoding.h"

#include <stdexcept>

#include "tuner/asset_candidates.h"

namespace jt::tuner {

namespace {

// Streams are placed on 4-byte boundaries in the buffer.
std::size_t padded(std::size_t n) { return (n + 3) / 4 * 4; }

// Why the meshopt codec cannot take the primitive at this grid, or empty when it can.
std::string meshopt_refusal(const std::optional<MeshGrid>& grid) {
  if (!grid)
    return "integer positions: meshopt would keep them exact, off the asset's position grid; written "
           "with Draco";
  if (grid->bits > 24)
    return "the grid needs " + std::to_string(grid->bits) +
           " position bits, more than meshopt's 24; written with Draco";
  return {};
}

}  // namespace

std::string to_string(PrimitiveCodec codec) {
  switch (codec) {
    case PrimitiveCodec::Meshopt:
      return "meshopt";
    case PrimitiveCodec::Input:
      return "input";
    case PrimitiveCodec::Draco:
      break;
  }
  return "draco";
}

const PrimitiveGeometry& PrimitiveEncoding::decoded() const {
  switch (codec) {
    case PrimitiveCodec::Meshopt:
      return meshopt.decoded;
    case PrimitiveCodec::Input:
      return *input;
    case PrimitiveCodec::Draco:
      break;
  }
  return draco.decoded;
}

PrimitiveGeometry PrimitiveEncoding::release_decoded() {
  switch (codec) {
    case PrimitiveCodec::Meshopt:
      return std::move(meshopt.decoded);
    case PrimitiveCodec::Input:
      return *input;
    case PrimitiveCodec::Draco:
      break;
  }
  return std::move(draco.decoded);
}

std::size_t PrimitiveEncoding::stream_bytes() const {
  switch (codec) {
    case PrimitiveCodec::Meshopt:
      return meshopt.stream_bytes();
    case PrimitiveCodec::Input:
      return input_bytes;
    case PrimitiveCodec::Draco:
      break;
  }
  return draco.stream.size();
}

double PrimitiveEncoding::encode_seconds() const {
  return codec == PrimitiveCodec::Meshopt ? meshopt.encode_seconds
         : codec == PrimitiveCodec::Draco ? draco.encode_seconds
                                          : 0.0;
}

double PrimitiveEncoding::decode_seconds() const {
  return codec == PrimitiveCodec::Meshopt ? meshopt.decode_seconds
         : codec == PrimitiveCodec::Draco ? draco.decode_seconds
                                          : 0.0;
}

const DracoReplacement* PrimitiveEncoding::replacement(DracoReplacement& storage) const {
  switch (codec) {
    case PrimitiveCodec::Input:
      return nullptr;
    case PrimitiveCodec::Meshopt:
      storage = {{}, {}, &meshopt.decoded, &meshopt.views};
      break;
    case PrimitiveCodec::Draco:
      storage = {draco.stream, draco.attribute_ids, &draco.decoded, nullptr};
      break;
  }
  return &storage;
}

PrimitiveEncoding encode_tuned_primitive(const PrimitiveGeometry& g, const AssetPrimitive& as_read,
                                         const PrimitivePlan& plan, const std::optional<MeshGrid>& grid,
                                         const codecs::EncodeOptions& options, bool input_allowed) {
  using codecs::CodecChoice;
  PrimitiveEncoding out;
  std::string refusal = options.codec == CodecChoice::Draco ? std::string() : meshopt_refusal(grid);
  if (options.codec != CodecChoice::Draco && refusal.empty()) {
    codecs::MeshoptBits bits;
    bits.grid = grid->grid;
    bits.position = grid->bits;
    // Tangents and weights exact unless the plan says otherwise, as Draco keeps them.
    bits.tangent = 0;
    bits.weights = 0;
    apply_plan(plan, bits);
    try {
      out.meshopt = codecs::encode_meshopt_primitive(g, bits);
      out.meshopt_bytes = kMeshoptJsonBytesPerView * out.meshopt.views.views.size();
      for (const MeshoptView& v : out.meshopt.views.views) out.meshopt_bytes += padded(v.stream.size());
    } catch (const std::exception& e) {
      refusal = std::string("meshopt could not encode it (") + e.what() + "); written with Draco";
    }
  }
  out.note = refusal;
  const bool need_draco = options.codec == CodecChoice::Draco || out.meshopt_bytes == 0;
  if (options.codec != CodecChoice::Meshopt || need_draco) {
    codecs::PrimitiveBits bits = primitive_bits(options);
    apply_plan(plan, bits);
    if (grid) {
      bits.grid = grid->grid;
      bits.position = grid->bits;
    }
    try {
      out.draco = codecs::encode_primitive(g, bits);
      out.draco_bytes = kDracoJsonBytes + padded(out.draco.stream.size());
    } catch (const std::exception& e) {
      if (need_draco) throw;
      out.note = std::string("Draco could not encode it (") + e.what() + "); written with meshopt";
    }
  }
  if (options.codec == CodecChoice::Auto && input_allowed && as_read.geometry_bytes > 0) {
    out.input = &as_read.geometry;
    out.input_bytes = as_read.geometry_bytes;
  }

  // The fewest bytes; on a tie the input (nothing changes), then meshopt (the faster decoder).
  out.codec = out.meshopt_bytes ? PrimitiveCodec::Meshopt : PrimitiveCodec::Draco;
  out.bytes = out.meshopt_bytes ? out.meshopt_bytes : out.draco_bytes;
  if (options.codec == CodecChoice::Auto && out.draco_bytes && out.draco_bytes < out.bytes) {
    out.codec = PrimitiveCodec::Draco;
    out.bytes = out.draco_bytes;
  }
  if (out.input && out.input_bytes <= out.bytes) {
    out.codec = PrimitiveCodec::Input;
    out.bytes = out.input_bytes;
  }
  return out;
}

}  // namespace jt::tuner
