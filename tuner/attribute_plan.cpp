// Attribute bits per primitive and per codec from what each attribute feeds (see the header for
// every rule, its unit and its bound).
#include "tuner/attribute_plan.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "codecs/attribute_bits.h"
#include "codecs/attribute_round_trip.h"
#include "codecs/skin_weight_error.h"
#include "core/gltf_materials.h"
#include "tuner/position_grid.h"

namespace jt::tuner {

namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Largest change of u or v after decoding, in uv units.
double uv_error(const VertexAttribute& original, const VertexAttribute& decoded) {
  double worst = 0.0;
  for (std::size_t i = 0; i < original.values.size(); ++i)
    worst = std::max(worst, std::fabs(double(decoded.values[i]) - original.values[i]));
  return worst;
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
  // One texel is 1/texels uv units; without a texture the error stays in uv units.
  const double per_uv = texels > 0 ? texels : 1.0;
  if (texels > 0) {
    c.max_error = codecs::texcoord_error_texels(range, texels, c.bits);
    c.unit = "texels";
  } else {
    c.max_error = range / (std::ldexp(1.0, c.bits) - 1.0) / 2.0;
    c.unit = "uv units";
  }
  // meshopt: unorm16 with the top bits kept in [0, 1] (a step of 2^-bits of the whole unit, not of
  // the set's range), a power-of-two grid otherwise; measured on its decoded values.
  auto meshopt_error = [&](int bits) {
    return uv_error(
               a, codecs::meshopt_round_trip(a, codecs::meshopt_with(&codecs::MeshoptBits::texcoord, bits))) *
           per_uv;
  };
  if (rules.texcoord_auto && texels > 0) {
    const codecs::MeasuredBits m = codecs::fewest_bits_within(1, 24, 0.5, meshopt_error);
    c.meshopt = {m.bits, m.max_error};
  } else {
    const int bits = std::clamp(c.bits, 1, 24);
    c.meshopt = {bits, meshopt_error(bits)};
  }
  return c;
}

AttributeChoice normal_choice(const VertexAttribute& a, const codecs::EncodeOptions& forced,
                              const AttributeRules& rules) {
  AttributeChoice c;
  c.semantic = a.semantic;
  c.unit = "degrees";
  auto meshopt_error = [&](int bits) {
    return codecs::worst_angle_deg(
        a, codecs::meshopt_round_trip(a, codecs::meshopt_with(&codecs::MeshoptBits::normal, bits)));
  };
  if (rules.normal_auto) {
    const codecs::NormalBits nb = codecs::normal_bits_for(a, rules.normal_error_deg);
    c.bits = nb.bits;
    c.max_error = nb.max_error_deg;
    c.rule = "angular error <= " + number(rules.normal_error_deg) + " deg on the decoded normals";
    const codecs::MeasuredBits m = codecs::meshopt_normal_bits(a, rules.normal_error_deg);
    c.meshopt = {m.bits, m.max_error};
  } else {
    c.bits = forced.qn;
    c.max_error = codecs::octahedral_error_deg(a, forced.qn);
    c.rule = "given: " + std::to_string(forced.qn) + " bits";
    const int bits = std::clamp(forced.qn, 4, 16);
    c.meshopt = {bits, meshopt_error(bits)};
  }
  return c;
}

AttributeChoice tangent_choice(const VertexAttribute& a, const AttributeRules& rules) {
  AttributeChoice c;
  c.semantic = a.semantic;
  c.unit = "degrees";
  const double bound = rules.normal_error_deg;
  const codecs::MeasuredBits draco = codecs::draco_tangent_bits(a, bound);
  c.rule = "angle of xyz <= " + number(bound) + " deg on the decoded tangents";
  if (draco.met) {
    c.bits = draco.bits;
    c.max_error = draco.max_error;
    // w is quantized with xyz on one range: state how close to +-1 it decodes.
    c.rule += "; Draco decodes w to within " +
              number(codecs::worst_handedness_error(a, codecs::draco_round_trip(a, draco.bits))) + " of +-1";
  } else {
    c.rule += "; Draco lossless (24 bits leave " + number(draco.max_error) + " deg)";
  }
  const codecs::MeasuredBits meshopt = codecs::meshopt_tangent_bits(a, bound);
  if (meshopt.met) c.meshopt = {meshopt.bits, meshopt.max_error};
  return c;
}

AttributeChoice color_choice(const VertexAttribute& a, const codecs::EncodeOptions& forced,
                             const AttributeRules& rules) {
  AttributeChoice c;
  c.semantic = a.semantic;
  c.unit = "display steps";
  const int lo = std::max(rules.color_min, forced.qc);
  const double bound = rules.color_error_steps;
  const codecs::MeasuredBits draco = codecs::draco_color_bits(a, lo, bound);
  c.bits = draco.bits;
  c.max_error = draco.max_error;
  c.rule = "at least " + std::to_string(lo) + " bits, within " + number(bound) +
           " of a display step (1/255 of sRGB) on the decoded colours";
  const codecs::MeasuredBits meshopt = codecs::meshopt_color_bits(a, lo, bound);
  c.meshopt = {meshopt.bits, meshopt.max_error};
  return c;
}

AttributeChoice joints_choice(const VertexAttribute& a) {
  AttributeChoice c;
  c.semantic = a.semantic;
  const float top = a.values.empty() ? 0.0f : *std::max_element(a.values.begin(), a.values.end());
  c.rule = top < 256.0f ? "lossless indices, stored as UNSIGNED_BYTE (every index < 256)"
                        : "lossless indices, stored as UNSIGNED_SHORT (index " + number(top) + ")";
  return c;
}

// Every way `p`'s mesh is drawn skinned: each instance with a skin, at each pose, with the skin's
// joint hierarchy and the joints' world origins there (world = J · inverse bind) for the bends.
std::vector<codecs::SkinPalette> palettes_of(const GltfAsset& asset, const AssetPrimitive& p,
                                             const std::vector<SkinPose>& poses, bool bends) {
  std::vector<codecs::SkinPalette> out;
  for (const MeshInstance& inst : asset.instances) {
    if (inst.mesh != p.mesh || !inst.skin || *inst.skin >= asset.skins.size()) continue;
    const AssetSkin& skin = asset.skins[*inst.skin];
    std::vector<int> parents(skin.joints.size(), -1);
    for (std::size_t k = 0; k < skin.joints.size(); ++k) {
      // The nearest ancestor node that is a joint of this skin.
      std::optional<std::size_t> up =
          skin.joints[k] < asset.nodes.size() ? asset.nodes[skin.joints[k]].parent : std::nullopt;
      for (std::size_t steps = 0; up && steps <= asset.nodes.size(); ++steps) {
        const auto it = std::find(skin.joints.begin(), skin.joints.end(), *up);
        if (it != skin.joints.end()) {
          parents[k] = int(it - skin.joints.begin());
          break;
        }
        up = *up < asset.nodes.size() ? asset.nodes[*up].parent : std::nullopt;
      }
    }
    for (const SkinPose& pose : poses) {
      if (*inst.skin >= pose.joints.size()) continue;
      codecs::SkinPalette palette;
      palette.joints = &pose.joints[*inst.skin];
      palette.after = inst.instance;
      if (bends && skin.inverse_bind.size() == palette.joints->size()) {
        palette.parents = parents;
        bool finite = true;
        for (std::size_t k = 0; k < palette.joints->size(); ++k) {
          const Eigen::Matrix4d world = (*palette.joints)[k] * skin.inverse_bind[k].inverse();
          finite = finite && world.allFinite();
          palette.origins.push_back(world.topRightCorner<3, 1>());
        }
        if (!finite) palette.parents.clear(), palette.origins.clear();  // no bends about unknown joints
      }
      out.push_back(std::move(palette));
    }
  }
  return out;
}

// The bits every WEIGHTS_n set of primitive `g` takes, per codec, with the rule; `bound` in world units.
struct WeightsPlan {
  std::string rule;
  int draco_bits = 0, meshopt_bits = 0;
  double draco_error = 0.0, meshopt_error = 0.0;
};

WeightsPlan weights_plan(const PrimitiveGeometry& g, const std::vector<codecs::SkinPalette>& palettes,
                         double bound, double bend_deg, const std::string& label) {
  WeightsPlan out;
  if (palettes.empty()) {
    out.rule = "lossless: no skin draws this primitive";
    return out;
  }
  const codecs::SkinnedWeightError meter(g, palettes, bend_deg, label);
  std::vector<const VertexAttribute*> sets;
  for (const VertexAttribute& a : g.attributes)
    if (starts_with(a.semantic, "WEIGHTS_")) sets.push_back(&a);
  auto error_with = [&](auto decode) {
    std::vector<VertexAttribute> decoded;
    for (const VertexAttribute* w : sets) decoded.push_back(decode(*w));
    return meter.worst(decoded);
  };
  // Integer weights Draco passes as they are; meshopt requantizes normalized ones too.
  const bool draco_quantizes = std::any_of(sets.begin(), sets.end(), [](const VertexAttribute* w) {
    return w->component_type == ComponentType::Float;
  });
  if (!(bend_deg > 0.0)) {
    // One bit (every weight 0 or 1, then renormalized) moves every vertex with more than one
    // influence wherever the weights show at all. Where it moves none, every joint a vertex uses
    // sits in the same place at every pose given (the bind pose, often the rest pose): the weights
    // do not show there, and so cannot be judged. Bends always show them.
    const double coarsest = error_with([](const VertexAttribute& w) {
      return codecs::meshopt_round_trip(w, codecs::meshopt_with(&codecs::MeshoptBits::weights, 1));
    });
    // Float rounding of the matrix blends leaves ~1e-16 where nothing moves.
    if (!(coarsest > bound * 1e-6)) {
      out.rule = "lossless: no given pose moves the joints a vertex uses apart";
      return out;
    }
  }
  const std::string bound_text = number(bound) + " units (half the position step at the finest qp)";
  if (draco_quantizes) {
    const codecs::MeasuredBits draco = codecs::fewest_bits_within(1, 24, bound, [&](int bits) {
      return error_with([bits](const VertexAttribute& w) {
        return w.component_type == ComponentType::Float ? codecs::draco_round_trip(w, bits) : w;
      });
    });
    if (draco.met) out.draco_bits = draco.bits, out.draco_error = draco.max_error;
  }
  const codecs::MeasuredBits meshopt = codecs::fewest_bits_within(1, 16, bound, [&](int bits) {
    return error_with([bits](const VertexAttribute& w) {
      return codecs::meshopt_round_trip(w, codecs::meshopt_with(&codecs::MeshoptBits::weights, bits));
    });
  });
  if (meshopt.met) out.meshopt_bits = meshopt.bits, out.meshopt_error = meshopt.max_error;
  out.rule = "skinned displacement <= " + bound_text + " over " + std::to_string(palettes.size()) +
             " skin poses, each with any one joint bent by up to " + number(bend_deg) +
             " deg; decoded weights renormalized to sum to 1 (three.js normalizeSkinWeights)";
  if (!draco_quantizes) out.rule += "; integer weights: Draco lossless";
  return out;
}

}  // namespace

