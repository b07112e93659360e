// Per-primitive quantization bits for everything but positions, decided once per asset from what
// each attribute feeds (codecs/attribute_bits.h), and stated with the rule that chose them.
//   TEXCOORD_n  --qt auto: the fewest bits keeping the error within half a texel of the largest
//               texture any material the primitive can show (its own, and every one its
//               KHR_materials_variants mappings name) samples through that set
//               (KHR_texture_transform's scale applied); a set no texture reads keeps 12 bits.
//               --qt N forces N.
//   NORMAL      --qn auto: the fewest bits whose worst angular error (Draco's octahedral coding,
//               measured on the decoded normals) is within --normal-error-deg (0.5). --qn N forces.
//   COLOR_n     at least 8 bits (--qc, when larger).
//   TANGENT, JOINTS_n, WEIGHTS_n and other attributes: lossless (tangents keep w = +-1 and unit
//               length, joints their indices, weights their sum of 1).
#pragma once

#include <string>
#include <vector>

#include "codecs/draco_codec.h"
#include "codecs/draco_primitive_codec.h"
#include "codecs/meshopt_primitive_codec.h"
#include "core/gltf_asset.h"

namespace jt::tuner {

struct AttributeRules {
  bool texcoord_auto = true;
  bool normal_auto = true;
  double normal_error_deg = 0.5;
  int texcoord_default = 12;  // for a set that no texture reads
  int color_min = 8;
};

struct AttributeChoice {
  std::string semantic;
  int bits = 0;  // 0: lossless
  std::string rule;
  double max_error = 0.0;
  std::string unit;  // "texels", "degrees", "uv units", "units"; empty when lossless
};

using PrimitivePlan = std::vector<AttributeChoice>;

// One plan per primitive of `asset` (empty for primitives that are not tuned). `inputs` are the
// tuned primitives' geometries; `forced` supplies --qn, --qt and --qc where the rules say so.
std::vector<PrimitivePlan> plan_attribute_bits(const GltfAsset& asset,
                                               const std::vector<PrimitiveGeometry>& inputs,
                                               const codecs::EncodeOptions& forced,
                                               const AttributeRules& rules);

// The plan as the codec's per-semantic bits.
void apply_plan(const PrimitivePlan& plan, codecs::PrimitiveBits& bits);

// The same plan for the meshopt codec: normal, texture-coordinate and colour bits. Bits past what
// the meshopt codec stores (normals 16, texture coordinates 24, colours 16) and lossless choices keep
// the attribute exact, so meshopt is never coarser than the plan.
void apply_plan(const PrimitivePlan& plan, codecs::MeshoptBits& bits);

}  // namespace jt::tuner
