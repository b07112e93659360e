#include "tuner/attribute_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "codecs/attribute_bits.h"
#include "core/gltf_materials.h"

namespace jt::tuner {

namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Largest decoding error of a uniform quantization of values spanning `range` in `bits`.
double uniform_error(const VertexAttribute& a, int bits) {
  double range = 0.0;
  for (int k = 0; k < a.components; ++k) {
    float lo = a.at(0)[k], hi = lo;
    for (std::size_t i = 1; i < a.count(); ++i) {
      lo = std::min(lo, a.at(i)[k]);
      hi = std::max(hi, a.at(i)[k]);
    }
    range = std::max(range, double(hi) - lo);
  }
  return range / (std::ldexp(1.0, bits) - 1.0) / 2.0;
}

AttributeChoice texcoord_choice(const GltfAsset& asset, const AssetPrimitive& p, const VertexAttribute& a,
                                const codecs::EncodeOptions& forced, const AttributeRules& rules) {
  AttributeChoice c;
  c.semantic = a.semantic;
  const int set = std::atoi(a.semantic.c_str() + 9);
  // Every material the primitive can show counts: its own and those its KHR_materials_variants
  // mappings switch to.
  double texels = p.material ? texels_for_texcoord(asset, *p.material, set) : 0.0;
  for (std::size_t m : p.variant_materials) texels = std::max(texels, texels_for_texcoord(asset, m, set));
  const double range = codecs::uv_range(a);
  if (!rules.texcoord_auto) {
    c.bits = forced.qt;
    c.rule = "given: " + std::to_string(forced.qt) + " bits";
  } else if (texels > 0) {
    c.bits = codecs::texcoord_bits_for(range, texels);
    c.rule = "half a texel: uv range " + number(range) + " on " + number(texels) + " texels";
  } else {
    c.bits = rules.texcoord_default;
    c.rule = "no texture reads this set: default " + std::to_string(rules.texcoord_default) + " bits";
  }
  if (texels > 0) {
    c.max_error = codecs::texcoord_error_texels(range, texels, c.bits);
    c.unit = "texels";
  } else {
    c.max_error = range / (std::ldexp(1.0, c.bits) - 1.0) / 2.0;
    c.unit = "uv units";
  }
  return c;
}

}  // namespace

std::vector<PrimitivePlan> plan_attribute_bits(const GltfAsset& asset,
                                               const std::vector<PrimitiveGeometry>& inputs,
                                               const codecs::EncodeOptions& forced,
                                               const AttributeRules& rules) {
  std::vector<PrimitivePlan> plans(asset.primitives.size());
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const AssetPrimitive& p = asset.primitives[i];
    if (!p.tuned) continue;
    for (const VertexAttribute& a : inputs[i].attributes) {
      if (a.semantic == "POSITION") continue;  // the asset's grid, per candidate
      AttributeChoice c;
      c.semantic = a.semantic;
      const bool is_float = a.component_type == ComponentType::Float;
      if (!is_float) {
        c.rule = "integer values: lossless";
      } else if (starts_with(a.semantic, "TEXCOORD_")) {
        c = texcoord_choice(asset, p, a, forced, rules);
      } else if (a.semantic == "NORMAL") {
        if (rules.normal_auto) {
          const codecs::NormalBits nb = codecs::normal_bits_for(a, rules.normal_error_deg);
          c.bits = nb.bits;
          c.max_error = nb.max_error_deg;
          c.rule = "angular error <= " + number(rules.normal_error_deg) + " deg on the decoded normals";
        } else {
          c.bits = forced.qn;
          c.max_error = codecs::octahedral_error_deg(a, forced.qn);
          c.rule = "given: " + std::to_string(forced.qn) + " bits";
        }
        c.unit = "degrees";
      } else if (starts_with(a.semantic, "COLOR_")) {
        c.bits = std::max(rules.color_min, forced.qc);
        c.rule = "colours: at least " + std::to_string(rules.color_min) + " bits";
        c.max_error = uniform_error(a, c.bits);
        c.unit = "units";
      } else if (a.semantic == "TANGENT") {
        c.rule = "lossless: tangents keep unit length and w = +-1";
      } else if (starts_with(a.semantic, "WEIGHTS_")) {
        c.rule = "lossless: weights keep summing to 1";
      } else {
        c.rule = "lossless";
      }
      plans[i].push_back(std::move(c));
    }
  }
  return plans;
}

void apply_plan(const PrimitivePlan& plan, codecs::PrimitiveBits& bits) {
  bits.per_semantic.clear();
  for (const AttributeChoice& c : plan) bits.per_semantic.emplace_back(c.semantic, c.bits);
}

void apply_plan(const PrimitivePlan& plan, codecs::MeshoptBits& bits) {
  // One setting covers every set of a kind: the finest any of them asks for, 0 (exact) the finest.
  const auto finest = [](std::optional<int>& kind, int b, int least, int most) {
    const int wanted = b == 0 || b > most ? 0 : std::max(b, least);
    if (!kind || wanted == 0 || (*kind != 0 && wanted > *kind)) kind = wanted;
  };
  std::optional<int> normal, texcoord, color;
  for (const AttributeChoice& c : plan) {
    if (c.semantic == "NORMAL") finest(normal, c.bits, 4, 16);
    if (starts_with(c.semantic, "TEXCOORD_")) finest(texcoord, c.bits, 1, 24);
    if (starts_with(c.semantic, "COLOR_")) finest(color, c.bits, 1, 16);
  }
  if (normal) bits.normal = *normal;
  if (texcoord) bits.texcoord = *texcoord;
  if (color) bits.color = *color;
}

}  // namespace jt::tuner