std::vector<PrimitivePlan> plan_attribute_bits(const GltfAsset& asset,
                                               const std::vector<PrimitiveGeometry>& inputs,
                                               const codecs::EncodeOptions& forced,
                                               const AttributeRules& rules,
                                               const std::vector<SkinPose>& poses) {
  std::vector<PrimitivePlan> plans(asset.primitives.size());
  // Skin weights may move a vertex by half the asset's grid step at the finest qp tried.
  const double weights_bound =
      plan_position_grid(asset, inputs).world_side / (std::ldexp(1.0, rules.finest_qp) - 1.0) / 2.0;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const AssetPrimitive& p = asset.primitives[i];
    if (!p.tuned) continue;
    const PrimitiveGeometry& g = inputs[i];
    const bool has_weights =
        std::any_of(g.attributes.begin(), g.attributes.end(),
                    [](const VertexAttribute& a) { return starts_with(a.semantic, "WEIGHTS_"); });
    WeightsPlan weights;
    if (has_weights)
      weights = weights_plan(
          g, palettes_of(asset, p, poses, rules.weights_bend_deg > 0), weights_bound, rules.weights_bend_deg,
          asset.name + " mesh " + std::to_string(p.mesh) + " primitive " + std::to_string(p.primitive));
    for (const VertexAttribute& a : g.attributes) {
      if (a.semantic == "POSITION") continue;  // the asset's grid, per candidate
      AttributeChoice c;
      c.semantic = a.semantic;
      const bool is_float = a.component_type == ComponentType::Float;
      if (starts_with(a.semantic, "WEIGHTS_")) {
        c.rule = weights.rule;
        c.bits = is_float ? weights.draco_bits : 0;
        c.max_error = c.bits ? weights.draco_error : 0.0;
        c.meshopt = {weights.meshopt_bits, weights.meshopt_error};
        c.unit = "units";
      } else if (starts_with(a.semantic, "JOINTS_")) {
        c = joints_choice(a);
      } else if (!is_float) {
        c.rule = "integer values: lossless";
      } else if (starts_with(a.semantic, "TEXCOORD_")) {
        c = texcoord_choice(asset, p, a, forced, rules);
      } else if (a.semantic == "NORMAL") {
        c = normal_choice(a, forced, rules);
      } else if (starts_with(a.semantic, "COLOR_")) {
        c = color_choice(a, forced, rules);
      } else if (a.semantic == "TANGENT") {
        c = tangent_choice(a, rules);
      } else {
        c.rule = "lossless";
      }
      plans[i].push_back(std::move(c));
    }
  }
  return plans;
}

