// Per-primitive quantization bits for everything but positions, decided once per asset from what
// each attribute feeds (codecs/attribute_bits.h), and stated with the rule that chose them, for
// each codec: Draco quantizes floats uniformly per component on one range (normals octahedrally),
// EXT_meshopt_compression stores unorm integers, octahedral vectors and power-of-two grids, so the
// same rule can need different bits; every error below is measured on what that codec decodes.
//   TEXCOORD_n  --qt auto: the fewest bits keeping the error within half a texel of the largest
//               texture any material the primitive can show (its own, and every one its
//               KHR_materials_variants mappings name) samples through that set (each textureInfo's
//               texCoord, KHR_texture_transform's texCoord and scale applied); a set no texture
//               reads keeps 12 bits. --qt N forces N. Unit: texels (uv units without a texture).
//   NORMAL      --qn auto: the fewest bits whose worst angle between a normal and its decoded
//               value is within --normal-error-deg (0.5). --qn N forces N. Unit: degrees.
//   TANGENT     the fewest bits whose worst angle between a tangent's xyz and its decoded xyz is
//               within the same bound (Draco: uniform per component, 4-24 bits; meshopt:
//               octahedral, 4-16); w stays +-1 (Draco decodes it to within float rounding of +-1,
//               stated in the rule). Unit: degrees.
//   COLOR_n     the fewest bits, at least --qc / 8, whose decoded colours are within half a display
//               step of the input as the display shows them: 8 bits is the display's own 1/255
//               step, but glTF colours are linear and the sRGB encoding stretches dark values, so
//               dark colours take more. Unit: display steps (1/255 of the sRGB value).
//   WEIGHTS_n   the fewest bits whose worst skinned displacement |sum_i (w'_i - w_i) J_i v|, the
//               decoded weights renormalized to sum to 1 as three.js's GLTFLoader does
//               (normalizeSkinWeights), over every skin that draws the primitive at every given
//               pose, and at each of them with any one joint bent by up to 90 degrees about any
//               axis through it (the bind pose, often the rest pose, shows no weight: a bound
//               over bends, codecs/skin_weight_error.h), is within half the asset's position grid
//               step at the finest qp the search tries (tuner/position_grid.h): weights never move
//               a vertex more than positions do. Every WEIGHTS_n set of a primitive takes the same
//               bits. Lossless where no skin draws the primitive or no pose shows the weights.
//               Unit: world units.
//   JOINTS_n    lossless indices, stored in the smallest unsigned type that holds them
//               (UNSIGNED_BYTE when every index is below 256), by both codecs.
//   Other attributes: lossless.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "codecs/draco_codec.h"
#include "codecs/draco_primitive_codec.h"
#include "codecs/meshopt_primitive_codec.h"
#include "core/gltf_asset.h"
#include "core/gltf_skin.h"
#include "tuner/defaults.h"

namespace jt::tuner {

struct AttributeRules {
  bool texcoord_auto = true;
  bool normal_auto = true;
  double normal_error_deg = 0.5;  // normals and tangents
  int texcoord_default = 12;      // for a set that no texture reads
  int color_min = 8;
  double color_error_steps = 0.5;  // display steps of 1/255
  // The finest qp the search tries: skin weights may move a vertex by half the grid step there.
  int finest_qp = kLastQp;
  // Each pose also counts with any one joint bent by up to this much (codecs/skin_weight_error.h):
  // a skin plays animations the file does not hold, and the bind pose shows no weight at all.
  double weights_bend_deg = 90.0;
};

// The rule's bits and largest error for one codec (0 bits: lossless / kept exactly, error 0).
struct CodecChoice {
  int bits = 0;
  double max_error = 0.0;
};

struct AttributeChoice {
  AttributeChoice() = default;
  // An entry whose codecs agree (positions: both quantize on the asset's grid at the same qp).
  AttributeChoice(std::string semantic_, int bits_, std::string rule_, double max_error_, std::string unit_)
      : semantic(std::move(semantic_)),
        bits(bits_),
        rule(std::move(rule_)),
        max_error(max_error_),
        unit(std::move(unit_)),
        meshopt{bits_, max_error_} {}
  std::string semantic;
  int bits = 0;  // Draco's; 0: lossless
  std::string rule;
  double max_error = 0.0;  // Draco's
  std::string unit;        // "texels", "degrees", "uv units", "display steps", "units"; empty when lossless
  CodecChoice meshopt;     // the same rule for EXT_meshopt_compression (codecs::MeshoptBits)
};

using PrimitivePlan = std::vector<AttributeChoice>;

// One plan per primitive of `asset` (empty for primitives that are not tuned). `inputs` are the
// tuned primitives' geometries; `forced` supplies --qn, --qt and --qc where the rules say so;
// `poses` are the skin poses the weights' rule holds at (e.g. the rest pose and an animation's).
std::vector<PrimitivePlan> plan_attribute_bits(const GltfAsset& asset,
                                               const std::vector<PrimitiveGeometry>& inputs,
                                               const codecs::EncodeOptions& forced,
                                               const AttributeRules& rules,
                                               const std::vector<SkinPose>& poses);
// The same at the rest pose alone.
std::vector<PrimitivePlan> plan_attribute_bits(const GltfAsset& asset,
                                               const std::vector<PrimitiveGeometry>& inputs,
                                               const codecs::EncodeOptions& forced,
                                               const AttributeRules& rules);

// The plan with each entry's bits and error replaced by meshopt's: what a report states for a
// primitive written with EXT_meshopt_compression.
PrimitivePlan meshopt_view(const PrimitivePlan& plan);

// The plan as the codec's per-semantic bits.
void apply_plan(const PrimitivePlan& plan, codecs::PrimitiveBits& bits);

// The plan as meshopt's per-kind bits: each kind the largest of its semantics' meshopt bits
// (TEXCOORD_0 and TEXCOORD_1 share MeshoptBits::texcoord), so every set stays within its bound;
// a kind the primitive does not have keeps `bits`' value. Positions are not touched.
void apply_plan(const PrimitivePlan& plan, codecs::MeshoptBits& bits);

}  // namespace jt::tuner