std::vector<PrimitivePlan> plan_attribute_bits(const GltfAsset& asset,
                                               const std::vector<PrimitiveGeometry>& inputs,
                                               const codecs::EncodeOptions& forced,
                                               const AttributeRules& rules) {
  return plan_attribute_bits(asset, inputs, forced, rules, {rest_pose(asset)});
}

PrimitivePlan meshopt_view(const PrimitivePlan& plan) {
  PrimitivePlan out = plan;
  for (AttributeChoice& c : out) {
    c.bits = c.meshopt.bits;
    c.max_error = c.meshopt.max_error;
  }
  return out;
}

void apply_plan(const PrimitivePlan& plan, codecs::PrimitiveBits& bits) {
  bits.per_semantic.clear();
  for (const AttributeChoice& c : plan) bits.per_semantic.emplace_back(c.semantic, c.bits);
}

void apply_plan(const PrimitivePlan& plan, codecs::MeshoptBits& bits) {
  // Several sets of one kind share one setting: the finest keeps each within its bound. Integer
  // attributes report 0 and meshopt keeps them exactly whatever the setting, except normalized
  // weights, which share the weights' choice.
  bool texcoord = false, color = false, weights = false;
  for (const AttributeChoice& c : plan) {
    const int b = c.meshopt.bits;
    if (c.semantic == "NORMAL") {
      bits.normal = b;
    } else if (c.semantic == "TANGENT") {
      bits.tangent = b;
    } else if (starts_with(c.semantic, "TEXCOORD_")) {
      bits.texcoord = texcoord ? std::max(bits.texcoord, b) : b;
      texcoord = true;
    } else if (starts_with(c.semantic, "COLOR_")) {
      bits.color = color ? std::max(bits.color, b) : b;
      color = true;
    } else if (starts_with(c.semantic, "WEIGHTS_")) {
      // Every set takes the same bits; 0 (kept exactly) where no bits meet the bound.
      bits.weights = weights ? std::min(bits.weights, b) : b;
      weights = true;
    }
  }
}

}  // namespace jt::tuner
